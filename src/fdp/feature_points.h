#pragma once

// The MPEG-4 facial feature points (ISO/IEC 14496-2 Annex C, groups 2 to 11, 84 points) and visage's
// non-standard group 12 (47 points), with their descriptions, group names and mirror partners.
// Left and right are the face's own left and right; the face's left is +x.
// Descriptions follow the facts file (shared/mpeg4-feature-points.md, section 1); most of its wording is from memory of
// the standard ([MEM]) and must be checked against Annex C before it is frozen in the UI. Group 12 has generic text.

// Qt 6.4's moc cannot preprocess libstdc++ 12's <compare> (it stops in <concepts>); moc needs nothing from it,
// so headers with Q_OBJECT classes may include this one.
#ifndef Q_MOC_RUN
#include <compare>
#endif
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace fdp {

// "8.10" is group 8, index 10. Ordered by group, then index.
struct FeaturePointId {
    int group = 0;
    int index = 0;

    auto operator<=>(const FeaturePointId&) const = default;
};

// Which half of the face a point lies on. Unknown for group 12, whose geometry the catalogue does not record.
enum class FaceSide { Midline, Left, Right, Unknown };

struct FeaturePointInfo {
    FeaturePointId id;
    std::string_view description;
    std::string_view groupName;
    std::optional<FeaturePointId> partner;  // the point under x -> -x; empty for midline and group-12 points
    FaceSide side = FaceSide::Unknown;
    bool standard = true;  // false for visage's group 12
};

inline constexpr int kFirstGroup = 2;
inline constexpr int kLastStandardGroup = 11;
inline constexpr int kVisageGroup = 12;
inline constexpr int kStandardPointCount = 84;
inline constexpr int kVisagePointCount = 47;

// The 84 standard points then the 47 of group 12, in (group, index) order. Never empty; valid for the program's
// lifetime; safe to call from any thread.
std::span<const FeaturePointInfo> allFeaturePoints();
// The first 84 entries of allFeaturePoints(): groups 2 to 11.
std::span<const FeaturePointInfo> standardFeaturePoints();

// nullptr when `id` is in no group of the catalogue (13.1, 2.15, 0.0, ...).
const FeaturePointInfo* findFeaturePoint(FeaturePointId id);
// Position of `id` in allFeaturePoints(), or -1 when unknown. Writers use it to order points.
int catalogueIndex(FeaturePointId id);
// Empty for midline points, group-12 points and unknown ids.
std::optional<FeaturePointId> mirrorPartner(FeaturePointId id);

// Number of points in `group` (14 for group 2, 47 for group 12), 0 for any other group.
int groupSize(int group);
// "chin, jaw, inner lips", ..., empty for an unknown group.
std::string_view groupName(int group);

// Parses "<group>.<index>", both non-negative decimal integers with no sign, space or exponent: "8.10" is
// {8, 10} and "8.1" is {8, 1}. Checks syntax only, not the catalogue. Empty on any other text.
std::optional<FeaturePointId> parseFeaturePointId(std::string_view text);
// "8.10" for {8, 10}.
std::string formatFeaturePointId(FeaturePointId id);

}  // namespace fdp
