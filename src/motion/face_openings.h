#pragma once

// The openings of a face, judged from its neutral feature points: the mouth line between the inner lip corners
// (through the middles of the inner contours 2.2-2.9) and each eye's slit between its corners (through the middle
// of its lid centres). Cloning uses them to tell the upper eyelid from the lower; the motion check to forgive
// triangles stretched across an opening. Also the per-vertex region labels cloning keeps apart. Internal to
// fdp_motion. Plain C++20 + GLM.

#include "fdp/fdp_file.h"
#include "fdp/face_frame.h"
#include "fdp/feature_points.h"
#include "fdp/model_geometry.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

namespace fdp::motion::detail {

// Every defined point at its model vertex's position when it names one the model has, else at its stored
// position (position-only points); non-finite positions are left out.
std::map<FeaturePointId, glm::vec3> pointPositions(const FdpFile& points, const ModelGeometry& model);

// A line from one corner to the other, bent through the knots between, seen along the face's forward axis.
class OpeningLine {
public:
    OpeningLine() = default;
    // Invalid when a corner is missing, the corners coincide, or `up` is not usable.
    OpeningLine(const glm::vec3& start, const glm::vec3& end, const std::vector<glm::vec3>& knots, const glm::vec3& up);

    bool valid() const { return m_valid; }
    float length() const { return m_length; }
    // 0 at the start corner, 1 at the end corner.
    float along(const glm::vec3& p) const;
    // Signed distance above the line (along the face's up), the line held level beyond the corners.
    float height(const glm::vec3& p) const;
    // Signed distance in front of the line's own plane (along forward).
    float depth(const glm::vec3& p) const;
    // Distance in space to the line through the corners and the knots.
    float distance(const glm::vec3& p) const;

private:
    bool m_valid = false;
    glm::vec3 m_start{0.0f}, m_axis{1, 0, 0}, m_up{0, 1, 0}, m_forward{0, 0, 1};
    float m_length = 0.0f;
    std::vector<glm::vec2> m_knots;  // (along, height above the straight line), ascending along, ends included
    std::vector<glm::vec3> m_path;   // the corners and the knots in space, in the same order
};

struct FaceOpenings {
    std::optional<FaceFrame> frame;
    OpeningLine mouth;      // 2.5 -> 2.4
    OpeningLine eyes[2];    // left 3.11 -> 3.7, right 3.12 -> 3.8
    float mouthWidth = 0;   // |8.3 - 8.4|, else the inner corners' distance
    glm::vec3 occlusal{0};  // a point between the upper and the lower teeth
    bool hasOcclusal = false;
};

FaceOpenings faceOpenings(const std::map<FeaturePointId, glm::vec3>& points);

// The region labels of cloning: a target vertex of one side never takes its motion from the other side.
enum Label : std::uint8_t {
    kUpperLip = 1,
    kLowerLip = 2,
    kUpperLid = 4,
    kLowerLid = 8,
    kUpperTeeth = 16,
    kLowerTeeth = 32,
};
inline bool compatible(std::uint8_t target, std::uint8_t source)
{
    const auto opposed = [&](int a, int b) { return ((target & a) && (source & b)) || ((target & b) && (source & a)); };
    return !opposed(kUpperLip, kLowerLip) && !opposed(kUpperLid, kLowerLid) && !opposed(kUpperTeeth, kLowerTeeth);
}

// Eyelid side of a skin vertex near an eye slit (kUpperLid, kLowerLid or 0).
std::uint8_t lidLabel(const FaceOpenings& openings, const glm::vec3& p);

}  // namespace fdp::motion::detail
