#pragma once

// The pupil (3.5, 3.6) on the eyeball itself. Realistic eyes are often an eyeball whose iris is a shallow dish and,
// around it, a clear cornea shell a few millimetres in front (another connected part of the same surface): the
// pupil is the centre of the iris, behind the cornea. Along the eye's axis (through the centre of the eye
// eye's parts, looking the way the face looks) each part's front crossing is found; the pupil is the deepest of them,
// so a shell in front of the eyeball is passed through, and an eye that is one ball is its front-most point.
// Plain C++20 + GLM.

#include "assist/mesh_index.h"

#include <glm/vec3.hpp>

namespace fdp::detect {

// The pupil vertex of the eye on `eyeSurface` near `near` (the parts of the surface with a vertex within `radius`
// of it: one eye when a surface holds both) for a face looking along `front` (unit); {-1, -1} when no part
// crosses the axis in front of the eye's centre, or the pupil found lies farther than `radius` from `near`.
VertexRef eyeballPupil(const assist::MeshIndex& target, int eyeSurface, const glm::vec3& near, const glm::vec3& front,
                       float radius);

}  // namespace fdp::detect
