#pragma once

// Internal to fdp_facegen: head centimetres to model units (scale, then the pose about the top of the spine), as
// generateFace places every surface; face_motion.cpp undoes it to build the motion in the unposed head.

#include "anatomy.h"
#include "face_generator.h"

#include <glm/mat3x3.hpp>

#include <cmath>
#include <numbers>

namespace fdp::facegen::detail {

// Rotation about x, then y, then z (fixed axes), in degrees.
inline glm::mat3 poseMatrix(const glm::vec3& degrees)
{
    const glm::vec3 r = degrees * (std::numbers::pi_v<float> / 180.0f);
    const float cx = std::cos(r.x), sx = std::sin(r.x);
    const float cy = std::cos(r.y), sy = std::sin(r.y);
    const float cz = std::cos(r.z), sz = std::sin(r.z);
    // glm is column-major: each glm::vec3 below is a column.
    const glm::mat3 rx{{1, 0, 0}, {0, cx, sx}, {0, -sx, cx}};
    const glm::mat3 ry{{cy, 0, -sy}, {0, 1, 0}, {sy, 0, cy}};
    const glm::mat3 rz{{cz, sz, 0}, {-sz, cz, 0}, {0, 0, 1}};
    return rz * ry * rx;
}

struct HeadPlacement {
    glm::mat3 pose{1.0f};
    float unit = 1.0f;  // model units per head centimetre
    glm::vec3 pivot{0.0f};

    HeadPlacement(const FaceOptions& options, const Anatomy& anatomy) : pivot(anatomy.spineTop)
    {
        const glm::vec3& rotation = options.rotationDegrees;
        const bool finite = std::isfinite(rotation.x) && std::isfinite(rotation.y) && std::isfinite(rotation.z);
        const glm::vec3 degrees = finite ? rotation : glm::vec3(0.0f);
        pose = poseMatrix(degrees);
        const float scale = options.scale > 0.0f && std::isfinite(options.scale) ? options.scale : 1.0f;
        unit = 0.25f * scale / kHeadHeightCm;
    }
    glm::vec3 operator()(const glm::vec3& p) const { return unit * (pose * (p - pivot) + pivot); }
    // A placed point back in head centimetres.
    glm::vec3 unplace(const glm::vec3& p) const { return glm::transpose(pose) * (p / unit - pivot) + pivot; }
    // A displacement (head centimetres) as the placed model moves.
    glm::vec3 placeOffset(const glm::vec3& d) const { return unit * (pose * d); }
};

}  // namespace fdp::facegen::detail
