#pragma once

// A face's MPEG-4 motion as morph targets: for each FAP, the displacement of every vertex it moves (of every
// surface) when that FAP alone has the value `value`. Posing adds each target scaled linearly by
// (FAP value / target value), as MPEG-4's Face Animation Tables do within one interval. Stored beside a face
// as NAME.morphs.json (motion_file.h). Plain C++20 + GLM, no Qt.

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace fdp::motion {

// The displacements of one surface, sparse: vertices[i] moves by offsets[i] (model units, world space).
struct SurfaceDisplacement {
    int surface = 0;
    std::vector<std::uint32_t> vertices;  // ascending, no repeats
    std::vector<glm::vec3> offsets;       // one per vertex
};

struct MorphTarget {
    int fap = 0;                                // 3..68
    float value = 0.0f;                         // the FAP value (in its units) the offsets are for; never 0
    std::vector<SurfaceDisplacement> surfaces;  // ascending surface index, each at most once
};

struct MotionSet {
    // The surfaces of the model it was made for (name and vertex count, in the model's order), so a motion file
    // can be checked against the model it is used with.
    struct SurfaceRecord {
        std::string name;
        std::size_t vertexCount = 0;
    };
    std::vector<SurfaceRecord> surfaces;
    std::vector<MorphTarget> targets;  // ascending fap, each at most once

    const MorphTarget* find(int fap) const;
    bool empty() const { return targets.empty(); }
};

// FAP values, indexed by FAP number (0..2 unused): the artist's sliders, a preset, a frame of the test sequence.
struct Pose {
    std::array<float, 69> values{};
    float& operator[](int fap) { return values[std::size_t(fap)]; }
    float operator[](int fap) const { return values[std::size_t(fap)]; }
    bool neutral() const;
};

// positions[s] = neutral[s] + sum over targets of (pose[fap] / value) * offsets. `positions` is resized to the
// neutral model; surfaces or vertices the motion names beyond the model are ignored. One pass over the moved
// vertices only: cheap enough for a slider at 100k vertices (bench/motion_bench).
void applyPose(const MotionSet& motion, const Pose& pose, std::span<const std::span<const glm::vec3>> neutral,
               std::vector<std::vector<glm::vec3>>& positions);

// Into positions already equal to the neutral model (same sizes): only adds. For callers that keep one buffer.
void addPose(const MotionSet& motion, const Pose& pose, std::vector<std::vector<glm::vec3>>& positions);

}  // namespace fdp::motion
