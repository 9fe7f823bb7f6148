#pragma once

// The face's own axes, built from its feature points rather than from the model's axes, so a z-up export or a
// turned head is judged the same as the MPEG-4 neutral face (y up, gaze along +z, the face's left at +x).
//   up:      from the mouth and chin towards the eyes and brows;
//   forward: the nose tip's protrusion out of that line;
//   left:    up x forward (x = y x z in the neutral face).
// Only midline points and midpoints of mirror pairs enter up and the midplane, so left/right mistakes (the
// thing validation looks for) cannot tilt the frame.

#include "fdp/feature_points.h"

#include <glm/vec3.hpp>

#include <map>
#include <optional>
#include <string>

namespace fdp {

struct FaceFrame {
    glm::vec3 up{0.0f};  // unit
    float scale = 0.0f;  // mouth-to-eyes distance; tolerances are fractions of it
    bool hasLeft = false;
    glm::vec3 forward{0.0f}, left{0.0f};  // unit, when hasLeft
    glm::vec3 midplanePoint{0.0f};        // on the midplane, when hasLeft

    // Signed distance to the face's left of the midplane (negative: on the right). Needs hasLeft.
    float lateral(const glm::vec3& p) const;
};

struct FaceFrameResult {
    std::optional<FaceFrame> frame;  // empty: not even "up" could be built
    std::string whyNotUp;            // when frame is empty
    std::string whyNotLeft;          // when frame is empty or has no left
};

// `points`: the feature points to build from, at their (finite) positions on the model.
FaceFrameResult buildFaceFrame(const std::map<FeaturePointId, glm::vec3>& points);

}  // namespace fdp
