#include "flatten.h"

#include "surface_builder.h"
#include "url.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <atomic>
#include <filesystem>
#include <thread>
#include <unordered_map>
#include <unordered_set>

namespace fdp::vrml {

namespace {

glm::vec3 vec3Field(const Node& node, std::string_view name, glm::vec3 fallback)
{
    const std::vector<float>* f = node.getFloats(name);
    return f && f->size() == 3 ? glm::vec3((*f)[0], (*f)[1], (*f)[2]) : fallback;
}

glm::mat4 rotationField(const Node& node, std::string_view name)
{
    const std::vector<float>* f = node.getFloats(name);
    if (!f || f->size() != 4)
        return glm::mat4(1.0f);
    const glm::vec3 axis((*f)[0], (*f)[1], (*f)[2]);
    const float length = glm::length(axis);
    if (!(length > 0.0f) || !std::isfinite((*f)[3]))
        return glm::mat4(1.0f);
    return glm::rotate(glm::mat4(1.0f), (*f)[3], axis / length);
}

// The first field of a Transform holding an infinite value (1e39 overflows a float), or null.
const char* nonFiniteTransformField(const Node& t)
{
    for (const char* name : {"translation", "rotation", "scale", "scaleOrientation", "center"})
        if (const std::vector<float>* f = t.getFloats(name))
            for (float x : *f)
                if (!std::isfinite(x))
                    return name;
    return nullptr;
}

}  // namespace

// P' = T * C * R * SR * S * -SR * -C * P (ISO/IEC 14772-1, 6.52).
glm::mat4 transformMatrix(const Node& t)
{
    const glm::vec3 translation = vec3Field(t, "translation", glm::vec3(0.0f));
    const glm::vec3 center = vec3Field(t, "center", glm::vec3(0.0f));
    const glm::vec3 scale = vec3Field(t, "scale", glm::vec3(1.0f));
    const glm::mat4 sr = rotationField(t, "scaleOrientation");
    glm::mat4 m = glm::translate(glm::mat4(1.0f), translation + center);
    m = m * rotationField(t, "rotation") * sr;
    m = glm::scale(m, scale);
    m = m * glm::transpose(sr);  // the inverse of a rotation
    return glm::translate(m, -center);
}

namespace {

class Flattener {
public:
    Flattener(const LoadOptions& options, const FileParser& parseInline, Diagnostics& diagnostics, bool consume)
        : m_options(options), m_parseInline(parseInline), m_diagnostics(diagnostics), m_consume(consume)
    {}

    bool run(const ParsedFile& file, Scene& out)
    {
        m_inlineStack.push_back(canonical(file.path));
        for (const NodePtr& root : file.roots)
            if (!resolveInlines(*root, 0))
                return false;
        std::size_t shapes = 0, vertices = 0, nodes = 0;
        for (const NodePtr& root : file.roots) {
            const Count c = count(*root);
            shapes = saturatingAdd(shapes, c.shapes);
            vertices = saturatingAdd(vertices, c.vertices);
            nodes = saturatingAdd(nodes, c.nodes);
        }
        const LoadLimits& limits = m_options.limits;
        if (shapes > limits.maxShapeInstances)
            return error(file, "the scene expands to more than " + std::to_string(limits.maxShapeInstances) +
                                   " Shape instances through DEF/USE and Inline; the file is refused");
        if (vertices > limits.maxWorldVertices)
            return error(file, "the scene expands to more than " + std::to_string(limits.maxWorldVertices) +
                                   " vertices through DEF/USE and Inline; the file is refused");
        if (nodes > limits.maxNodeInstances)
            return error(file, "the scene expands to more than " + std::to_string(limits.maxNodeInstances) +
                                   " nodes through DEF/USE and Inline; the file is refused");
        for (const NodePtr& root : file.roots)
            walk(*root, glm::mat4(1.0f), std::string());
        build(out);
        return true;
    }

private:
    struct Count {
        std::size_t shapes = 0;
        std::size_t vertices = 0;
        std::size_t nodes = 0;  // visits the traversal would make, so empty-group bombs are caught too
    };

    static std::size_t saturatingAdd(std::size_t a, std::size_t b) { return a > SIZE_MAX - b ? SIZE_MAX : a + b; }

    static std::string canonical(const std::string& path)
    {
        std::error_code ec;
        const auto p = std::filesystem::weakly_canonical(path, ec);
        return ec ? path : p.string();
    }

    bool error(const ParsedFile& file, std::string message)
    {
        m_diagnostics.push_back({Severity::Error, file.path, {}, std::move(message)});
        return false;
    }

    void warning(const Node& node, std::string message)
    {
        m_diagnostics.push_back({Severity::Warning, node.file, node.pos, std::move(message)});
    }

    // The children a grouping node passes on, as the traversal applies them.
    const std::vector<NodePtr>* childrenOf(const Node& node) const
    {
        const std::string& t = node.type;
        if (t == "Transform" || t == "Group" || t == "Anchor" || t == "Billboard" || t == "Collision")
            return &node.getNodes("children");
        if (t == "LOD")
            return &node.getNodes("level");
        if (t == "Inline") {
            auto it = m_inlines.find(&node);
            return it == m_inlines.end() ? nullptr : &it->second->roots;
        }
        return nullptr;
    }

    const Node* switchChoice(const Node& node) const
    {
        const std::int32_t which = node.getInt("whichChoice", -1);
        const std::vector<NodePtr>& choice = node.getNodes("choice");
        return which >= 0 && std::size_t(which) < choice.size() ? choice[std::size_t(which)].get() : nullptr;
    }

    bool resolveInlines(const Node& node, int depth)
    {
        if (!m_visited.insert(&node).second)
            return true;
        if (node.type == "Inline" && m_options.resolveInlines)
            return loadInline(node, depth);
        if (node.type == "Switch") {
            for (const NodePtr& c : node.getNodes("choice"))
                if (!resolveInlines(*c, depth))
                    return false;
            return true;
        }
        if (const std::vector<NodePtr>* children = childrenOf(node)) {
            if (node.type == "LOD") {
                if (!children->empty())
                    return resolveInlines(*children->front(), depth);
                return true;
            }
            for (const NodePtr& c : *children)
                if (!resolveInlines(*c, depth))
                    return false;
        }
        return true;
    }

    bool loadInline(const Node& node, int depth)
    {
        const std::vector<std::string>* urls = node.getStrings("url");
        if (!urls || urls->empty())
            return true;
        if (depth + 1 > m_options.limits.maxInlineDepth) {
            warning(node, "Inline nested more than " + std::to_string(m_options.limits.maxInlineDepth) +
                              " levels deep; skipped");
            return true;
        }
        std::string path;
        for (const std::string& url : *urls) {
            const ResolvedUrl r = resolveUrl(url, node.file);
            if (r.remote) {
                warning(node, "Inline url '" + url + "' is not fetched: fdpedit never reads from the network");
                continue;
            }
            if (!r.path.empty()) {
                path = r.path;
                break;
            }
        }
        if (path.empty()) {
            std::string tried;
            for (const std::string& url : *urls)
                tried += (tried.empty() ? "'" : ", '") + url + "'";
            warning(node, "Inline file not found: " + tried + "; skipped");
            return true;
        }
        const std::string key = canonical(path);
        if (auto loop = std::find(m_inlineStack.begin(), m_inlineStack.end(), key); loop != m_inlineStack.end()) {
            std::string chain;
            for (auto it = loop; it != m_inlineStack.end(); ++it)
                chain += std::filesystem::path(*it).filename().string() + " -> ";
            chain += std::filesystem::path(key).filename().string();
            warning(node, "Inline '" + path + "' includes itself (" + chain + "); skipped");
            return true;
        }
        std::shared_ptr<ParsedFile> parsed;
        if (auto it = m_inlineCache.find(key); it != m_inlineCache.end()) {
            parsed = it->second;
        } else {
            Diagnostics inner;
            parsed = m_parseInline(path, inner);
            bool failed = false;
            for (Diagnostic& d : inner) {
                failed |= d.severity == Severity::Error;
                d.severity = Severity::Warning;  // a broken Inline does not take the whole model down
                m_diagnostics.push_back(std::move(d));
            }
            if (failed || !parsed) {
                warning(node, "Inline '" + path + "' could not be read; skipped");
                parsed = nullptr;
            }
            m_inlineCache[key] = parsed;
        }
        if (!parsed)
            return true;
        m_inlines[&node] = parsed;
        m_inlineStack.push_back(key);
        for (const NodePtr& root : parsed->roots)
            if (!resolveInlines(*root, depth + 1))
                return false;
        m_inlineStack.pop_back();
        return true;
    }

    Count count(const Node& node)
    {
        if (auto it = m_counts.find(&node); it != m_counts.end())
            return it->second;
        Count c;
        c.nodes = 1;
        if (node.type == "Shape") {
            NodePtr g = node.getNode("geometry");
            if (g && g->type == "IndexedFaceSet") {
                c.shapes = 1;
                const NodePtr coord = g->getNode("coord");
                const std::vector<float>* points = coord ? coord->getFloats("point") : nullptr;
                c.vertices = points ? points->size() / 3 : 0;
            } else if (g) {
                c.shapes = 1;
            }
        } else if (node.type == "Switch") {
            if (const Node* chosen = switchChoice(node)) {
                c = count(*chosen);
                c.nodes = saturatingAdd(c.nodes, 1);
            }
        } else if (const std::vector<NodePtr>* children = childrenOf(node)) {
            const std::size_t limit =
                node.type == "LOD" ? std::min<std::size_t>(1, children->size()) : children->size();
            for (std::size_t i = 0; i < limit; ++i) {
                const Count child = count(*(*children)[i]);
                c.shapes = saturatingAdd(c.shapes, child.shapes);
                c.vertices = saturatingAdd(c.vertices, child.vertices);
                c.nodes = saturatingAdd(c.nodes, child.nodes);
            }
        }
        m_counts[&node] = c;
        return c;
    }

    void walk(const Node& node, const glm::mat4& matrix, std::string name)
    {
        if (!node.defName.empty())
            name = node.defName;
        if (node.type == "Shape") {
            NodePtr g = node.getNode("geometry");
            if (!g)
                return;
            NodePtr appearance = node.getNode("appearance");
            ShapeInstance instance{&node, g.get(), appearance.get(), matrix, name};
            if (instance.name.empty())
                instance.name = g->defName;
            if (g->type == "IndexedFaceSet") {
                m_surfaceJobs.push_back(std::move(instance));
            } else if (g->type == "IndexedLineSet" || g->type == "PointSet" || g->type == "Box" ||
                       g->type == "Sphere" || g->type == "Cylinder" || g->type == "Cone") {
                m_decorationJobs.push_back(std::move(instance));
            } else if (m_warnedGeometry.insert(g->type).second) {
                warning(*g, g->type + " geometry is not displayed");
            }
            return;
        }
        if (node.type == "Switch") {
            if (const Node* chosen = switchChoice(node))
                walk(*chosen, matrix, name);
            return;
        }
        const std::vector<NodePtr>* children = childrenOf(node);
        if (!children)
            return;
        glm::mat4 m = matrix;
        if (node.type == "Transform") {
            if (const char* bad = nonFiniteTransformField(node)) {
                const Field* field = node.find(bad);
                m_diagnostics.push_back(
                    {Severity::Warning, node.file, field ? field->pos : node.pos,
                     std::string("'") + bad + "' of Transform is not a finite number; the Transform is ignored"});
            } else
                m = matrix * transformMatrix(node);
        }
        if (node.type == "LOD") {
            if (!children->empty())
                walk(*children->front(), m, name);
            return;
        }
        for (const NodePtr& child : *children)
            walk(*child, m, name);
    }

    static std::size_t pointCount(const Node& geometry)
    {
        const NodePtr coord = geometry.getNode("coord");
        const std::vector<float>* points = coord ? coord->getFloats("point") : nullptr;
        return points ? points->size() / 3 : 0;
    }

    // Consuming: the geometry nodes and attribute nodes that exactly one instance reads may be emptied by it.
    void findReleasable()
    {
        std::unordered_map<const Node*, int> readers;
        auto read = [&](const ShapeInstance& job, std::initializer_list<const char*> attributes) {
            ++readers[job.geometry];
            for (const char* field : attributes)
                if (const NodePtr n = job.geometry->getNode(field))
                    ++readers[n.get()];
        };
        for (const ShapeInstance& job : m_surfaceJobs)
            read(job, {"coord", "normal", "texCoord", "color"});
        for (const ShapeInstance& job : m_decorationJobs)
            read(job, {"coord", "color"});
        for (const auto& [node, count] : readers)
            if (count == 1)
                m_releasable.insert(node);
        for (ShapeInstance& job : m_surfaceJobs)
            job.releasable = &m_releasable;
    }

    // Surfaces are independent: build them on all cores, largest first, then merge the warnings in surface order.
    // The calling thread takes the largest itself, so that its arrays come from the heap the parser's arrays
    // were in, which a consuming flatten hands back as it goes.
    void build(Scene& out)
    {
        if (m_consume)
            findReleasable();
        const std::size_t jobs = m_surfaceJobs.size();
        out.surfaces.resize(jobs);
        std::vector<Diagnostics> perJob(jobs);
        std::vector<std::size_t> order(jobs);
        std::vector<std::size_t> points(jobs);
        for (std::size_t i = 0; i < jobs; ++i) {
            order[i] = i;
            points[i] = pointCount(*m_surfaceJobs[i].geometry);
        }
        std::stable_sort(order.begin(), order.end(),
                         [&](std::size_t a, std::size_t b) { return points[a] > points[b]; });
        unsigned threads = m_options.threads ? m_options.threads : std::max(1u, std::thread::hardware_concurrency());
        threads = unsigned(std::min<std::size_t>(threads, jobs));
        std::atomic<std::size_t> next{0};
        auto run = [&](std::size_t o) {
            const std::size_t i = order[o];
            out.surfaces[i] = buildSurface(m_surfaceJobs[i], perJob[i]);
        };
        auto work = [&] {
            for (std::size_t o; (o = next.fetch_add(1)) < jobs;)
                run(o);
        };
        if (threads <= 1) {
            work();
        } else {
            const std::size_t largest = next.fetch_add(1);
            std::vector<std::thread> pool;
            for (unsigned t = 1; t < threads; ++t)
                pool.emplace_back(work);
            run(largest);
            work();
            for (std::thread& t : pool)
                t.join();
        }
        for (std::size_t i = 0; i < jobs; ++i) {
            if (out.surfaces[i].name.empty())
                out.surfaces[i].name = "surface " + std::to_string(i);
            for (Diagnostic& d : perJob[i])
                m_diagnostics.push_back(std::move(d));
        }
        for (const ShapeInstance& job : m_decorationJobs) {
            Decoration d;
            if (buildDecoration(job, d, m_diagnostics))
                out.decorations.push_back(std::move(d));
        }
    }

    const LoadOptions& m_options;
    const FileParser& m_parseInline;
    Diagnostics& m_diagnostics;
    std::unordered_set<const Node*> m_visited;
    std::unordered_map<const Node*, Count> m_counts;
    std::unordered_map<const Node*, std::shared_ptr<ParsedFile>> m_inlines;
    std::unordered_map<std::string, std::shared_ptr<ParsedFile>> m_inlineCache;
    std::vector<std::string> m_inlineStack;
    std::vector<ShapeInstance> m_surfaceJobs;
    std::vector<ShapeInstance> m_decorationJobs;
    std::unordered_set<std::string> m_warnedGeometry;
    const bool m_consume;
    std::unordered_set<const Node*> m_releasable;
};

}  // namespace

bool flattenScene(const ParsedFile& file, const LoadOptions& options, const FileParser& parseInline, Scene& out,
                  Diagnostics& diagnostics)
{
    Flattener flattener(options, parseInline, diagnostics, false);
    return flattener.run(file, out);
}

bool flattenSceneConsuming(ParsedFile& file, const LoadOptions& options, const FileParser& parseInline, Scene& out,
                           Diagnostics& diagnostics)
{
    Flattener flattener(options, parseInline, diagnostics, true);
    return flattener.run(file, out);
}

}  // namespace fdp::vrml
