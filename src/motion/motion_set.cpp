#include "motion_set.h"

#include <algorithm>

namespace fdp::motion {

const MorphTarget* MotionSet::find(int fap) const
{
    auto it = std::lower_bound(targets.begin(), targets.end(), fap,
                               [](const MorphTarget& t, int number) { return t.fap < number; });
    return it != targets.end() && it->fap == fap ? &*it : nullptr;
}

bool Pose::neutral() const
{
    return std::all_of(values.begin(), values.end(), [](float v) { return v == 0.0f; });
}

void addPose(const MotionSet& motion, const Pose& pose, std::vector<std::vector<glm::vec3>>& positions)
{
    for (const MorphTarget& target : motion.targets) {
        if (target.fap < 0 || target.fap >= int(pose.values.size()) || target.value == 0.0f)
            continue;
        const float weight = pose[target.fap] / target.value;
        if (weight == 0.0f)
            continue;
        for (const SurfaceDisplacement& d : target.surfaces) {
            if (d.surface < 0 || std::size_t(d.surface) >= positions.size())
                continue;
            std::vector<glm::vec3>& out = positions[std::size_t(d.surface)];
            const std::size_t n = std::min(d.vertices.size(), d.offsets.size());
            for (std::size_t i = 0; i < n; ++i)
                if (d.vertices[i] < out.size())
                    out[d.vertices[i]] += weight * d.offsets[i];
        }
    }
}

void applyPose(const MotionSet& motion, const Pose& pose, std::span<const std::span<const glm::vec3>> neutral,
               std::vector<std::vector<glm::vec3>>& positions)
{
    positions.resize(neutral.size());
    for (std::size_t s = 0; s < neutral.size(); ++s)
        positions[s].assign(neutral[s].begin(), neutral[s].end());
    addPose(motion, pose, positions);
}

}  // namespace fdp::motion
