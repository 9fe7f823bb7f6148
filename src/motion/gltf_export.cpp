#include "gltf_export.h"

#include "fap_table.h"
#include "gltf_document.h"
#include "sys/atomic_file.h"

namespace fdp::motion {

namespace {

using gltf::Document;

// The vertices glTF gets for a surface: its render vertices (each one normal, texture coordinate and colour),
// standing for surface positions; the surface's own vertices when it has no render mesh that fits.
struct RenderVertices {
    std::vector<std::uint32_t> positionOf;
    const std::vector<vrml::Triangle>* triangles = nullptr;
    bool own = false;  // the render mesh's attributes apply
};

RenderVertices renderVertices(const vrml::Surface& s)
{
    RenderVertices r;
    if (!s.render.positionOf.empty() && s.renderTriangles().size() == s.triangles.size()) {
        r.positionOf = s.render.positionOf;
        r.triangles = &s.renderTriangles();
        r.own = true;
        return r;
    }
    r.positionOf.resize(s.positions.size());
    for (std::uint32_t i = 0; i < r.positionOf.size(); ++i)
        r.positionOf[i] = i;
    r.triangles = &s.triangles;
    return r;
}

std::vector<glm::vec3> gather(std::span<const glm::vec3> perPosition, const RenderVertices& r)
{
    std::vector<glm::vec3> out;
    out.reserve(r.positionOf.size());
    for (std::uint32_t p : r.positionOf)
        out.push_back(p < perPosition.size() ? perPosition[p] : glm::vec3(0.0f));
    return out;
}

// Normals for moved points, per glTF vertex: the render vertices when they apply, else the surface's positions,
// as renderVertices() chose.
std::vector<glm::vec3> computedNormals(std::span<const glm::vec3> positions, const vrml::Surface& s,
                                       const RenderVertices&)
{
    return motion::computedNormals(s, positions);
}

// What one mesh is made of: the surface, the points it is drawn at, and the targets it carries.
struct MeshInput {
    const vrml::Surface* surface = nullptr;
    std::span<const glm::vec3> positions;  // the surface's points (neutral, or posed for a still)
    bool moved = false;                    // the points are not the neutral ones: recompute the normals
    const ExportPlan* plan = nullptr;      // with `faps`: the morph targets
    std::vector<std::size_t> faps;
    int surfaceIndex = 0;
};

nlohmann::json morphTargets(Document& d, const MeshInput& in, const RenderVertices& r, bool withNormals,
                            nlohmann::json& extras)
{
    nlohmann::json targets = nlohmann::json::array(), names = nlohmann::json::array();
    nlohmann::json numbers = nlohmann::json::array(), values = nlohmann::json::array();
    const vrml::Surface& s = *in.surface;
    const std::vector<glm::vec3> neutralNormals =
        withNormals ? computedNormals(s.positions, s, r) : std::vector<glm::vec3>();
    for (std::size_t f : in.faps) {
        const ExportedFap& fap = in.plan->faps[f];
        const std::vector<glm::vec3> offsets = denseOffsets(fap, in.surfaceIndex, s.positions.size());
        nlohmann::json target = {{"POSITION", d.vec3Accessor(gather(offsets, r), gltf::kArrayBuffer, true)}};
        if (withNormals) {
            std::vector<glm::vec3> posed = s.positions;
            for (std::size_t v = 0; v < posed.size(); ++v)
                posed[v] += offsets[v];
            std::vector<glm::vec3> delta = computedNormals(posed, s, r);
            for (std::size_t v = 0; v < delta.size(); ++v)
                delta[v] -= neutralNormals[v];
            target["NORMAL"] = d.vec3Accessor(delta, gltf::kArrayBuffer, false);
        }
        targets.push_back(std::move(target));
        names.push_back(std::string(fap.name));
        numbers.push_back(fap.fap);
        values.push_back(fap.value);
    }
    extras = {
        {"targetNames", std::move(names)}, {"fapNumbers", std::move(numbers)}, {"fapFullValues", std::move(values)}};
    return targets;
}

// The mesh of one surface, or -1 when it has no triangles.
int addMesh(Document& d, const MeshInput& in, std::map<std::string, int>& images, std::vector<std::string>& warnings)
{
    const vrml::Surface& s = *in.surface;
    const RenderVertices r = renderVertices(s);
    if (r.triangles->empty() || r.positionOf.empty())
        return -1;
    nlohmann::json attributes = {{"POSITION", d.vec3Accessor(gather(in.positions, r), gltf::kArrayBuffer, true)}};
    const bool hasNormals = r.own && s.render.normals.size() == r.positionOf.size();
    if (hasNormals)
        attributes["NORMAL"] = d.vec3Accessor(in.moved ? computedNormals(in.positions, s, r) : s.render.normals,
                                              gltf::kArrayBuffer, false);
    // Only for a textured surface: without a texture they are VRML's default box mapping, of no use to a viewer.
    if (r.own && s.hasTexture && s.render.texCoords.size() == r.positionOf.size()) {
        std::vector<glm::vec2> uv(s.render.texCoords);
        for (glm::vec2& t : uv)
            t.y = 1.0f - t.y;
        attributes["TEXCOORD_0"] = d.vec2Accessor(uv, gltf::kArrayBuffer);
    }
    if (r.own && s.render.colors.size() == r.positionOf.size())
        attributes["COLOR_0"] = d.vec4Accessor(s.render.colors, gltf::kArrayBuffer);
    std::vector<std::uint32_t> indices;
    indices.reserve(r.triangles->size() * 3);
    for (const vrml::Triangle& t : *r.triangles)
        indices.insert(indices.end(), {t.v[0], t.v[1], t.v[2]});
    nlohmann::json primitive = {
        {"attributes", std::move(attributes)}, {"indices", d.indexAccessor(indices)}, {"mode", 4}};
    const int material = gltf::addMaterial(d, s, images, warnings);
    if (material >= 0)
        primitive["material"] = material;
    nlohmann::json mesh = {{"name", s.name}};
    if (in.plan && !in.faps.empty()) {
        nlohmann::json extras;
        primitive["targets"] = morphTargets(d, in, r, hasNormals, extras);
        mesh["weights"] = std::vector<float>(in.faps.size(), 0.0f);
        mesh["extras"] = std::move(extras);
    }
    mesh["primitives"] = nlohmann::json::array({std::move(primitive)});
    return d.add("meshes", std::move(mesh));
}

// One node per surface, in order (a surface without triangles gets a node without a mesh, so the order holds).
int addNode(Document& d, const vrml::Surface& s, int mesh)
{
    nlohmann::json node = {{"name", s.name}};
    if (mesh >= 0)
        node["mesh"] = mesh;
    const int index = d.add("nodes", std::move(node));
    d.json["scenes"][0]["nodes"].push_back(index);
    return index;
}

// glTF forbids empty top-level arrays.
void dropEmptyArrays(Document& d)
{
    for (const char* name : {"nodes", "meshes"})
        if (d.json[name].empty())
            d.json.erase(name);
    if (d.json["scenes"][0]["nodes"].empty())
        d.json["scenes"][0].erase("nodes");
}

std::vector<std::uint8_t> finish(Document& d, bool binary)
{
    dropEmptyArrays(d);
    return binary ? gltf::glb(d) : gltf::gltfText(d);
}

bool endsWith(const std::string& s, std::string_view tail)
{
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

ExportResult writeBytes(const std::vector<std::uint8_t>& bytes, const std::string& path, ExportResult result)
{
    std::string failure;
    const std::string_view data(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    result.ok = sys::writeFileAtomically(path, data, &failure);
    if (!result.ok)
        result.error = "cannot write '" + path + "': " + failure;
    return result;
}

}  // namespace

std::vector<std::uint8_t> animatedGltf(const vrml::Scene& scene, const MotionSet& motion, const GltfOptions& options,
                                       ExportResult* result)
{
    const ExportPlan plan = planExport(scene, motion, options.faps);
    const CleanSequence sequence = cleanSequence(options.sequence);
    Document d;
    std::map<std::string, int> images;
    std::vector<std::string> warnings = plan.warnings;
    warnings.insert(warnings.end(), sequence.warnings.begin(), sequence.warnings.end());
    std::vector<gltf::AnimatedNode> animated;
    std::size_t moving = 0;
    for (std::size_t s = 0; s < scene.surfaces.size(); ++s) {
        MeshInput in{&scene.surfaces[s], scene.surfaces[s].positions, false, &plan, plan.fapsOfSurface[s], int(s)};
        const int mesh = addMesh(d, in, images, warnings);
        const int node = addNode(d, scene.surfaces[s], mesh);
        if (mesh >= 0 && !in.faps.empty()) {
            animated.push_back({node, in.faps});
            ++moving;
        }
    }
    const bool played = gltf::addAnimation(d, plan, sequence, animated);
    if (!played)
        warnings.push_back(
            "no test sequence to play (fewer than 2 keyframes, or no FAP of it moves the face); no "
            "animation written");
    if (result) {
        result->warnings.insert(result->warnings.end(), warnings.begin(), warnings.end());
        result->morphTargets = plan.faps.size();
        result->movingSurfaces = moving;
        result->keyframes = played ? sequence.keyframes.size() : 0;
    }
    return finish(d, options.binary);
}

std::vector<std::uint8_t> posedGltf(const vrml::Scene& scene, const MotionSet& motion, const Pose& pose, bool binary,
                                    ExportResult* result)
{
    const std::vector<std::vector<glm::vec3>> posed = posedPositions(scene, motion, pose);
    Document d;
    std::map<std::string, int> images;
    std::vector<std::string> warnings;
    std::size_t moving = 0;
    for (std::size_t s = 0; s < scene.surfaces.size(); ++s) {
        const bool moved = posed[s] != scene.surfaces[s].positions;
        moving += moved ? 1 : 0;
        MeshInput in{&scene.surfaces[s], posed[s], moved, nullptr, {}, int(s)};
        addNode(d, scene.surfaces[s], addMesh(d, in, images, warnings));
    }
    for (int fap = kFirstLowLevelFap; fap <= kLastFap; ++fap)
        if (pose[fap] != 0.0f && !motion.find(fap))
            warnings.push_back("FAP " + std::to_string(fap) + " " + std::string(findFap(fap)->name) +
                               ": the motion has no morph target for it; the pose leaves it out");
    if (result) {
        result->warnings.insert(result->warnings.end(), warnings.begin(), warnings.end());
        result->movingSurfaces = moving;
    }
    return finish(d, binary);
}

ExportResult writeAnimatedGltf(const vrml::Scene& scene, const MotionSet& motion, const std::string& path,
                               GltfOptions options)
{
    options.binary = !endsWith(path, ".gltf");
    ExportResult result;
    const std::vector<std::uint8_t> bytes = animatedGltf(scene, motion, options, &result);
    return writeBytes(bytes, path, std::move(result));
}

ExportResult writePosedGltf(const vrml::Scene& scene, const MotionSet& motion, const Pose& pose,
                            const std::string& path)
{
    ExportResult result;
    const std::vector<std::uint8_t> bytes = posedGltf(scene, motion, pose, !endsWith(path, ".gltf"), &result);
    return writeBytes(bytes, path, std::move(result));
}

}  // namespace fdp::motion
