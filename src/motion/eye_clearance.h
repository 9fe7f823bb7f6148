#pragma once

// A step of cloning (clone.h) after the transfer: the guide's lids turn about its eyeballs' centres at a constant
// distance, which keeps them outside the guide's round eyes; carried onto a face whose eyes stand out further (a
// cornea bulging beyond the lid's neutral distance from the centre) they would pass inside the eye. For the eyelid
// FAPs and the eyeball pitches the lids follow, a moved skin vertex that would come nearer an eye's surface (posed
// with the same FAP; the nearer eye) than it was at rest, up to a small margin, i.e. into the eye or all but onto
// it, is pushed out radially from the eye's centre to the eye's surface along its direction plus the clearance it
// had at rest (at least the margin). Skin inside the eye at rest (sunk round it into the socket) is left alone, as
// is every vertex that stays clear. The accessories moving with the lids (eyelashes) take the change of the skin
// vertex nearest them. Internal to fdp_motion.

#include "clone_mapping.h"
#include "motion_set.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <optional>
#include <vector>

namespace fdp::motion::detail {

// The FAPs whose moved skin is kept outside the eyes: the lids (19-22) and the eyeball pitches (25, 26).
bool keepsLidsOutsideEyes(int fap);

// The centre of the sphere nearest the vertices (least squares on |p|^2 = 2 c.p + k): an eyeball modelled as its
// front half only, or with a dense cornea, has its centroid well in front of its centre. The centroid when the
// vertices do not pin a sphere down.
glm::vec3 eyeCentre(const std::vector<glm::vec3>& positions);

// One eye's surface as triangles seen from a centre, for its radius along a direction.
class EyeShape {
public:
    EyeShape() = default;
    // The triangles of surface `s` of `face` at `positions` (its neutral or posed vertices), seen from `centre`.
    EyeShape(const FaceParts& face, std::size_t s, const std::vector<glm::vec3>& positions, const glm::vec3& centre);

    bool empty() const { return m_triangles.empty(); }
    const glm::vec3& centre() const { return m_centre; }
    float meanRadius() const { return m_meanRadius; }
    float maxRadius() const { return m_maxRadius; }
    struct Hit {
        float radius = 0.0f;      // from the centre
        float facetDepth = 0.0f;  // how far a round surface would stand out of the triangle hit
    };
    // The outermost point of the surface along the unit direction `u`; none where the ray misses it (a hole).
    std::optional<Hit> outermost(const glm::vec3& u) const;

private:
    glm::vec3 m_centre{0.0f};
    std::vector<std::array<glm::vec3, 3>> m_triangles;
    std::vector<glm::vec4> m_caps;  // per triangle: the mean direction of its corners and the cosine it spans
    std::vector<float> m_depths;    // per triangle: Hit::facetDepth
    float m_meanRadius = 0.0f, m_maxRadius = 0.0f;
};

// Pushes the moved skin vertices of `target` out of the eyes as the file comment says (a change within the depth
// of the eye's facets there is not made, so a face cloned onto itself keeps its motion), and carries the change to
// the accessories. Returns the number of vertices changed. No-op for other FAPs or a face without eye surfaces.
int keepOutsideEyes(MorphTarget& target, const FaceParts& face);

}  // namespace fdp::motion::detail
