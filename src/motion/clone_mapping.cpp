#include "clone_mapping.h"

#include "fdp/lip_classification.h"
#include "fdp/surface_kind.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <span>
#include <memory>
#include <thread>

namespace fdp::motion::detail {
namespace {

// Ericson, Real-Time Collision Detection 5.1.5: the closest point of triangle abc to p, as weights of a, b, c.
glm::vec3 closestWeights(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c)
{
    const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
    const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0.0f && d2 <= 0.0f)
        return {1, 0, 0};
    const glm::vec3 bp = p - b;
    const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0.0f && d4 <= d3)
        return {0, 1, 0};
    const float vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0f && d1 >= 0.0f && d3 <= 0.0f) {
        const float v = d1 / (d1 - d3);
        return {1 - v, v, 0};
    }
    const glm::vec3 cp = p - c;
    const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0.0f && d5 <= d6)
        return {0, 0, 1};
    const float vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0f && d2 >= 0.0f && d6 <= 0.0f) {
        const float w = d2 / (d2 - d6);
        return {1 - w, 0, w};
    }
    const float va = d3 * d6 - d5 * d4;
    if (va <= 0.0f && (d4 - d3) >= 0.0f && (d5 - d6) >= 0.0f) {
        const float w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return {0, 1 - w, w};
    }
    const float denom = va + vb + vc;
    if (!(std::abs(denom) > 0.0f))
        return {1, 0, 0};
    const float v = vb / denom, w = vc / denom;
    return {1 - v - w, v, w};
}

Part partOf(SurfaceKind kind)
{
    switch (kind) {
        case SurfaceKind::Skin: return Part::Skin;
        case SurfaceKind::Eye: return Part::Eye;
        case SurfaceKind::Teeth: return Part::Teeth;
        case SurfaceKind::Tongue: return Part::Tongue;
        default: return Part::Other;
    }
}

}  // namespace

std::vector<Part> surfaceParts(const ModelGeometry& model, const FdpFile& points)
{
    std::vector<Part> parts;
    for (const SurfaceGeometry& s : model)
        parts.push_back(partOf(classifySurfaceName(s.name)));
    if (std::find(parts.begin(), parts.end(), Part::Skin) != parts.end())
        return parts;
    std::vector<int> count(parts.size(), 0);
    for (const FeaturePoint& p : points.points) {
        const bool inner = p.group == 6 || (p.group == 3 && (p.index == 5 || p.index == 6)) ||
                           (p.group == 9 && p.index >= 8 && p.index <= 11);
        if (!inner && p.surface >= 0 && std::size_t(p.surface) < count.size() &&
            parts[std::size_t(p.surface)] == Part::Other)
            ++count[std::size_t(p.surface)];
    }
    const auto best = std::max_element(count.begin(), count.end());
    if (best != count.end() && *best > 0)
        parts[std::size_t(best - count.begin())] = Part::Skin;
    return parts;
}

namespace {

void indexTriangles(const ModelGeometry& model, FaceParts& face)
{
    face.triangles.resize(model.size());
    face.firstTriangle.resize(model.size());
    face.aroundVertex.resize(model.size());
    for (std::size_t s = 0; s < model.size(); ++s) {
        const std::size_t n = model[s].positions.size();
        auto& tris = face.triangles[s];
        for (std::size_t t = 0; t < model[s].triangles.size(); ++t) {
            const TriangleView::Triangle tri = model[s].triangles[t];
            if (tri[0] < n && tri[1] < n && tri[2] < n)
                tris.push_back(tri);
        }
        auto& first = face.firstTriangle[s];
        first.assign(n + 1, 0);
        for (const auto& tri : tris)
            for (std::uint32_t v : tri)
                ++first[v + 1];
        for (std::size_t v = 0; v < n; ++v)
            first[v + 1] += first[v];
        auto& around = face.aroundVertex[s];
        around.resize(first[n]);
        std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
        for (std::size_t t = 0; t < tris.size(); ++t)
            for (std::uint32_t v : tris[t])
                around[fill[v]++] = std::uint32_t(t);
    }
}

void labelLips(const ModelGeometry& model, const FdpFile& points, FaceParts& face)
{
    const auto mark = [&](int surface, int vertex, std::uint8_t label) {
        if (surface >= 0 && std::size_t(surface) < face.labels.size() && vertex >= 0 &&
            std::size_t(vertex) < face.labels[std::size_t(surface)].size())
            face.labels[std::size_t(surface)][std::size_t(vertex)] |= label;
    };
    if (!points.upperLip.empty() || !points.lowerLip.empty()) {
        face.lipsFromFile = true;
        for (const LipVertex& v : points.upperLip)
            mark(v.surface, v.vertex, kUpperLip);
        for (const LipVertex& v : points.lowerLip)
            mark(v.surface, v.vertex, kLowerLip);
        return;
    }
    const LipClassificationResult lips = classifyLips(points, model);
    if (!lips.classification) {
        face.lipNote = lips.admission.message;
        return;
    }
    const LipAssignment assignment = estimatedAssignment(*lips.classification);
    for (std::size_t i = 0; i < assignment.size(); ++i) {
        const LipVertexClass& v = lips.classification->vertices[i];
        mark(v.surface, v.vertex, assignment[i] == Lip::Upper ? kUpperLip : kLowerLip);
    }
}

glm::vec3 centroid(std::span<const glm::vec3> positions)
{
    glm::dvec3 sum(0.0);
    std::size_t n = 0;
    for (const glm::vec3& p : positions)
        if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) {
            sum += glm::dvec3(p);
            ++n;
        }
    return n ? glm::vec3(sum / double(n)) : glm::vec3(0.0f);
}

// The side of each teeth surface: the one a teeth point sits on says it (9.8, 9.10 upper; 9.9, 9.11 lower); else,
// among several teeth surfaces, its centroid against theirs; a single unmarked one is split vertex by vertex.
std::vector<int> teethSides(const ModelGeometry& model, const FdpFile& points, const FaceParts& face)
{
    std::vector<int> side(model.size(), 0);  // +1 upper, -1 lower, 0 by vertex
    for (const FeaturePoint& p : points.points)
        if (p.group == 9 && p.index >= 8 && p.index <= 11 && p.surface >= 0 && std::size_t(p.surface) < side.size())
            side[std::size_t(p.surface)] = p.index == 8 || p.index == 10 ? 1 : -1;
    std::vector<std::size_t> teeth;
    for (std::size_t s = 0; s < model.size(); ++s)
        if (face.parts[s] == Part::Teeth && !model[s].positions.empty())
            teeth.push_back(s);
    if (teeth.size() < 2 || !face.openings.frame)
        return side;
    const glm::vec3 up = face.openings.frame->up;
    float mean = 0.0f;
    for (std::size_t s : teeth)
        mean += glm::dot(centroid(model[s].positions), up) / float(teeth.size());
    for (std::size_t s : teeth)
        if (side[s] == 0)
            side[s] = glm::dot(centroid(model[s].positions), up) >= mean ? 1 : -1;
    return side;
}

void labelLidsAndTeeth(const ModelGeometry& model, const FdpFile& points, FaceParts& face)
{
    const FaceOpenings& o = face.openings;
    const std::vector<int> sides = teethSides(model, points, face);
    for (std::size_t s = 0; s < model.size(); ++s) {
        auto& labels = face.labels[s];
        if (face.parts[s] == Part::Skin) {
            for (std::size_t v = 0; v < labels.size(); ++v)
                labels[v] |= lidLabel(o, model[s].positions[v]);
        } else if (face.parts[s] == Part::Teeth && sides[s] != 0) {
            std::fill(labels.begin(), labels.end(), sides[s] > 0 ? kUpperTeeth : kLowerTeeth);
        } else if (face.parts[s] == Part::Teeth && o.frame && o.hasOcclusal) {
            for (std::size_t v = 0; v < labels.size(); ++v)
                labels[v] |=
                    glm::dot(model[s].positions[v] - o.occlusal, o.frame->up) >= 0.0f ? kUpperTeeth : kLowerTeeth;
        }
    }
}

}  // namespace

FaceParts describeFace(const ModelGeometry& model, const FdpFile& points)
{
    FaceParts face;
    face.model = &model;
    face.points = pointPositions(points, model);
    face.openings = faceOpenings(face.points);
    face.parts = surfaceParts(model, points);
    indexTriangles(model, face);
    face.labels.resize(model.size());
    for (std::size_t s = 0; s < model.size(); ++s)
        face.labels[s].assign(model[s].positions.size(), 0);
    labelLips(model, points, face);
    labelLidsAndTeeth(model, points, face);
    return face;
}

SurfaceLocator::SurfaceLocator(const FaceParts& face, const std::vector<std::vector<glm::vec3>>& positions,
                               const std::vector<int>& surfaces)
    : m_face(face), m_positions(positions)
{
    for (int s : surfaces)
        for (std::size_t v = 0; v < positions[std::size_t(s)].size(); ++v) {
            m_surface.push_back(s);
            m_vertex.push_back(std::uint32_t(v));
            m_points.push_back(positions[std::size_t(s)][v]);
        }
    m_tree = assist::PointTree(m_points);
}

std::optional<SurfacePoint> SurfaceLocator::locate(const glm::vec3& p, std::uint8_t label) const
{
    const auto accept = [&](int i) {
        return compatible(label, m_face.labels[std::size_t(m_surface[std::size_t(i)])][m_vertex[std::size_t(i)]]);
    };
    const assist::PointTree::Hit hit = label ? m_tree.nearest(p, accept) : m_tree.nearest(p);
    if (!hit.found())
        return std::nullopt;
    SurfacePoint best;
    best.surface = m_surface[std::size_t(hit.index)];
    const std::uint32_t vertex = m_vertex[std::size_t(hit.index)];
    best.v = {vertex, vertex, vertex};
    best.point = m_points[std::size_t(hit.index)];
    best.distance = hit.distance;
    const std::size_t s = std::size_t(best.surface);
    const auto& pos = m_positions[s];
    const auto& labels = m_face.labels[s];
    const auto& first = m_face.firstTriangle[s];
    float bestDistance = std::numeric_limits<float>::infinity();
    for (std::uint32_t k = first[vertex]; k < first[vertex + 1]; ++k) {
        const auto& tri = m_face.triangles[s][m_face.aroundVertex[s][k]];
        if (label && !(compatible(label, labels[tri[0]]) && compatible(label, labels[tri[1]]) &&
                       compatible(label, labels[tri[2]])))
            continue;
        const glm::vec3 w = closestWeights(p, pos[tri[0]], pos[tri[1]], pos[tri[2]]);
        const glm::vec3 q = w.x * pos[tri[0]] + w.y * pos[tri[1]] + w.z * pos[tri[2]];
        const float d = glm::length(p - q);
        if (d < bestDistance) {
            bestDistance = d;
            best.v = tri;
            best.w = w;
            best.point = q;
            const glm::vec3 n = glm::cross(pos[tri[1]] - pos[tri[0]], pos[tri[2]] - pos[tri[0]]);
            const float len = glm::length(n);
            best.normal = len > 0.0f ? n / len : glm::vec3(0.0f);
            best.distance = d;
        }
    }
    return best;
}

namespace {

// The source surfaces of each part, and for each target surface the locator it maps onto.
std::vector<const SurfaceLocator*> planLocators(const FaceParts& source,
                                                const std::vector<std::vector<glm::vec3>>& fitted,
                                                const FaceParts& target,
                                                std::vector<std::unique_ptr<SurfaceLocator>>& owned)
{
    const auto surfacesOf = [&](Part part) {
        std::vector<int> out;
        for (std::size_t s = 0; s < source.parts.size(); ++s)
            if (source.parts[s] == part)
                out.push_back(int(s));
        return out;
    };
    const auto make = [&](const std::vector<int>& surfaces) -> const SurfaceLocator* {
        if (surfaces.empty())
            return nullptr;
        owned.push_back(std::make_unique<SurfaceLocator>(source, fitted, surfaces));
        return owned.back()->empty() ? nullptr : owned.back().get();
    };
    const SurfaceLocator* skin = make(surfacesOf(Part::Skin));
    const SurfaceLocator* teeth = make(surfacesOf(Part::Teeth));
    const SurfaceLocator* tongue = make(surfacesOf(Part::Tongue));
    std::vector<int> eyes = surfacesOf(Part::Eye);
    std::vector<const SurfaceLocator*> eyeLocators;
    std::vector<glm::vec3> eyeCentres;
    for (int e : eyes) {
        eyeLocators.push_back(make({e}));
        eyeCentres.push_back(centroid(fitted[std::size_t(e)]));
    }
    std::vector<const SurfaceLocator*> plan(target.parts.size(), nullptr);
    for (std::size_t s = 0; s < target.parts.size(); ++s) {
        const Part part = target.parts[s];
        const SurfaceLocator* chosen = nullptr;
        if (part == Part::Teeth)
            chosen = teeth;
        else if (part == Part::Tongue)
            chosen = tongue;
        else if (part == Part::Eye && !eyes.empty()) {
            const glm::vec3 c = centroid((*target.model)[s].positions);
            std::size_t best = 0;
            for (std::size_t i = 1; i < eyes.size(); ++i)
                if (glm::length(eyeCentres[i] - c) < glm::length(eyeCentres[best] - c))
                    best = i;
            chosen = eyeLocators[best];
        } else if (part == Part::Other) {
            for (std::size_t k = 0; k < source.parts.size(); ++k)
                if (source.parts[k] == Part::Other && (*source.model)[k].name == (*target.model)[s].name)
                    chosen = make({int(k)});
        }
        plan[s] = chosen ? chosen : skin;
    }
    return plan;
}

}  // namespace

Mapping mapOntoSource(const FaceParts& source, const std::vector<std::vector<glm::vec3>>& fitted,
                      const FaceParts& target, int threads, const std::atomic<bool>* cancel)
{
    std::vector<std::unique_ptr<SurfaceLocator>> owned;
    const std::vector<const SurfaceLocator*> plan = planLocators(source, fitted, target, owned);
    const ModelGeometry& model = *target.model;
    Mapping mapping(model.size());
    for (std::size_t s = 0; s < model.size(); ++s)
        mapping[s].resize(model[s].positions.size());
    const auto work = [&](int part) {
        for (std::size_t s = 0; s < model.size(); ++s) {
            if (!plan[s])
                continue;
            const auto& labels = target.labels[s];
            for (std::size_t v = std::size_t(part); v < mapping[s].size(); v += std::size_t(threads)) {
                if ((v & 1023) == 0 && cancel && cancel->load())
                    return;
                if (std::optional<SurfacePoint> hit = plan[s]->locate(model[s].positions[v], labels[v]))
                    mapping[s][v] = *hit;
            }
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t)
        pool.emplace_back(work, t);
    work(0);
    for (std::thread& t : pool)
        t.join();
    return mapping;
}

}  // namespace fdp::motion::detail
