#include "face_frame.h"

#include <glm/geometric.hpp>

#include <algorithm>

namespace fdp {
namespace {

// The nose tip must stand out of the eye-mouth line by this fraction of its length to define "forward"; a
// real nose stands out by a third or more.
constexpr float kMinProtrusion = 0.05f;

struct Mean {
    glm::dvec3 sum{0.0};
    int count = 0;

    void add(const glm::vec3& p)
    {
        sum += glm::dvec3(p);
        ++count;
    }
    glm::vec3 value() const { return glm::vec3(sum / double(count)); }
};

// Midline points of `groups` and midpoints of their complete mirror pairs.
Mean centreOf(const std::map<FeaturePointId, glm::vec3>& points, std::initializer_list<int> groups)
{
    Mean mean;
    for (const auto& [id, p] : points) {
        const FeaturePointInfo* info = findFeaturePoint(id);
        if (!info || std::find(groups.begin(), groups.end(), id.group) == groups.end())
            continue;
        if (info->side == FaceSide::Midline) {
            mean.add(p);
        } else if (info->side == FaceSide::Left && info->partner) {
            const auto partner = points.find(*info->partner);
            if (partner != points.end())
                mean.add((p + partner->second) * 0.5f);
        }
    }
    return mean;
}

}  // namespace

float FaceFrame::lateral(const glm::vec3& p) const { return glm::dot(p - midplanePoint, left); }

FaceFrameResult buildFaceFrame(const std::map<FeaturePointId, glm::vec3>& points)
{
    FaceFrameResult result;
    const Mean lower = centreOf(points, {2, 8});  // mouth and chin
    const Mean upper = centreOf(points, {3, 4});  // eyes and brows
    if (lower.count == 0 || upper.count == 0) {
        result.whyNotUp =
            "too few points to tell up from down: it needs a midline point or a left/right pair of the mouth or "
            "chin (groups 2, 8) and a left/right pair of the eyes or brows (groups 3, 4)";
        result.whyNotLeft = result.whyNotUp;
        return result;
    }
    const glm::vec3 rise = upper.value() - lower.value();
    const float scale = glm::length(rise);
    if (!(scale > 0.0f)) {
        result.whyNotUp = "the eyes and the mouth are at the same place: cannot tell up from down";
        result.whyNotLeft = result.whyNotUp;
        return result;
    }
    FaceFrame frame;
    frame.up = rise / scale;
    frame.scale = scale;

    const auto nose = points.find({9, 3});
    if (nose == points.end()) {
        result.whyNotLeft =
            "cannot tell the face's left from its right without 9.3 (nose tip), which shows "
            "which way the face looks";
    } else {
        glm::vec3 out = nose->second - (upper.value() + lower.value()) * 0.5f;
        out -= frame.up * glm::dot(out, frame.up);
        if (!(glm::length(out) > kMinProtrusion * scale)) {
            result.whyNotLeft =
                "9.3 (nose tip) does not stand out of the line from the mouth to the eyes: cannot "
                "tell which way the face looks";
        } else {
            frame.hasLeft = true;
            frame.forward = glm::normalize(out);
            frame.left = glm::normalize(glm::cross(frame.up, frame.forward));
            Mean mid;
            for (const auto& [id, p] : points) {
                const FeaturePointInfo* info = findFeaturePoint(id);
                if (!info)
                    continue;
                if (info->side == FaceSide::Midline) {
                    mid.add(p);
                } else if (info->side == FaceSide::Left && info->partner) {
                    const auto partner = points.find(*info->partner);
                    if (partner != points.end())
                        mid.add((p + partner->second) * 0.5f);
                }
            }
            frame.midplanePoint = mid.value();  // 9.3 at least
        }
    }
    result.frame = frame;
    return result;
}

}  // namespace fdp
