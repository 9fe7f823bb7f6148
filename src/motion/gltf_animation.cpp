#include "gltf_document.h"

#include <algorithm>
#include <cmath>

namespace fdp::motion::gltf {

namespace {

constexpr float kSamplesPerSecond = 30.0f;

// Every keyframe's time and evenly spaced times between them, at least kSamplesPerSecond.
std::vector<float> sampleTimes(const CleanSequence& sequence)
{
    std::vector<float> times;
    for (std::size_t k = 0; k + 1 < sequence.keyframes.size(); ++k) {
        const float a = sequence.keyframes[k]->time, b = sequence.keyframes[k + 1]->time;
        const int steps = std::max(1, int(std::ceil((b - a) * kSamplesPerSecond)));
        for (int i = 0; i < steps; ++i)
            times.push_back(a + (b - a) * float(i) / float(steps));
    }
    times.push_back(sequence.keyframes.back()->time);
    return times;
}

}  // namespace

bool addAnimation(Document& d, const ExportPlan& plan, const CleanSequence& sequence,
                  std::span<const AnimatedNode> nodes)
{
    const bool anyTargets =
        std::any_of(nodes.begin(), nodes.end(), [](const AnimatedNode& n) { return !n.faps.empty(); });
    if (sequence.keyframes.size() < 2 || !anyTargets)
        return false;
    // poseAt blends over the keyframes as given; the clean ones are a subsequence of them, in order.
    std::vector<Keyframe> keyframes;
    for (const Keyframe* k : sequence.keyframes)
        keyframes.push_back(*k);
    const std::vector<float> times = sampleTimes(sequence);
    std::vector<Pose> poses;
    poses.reserve(times.size());
    for (float t : times)
        poses.push_back(poseAt(keyframes, t));
    const int input = d.floatAccessor(times, true);
    nlohmann::json samplers = nlohmann::json::array(), channels = nlohmann::json::array();
    for (const AnimatedNode& node : nodes) {
        if (node.faps.empty())
            continue;
        std::vector<float> weights;
        weights.reserve(times.size() * node.faps.size());
        for (const Pose& pose : poses)
            for (std::size_t f : node.faps)
                weights.push_back(pose[plan.faps[f].fap] / plan.faps[f].value);
        samplers.push_back(
            {{"input", input}, {"output", d.floatAccessor(weights, false)}, {"interpolation", "LINEAR"}});
        channels.push_back({{"sampler", samplers.size() - 1}, {"target", {{"node", node.node}, {"path", "weights"}}}});
    }
    if (channels.empty())
        return false;
    d.add("animations", {{"name", "Play"}, {"samplers", std::move(samplers)}, {"channels", std::move(channels)}});
    return true;
}

}  // namespace fdp::motion::gltf
