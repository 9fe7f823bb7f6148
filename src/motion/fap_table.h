#pragma once

// The 66 low-level MPEG-4 Facial Animation Parameters (FAPs 3 to 68, ISO/IEC 14496-2): what each moves, in which
// unit and direction, and the value the morph targets are stored at. Sources and the sign conventions chosen where
// the public tables disagree: docs/motion-cloning.md, "The FAP table". Plain C++20 + GLM, no Qt.
//
// Directions are in the MPEG-4 neutral face's axes (y up, gaze along +z, the face's left at +x); a model in
// other axes is handled through its face frame (fdp/face_frame.h). Rotations (eyeballs, head, tongue roll) give
// the axis of a positive rotation instead, right-handed.

#include <glm/vec3.hpp>

#include <span>
#include <string_view>

namespace fdp::motion {

// Units of FAP values (section 2 of shared/mpeg4-feature-points.md): each distance unit is its neutral-face
// distance / 1024; AU is 1e-5 rad.
enum class FapUnit { MNS, MW, ES, ENS, IRISD, AU };

// The Motion panel's groups.
enum class FapGroup { Jaw, Lips, Eyes, Brows, Cheeks, Tongue, Head, Nose, Ears };

struct FapInfo {
    int number = 0;                // 3 .. 68
    std::string_view name;         // "open_jaw", the standard's name
    std::string_view description;  // "Vertical jaw displacement (does not affect mouth opening)"
    FapUnit unit = FapUnit::MNS;
    bool bidirectional = true;  // false: only values >= 0 are meaningful (open_jaw, thrust_jaw, eyelids closing)
    bool rotation = false;      // true: `direction` is a rotation axis (AU values), else a displacement direction
    glm::vec3 direction{0.0f};  // unit; the motion of the point for a positive value
    std::string_view point;     // the feature point it moves ("2.1"); 7.1 (the pivot) for head rotations
    FapGroup group = FapGroup::Jaw;
    // The value morph targets are stored at, and the slider's range [minValue, maxValue] in FAP units. fullValue
    // is a strong but natural extreme (the jaw open about a mouth-to-nose distance, an eyelid closed).
    float fullValue = 0.0f;
    float minValue = 0.0f;
    float maxValue = 0.0f;
};

// FAPs 3..68 in number order; never empty, valid for the program's lifetime.
std::span<const FapInfo> lowLevelFaps();
// nullptr for a number that is not 3..68.
const FapInfo* findFap(int number);
// The FAP with that standard name ("open_jaw"), or nullptr.
const FapInfo* findFap(std::string_view name);

std::string_view unitName(FapUnit unit);     // "MNS", "MW", "ES", "ENS", "IRISD", "AU"
std::string_view groupName(FapGroup group);  // "Jaw", "Lips", ...

inline constexpr int kFirstLowLevelFap = 3;
inline constexpr int kLastFap = 68;
inline constexpr int kLowLevelFapCount = 66;

}  // namespace fdp::motion
