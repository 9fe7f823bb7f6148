#pragma once

// The pieces of cloning (clone.h) that see one face at a time: what each surface is, which side of the mouth,
// an eye slit or the teeth each vertex belongs to, and the closest point of a surface to a point in space, as a
// triangle and barycentric weights. Internal to fdp_motion. Plain C++20 + GLM.

#include "face_openings.h"
#include "assist/point_tree.h"
#include "fdp/fdp_file.h"
#include "fdp/model_geometry.h"

#include <glm/vec3.hpp>

#include <array>
#include <atomic>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fdp::motion::detail {

enum class Part { Skin, Eye, Teeth, Tongue, Other };

struct FaceParts {
    const ModelGeometry* model = nullptr;
    std::map<FeaturePointId, glm::vec3> points;
    FaceOpenings openings;
    std::vector<Part> parts;                        // per surface
    std::vector<std::vector<std::uint8_t>> labels;  // per surface, per vertex: Label bits
    // Per surface, its triangles whose corners exist, and the triangles around each vertex (compressed rows).
    std::vector<std::vector<std::array<std::uint32_t, 3>>> triangles;
    std::vector<std::vector<std::uint32_t>> firstTriangle, aroundVertex;
    bool lipsFromFile = false;  // false: estimated by fdp::classifyLips (or none, without the points for it)
    std::string lipNote;        // why the lips could not be told apart, when they could not
};

// Per surface, whether it is skin: named so, else (no surface named so) the one carrying most feature points that
// are not eye, teeth or tongue points.
std::vector<Part> surfaceParts(const ModelGeometry& model, const FdpFile& points);

// `points` with lip lists, or without (then estimated). Never throws.
FaceParts describeFace(const ModelGeometry& model, const FdpFile& points);

// A point on a surface: triangle corners and weights (summing to 1); a surface without triangles gives a vertex.
struct SurfacePoint {
    int surface = -1;
    std::array<std::uint32_t, 3> v{};
    glm::vec3 w{1, 0, 0};
    glm::vec3 point{0.0f};
    glm::vec3 normal{0.0f};  // of the triangle, as wound; 0 for a vertex
    float distance = 0.0f;
};

// Closest points on some surfaces of a face, at `positions` (the face's own or a morphed copy, per surface, which
// must outlive the locator). With a label, only vertices and triangles compatible with it are used (none of the
// other side). Not "only the same side": a target's lip list reaching further than the source's would pull its
// edge onto the source's lip; with the whole-region lists fdpedit writes and estimates, a vertex in the wrong list
// still finds only the other lip near it, so it tears.
class SurfaceLocator {
public:
    SurfaceLocator(const FaceParts& face, const std::vector<std::vector<glm::vec3>>& positions,
                   const std::vector<int>& surfaces);
    bool empty() const { return m_tree.empty(); }
    std::optional<SurfacePoint> locate(const glm::vec3& p, std::uint8_t label = 0) const;

private:
    const FaceParts& m_face;
    const std::vector<std::vector<glm::vec3>>& m_positions;
    std::vector<int> m_surface;
    std::vector<std::uint32_t> m_vertex;
    std::vector<glm::vec3> m_points;
    assist::PointTree m_tree;
};

// For every target vertex, the point of the morphed source (`fitted`, per source surface) it takes its motion
// from; surface -1 where none (a part the source lacks, with no skin to fall back on). Uses `threads` threads.
using Mapping = std::vector<std::vector<SurfacePoint>>;
Mapping mapOntoSource(const FaceParts& source, const std::vector<std::vector<glm::vec3>>& fitted,
                      const FaceParts& target, int threads, const std::atomic<bool>* cancel);

}  // namespace fdp::motion::detail
