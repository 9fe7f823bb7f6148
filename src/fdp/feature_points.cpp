#include "feature_points.h"

#include <array>
#include <charconv>
#include <cstddef>
#include <vector>

namespace fdp {
namespace {

constexpr FaceSide M = FaceSide::Midline;
constexpr FaceSide L = FaceSide::Left;
constexpr FaceSide R = FaceSide::Right;

struct Row {
    int group;
    int index;
    const char* description;
    int partnerGroup;  // 0: no partner
    int partnerIndex;
    FaceSide side;
};

// From the facts file, section 1. The partners there are [SRC]/[2SRC] for the FAP-driven points and follow the
// left/right wording for the others; which of 9.4/9.5 is the right one is [MEM].
constexpr Row kRows[] = {
    {2, 1, "Bottom of the chin", 0, 0, M},
    {2, 2, "Middle point of inner upper lip contour", 0, 0, M},
    {2, 3, "Middle point of inner lower lip contour", 0, 0, M},
    {2, 4, "Left corner of inner lip contour", 2, 5, L},
    {2, 5, "Right corner of inner lip contour", 2, 4, R},
    {2, 6, "Midpoint between f.p. 2.2 and 2.4 in the inner upper lip contour", 2, 7, L},
    {2, 7, "Midpoint between f.p. 2.2 and 2.5 in the inner upper lip contour", 2, 6, R},
    {2, 8, "Midpoint between f.p. 2.3 and 2.4 in the inner lower lip contour", 2, 9, L},
    {2, 9, "Midpoint between f.p. 2.3 and 2.5 in the inner lower lip contour", 2, 8, R},
    {2, 10, "Chin boss", 0, 0, M},
    {2, 11, "Chin left corner", 2, 12, L},
    {2, 12, "Chin right corner", 2, 11, R},
    {2, 13, "Left corner of jaw bone", 2, 14, L},
    {2, 14, "Right corner of jaw bone", 2, 13, R},

    {3, 1, "Center of upper inner left eyelid", 3, 2, L},
    {3, 2, "Center of upper inner right eyelid", 3, 1, R},
    {3, 3, "Center of lower inner left eyelid", 3, 4, L},
    {3, 4, "Center of lower inner right eyelid", 3, 3, R},
    {3, 5, "Center of the pupil of left eye", 3, 6, L},
    {3, 6, "Center of the pupil of right eye", 3, 5, R},
    {3, 7, "Left corner of left eye (outer corner)", 3, 12, L},
    {3, 8, "Left corner of right eye (inner corner)", 3, 11, R},
    {3, 9, "Center of lower outer left eyelid", 3, 10, L},
    {3, 10, "Center of lower outer right eyelid", 3, 9, R},
    {3, 11, "Right corner of left eye (inner corner)", 3, 8, L},
    {3, 12, "Right corner of right eye (outer corner)", 3, 7, R},
    {3, 13, "Center of upper outer left eyelid", 3, 14, L},
    {3, 14, "Center of upper outer right eyelid", 3, 13, R},

    {4, 1, "Right corner of left eyebrow (inner end)", 4, 2, L},
    {4, 2, "Left corner of right eyebrow (inner end)", 4, 1, R},
    {4, 3, "Uppermost point of the left eyebrow", 4, 4, L},
    {4, 4, "Uppermost point of the right eyebrow", 4, 3, R},
    {4, 5, "Left corner of left eyebrow (outer end)", 4, 6, L},
    {4, 6, "Right corner of right eyebrow (outer end)", 4, 5, R},

    {5, 1, "Center of the left cheek", 5, 2, L},
    {5, 2, "Center of the right cheek", 5, 1, R},
    {5, 3, "Left cheek bone", 5, 4, L},
    {5, 4, "Right cheek bone", 5, 3, R},

    {6, 1, "Tip of the tongue", 0, 0, M},
    {6, 2, "Center of the tongue body", 0, 0, M},
    {6, 3, "Left border of the tongue", 6, 4, L},
    {6, 4, "Right border of the tongue", 6, 3, R},

    {7, 1, "Top of spine (center of head rotation)", 0, 0, M},

    {8, 1, "Middle point of outer upper lip contour", 0, 0, M},
    {8, 2, "Middle point of outer lower lip contour", 0, 0, M},
    {8, 3, "Left corner of outer lip contour", 8, 4, L},
    {8, 4, "Right corner of outer lip contour", 8, 3, R},
    {8, 5, "Midpoint between f.p. 8.3 and 8.1 in outer upper lip contour", 8, 6, L},
    {8, 6, "Midpoint between f.p. 8.4 and 8.1 in outer upper lip contour", 8, 5, R},
    {8, 7, "Midpoint between f.p. 8.3 and 8.2 in outer lower lip contour", 8, 8, L},
    {8, 8, "Midpoint between f.p. 8.4 and 8.2 in outer lower lip contour", 8, 7, R},
    {8, 9, "Right high point of Cupid's bow", 8, 10, R},
    {8, 10, "Left high point of Cupid's bow", 8, 9, L},

    {9, 1, "Left nostril border", 9, 2, L},
    {9, 2, "Right nostril border", 9, 1, R},
    {9, 3, "Nose tip", 0, 0, M},
    {9, 4, "Bottom right edge of nose", 9, 5, R},
    {9, 5, "Bottom left edge of nose", 9, 4, L},
    {9, 6, "Right upper edge of nose bone", 9, 7, R},
    {9, 7, "Left upper edge of nose bone", 9, 6, L},
    {9, 8, "Top of the upper teeth", 0, 0, M},
    {9, 9, "Bottom of the lower teeth", 0, 0, M},
    {9, 10, "Bottom of the upper teeth", 0, 0, M},
    {9, 11, "Top of the lower teeth", 0, 0, M},
    {9, 12, "Middle lower edge of nose bone (or nose bump)", 0, 0, M},
    {9, 13, "Left lower edge of nose bone", 9, 14, L},
    {9, 14, "Right lower edge of nose bone", 9, 13, R},
    {9, 15, "Bottom middle edge of nose", 0, 0, M},

    {10, 1, "Top of left ear", 10, 2, L},
    {10, 2, "Top of right ear", 10, 1, R},
    {10, 3, "Back of left ear", 10, 4, L},
    {10, 4, "Back of right ear", 10, 3, R},
    {10, 5, "Bottom of left ear lobe", 10, 6, L},
    {10, 6, "Bottom of right ear lobe", 10, 5, R},
    {10, 7, "Lower contact point between left lobe and face", 10, 8, L},
    {10, 8, "Lower contact point between right lobe and face", 10, 7, R},
    {10, 9, "Upper contact point between left ear and face", 10, 10, L},
    {10, 10, "Upper contact point between right ear and face", 10, 9, R},

    {11, 1, "Middle border between hair and forehead", 0, 0, M},
    {11, 2, "Right border between hair and forehead", 11, 3, R},
    {11, 3, "Left border between hair and forehead", 11, 2, L},
    {11, 4, "Top of skull", 0, 0, M},
    {11, 5, "Hair thickness over f.p. 11.4", 0, 0, M},
    {11, 6, "Back of skull", 0, 0, M},
};

static_assert(std::size(kRows) == kStandardPointCount);

// Index 0 is group 2. Group 12 is visage's (FDP.cpp), not the standard's.
constexpr std::array<int, 11> kGroupSizes = {14, 14, 6, 4, 4, 1, 10, 15, 10, 6, 47};
constexpr std::array<std::string_view, 11> kGroupNames = {
    "chin, jaw, inner lips",
    "eyes",
    "eyebrows",
    "cheeks",
    "tongue",
    "head rotation",
    "outer lips",
    "nose",
    "ears",
    "head",
    "visage extra (non-standard)",
};

struct Catalogue {
    std::vector<std::string> descriptions;  // group 12's generated text; reserved up front so views stay valid
    std::vector<FeaturePointInfo> points;
    std::array<int, 11> groupStart{};
};

Catalogue buildCatalogue()
{
    Catalogue c;
    c.descriptions.reserve(kVisagePointCount);
    for (const Row& row : kRows) {
        FeaturePointInfo info;
        info.id = {row.group, row.index};
        info.description = row.description;
        info.groupName = kGroupNames[static_cast<std::size_t>(row.group - kFirstGroup)];
        if (row.partnerGroup != 0)
            info.partner = FeaturePointId{row.partnerGroup, row.partnerIndex};
        info.side = row.side;
        c.points.push_back(info);
    }
    for (int i = 1; i <= kVisagePointCount; ++i)
        c.descriptions.push_back("visage extra point 12." + std::to_string(i));
    for (int i = 1; i <= kVisagePointCount; ++i) {
        FeaturePointInfo info;
        info.id = {kVisageGroup, i};
        info.description = c.descriptions[static_cast<std::size_t>(i - 1)];
        info.groupName = kGroupNames.back();
        info.side = FaceSide::Unknown;
        info.standard = false;
        c.points.push_back(info);
    }
    int start = 0;
    for (std::size_t g = 0; g < kGroupSizes.size(); ++g) {
        c.groupStart[g] = start;
        start += kGroupSizes[g];
    }
    return c;
}

const Catalogue& catalogue()
{
    static const Catalogue c = buildCatalogue();
    return c;
}

}  // namespace

std::span<const FeaturePointInfo> allFeaturePoints() { return catalogue().points; }

std::span<const FeaturePointInfo> standardFeaturePoints() { return allFeaturePoints().first(kStandardPointCount); }

int groupSize(int group)
{
    if (group < kFirstGroup || group > kVisageGroup)
        return 0;
    return kGroupSizes[static_cast<std::size_t>(group - kFirstGroup)];
}

std::string_view groupName(int group)
{
    if (group < kFirstGroup || group > kVisageGroup)
        return {};
    return kGroupNames[static_cast<std::size_t>(group - kFirstGroup)];
}

int catalogueIndex(FeaturePointId id)
{
    if (id.index < 1 || id.index > groupSize(id.group))
        return -1;
    return catalogue().groupStart[static_cast<std::size_t>(id.group - kFirstGroup)] + id.index - 1;
}

const FeaturePointInfo* findFeaturePoint(FeaturePointId id)
{
    const int i = catalogueIndex(id);
    return i < 0 ? nullptr : &catalogue().points[static_cast<std::size_t>(i)];
}

std::optional<FeaturePointId> mirrorPartner(FeaturePointId id)
{
    const FeaturePointInfo* info = findFeaturePoint(id);
    return info ? info->partner : std::nullopt;
}

std::optional<FeaturePointId> parseFeaturePointId(std::string_view text)
{
    // from_chars alone would accept "-1" and stop early on "8.1x"; the id must be exactly digits '.' digits.
    const auto isDigits = [](std::string_view s) {
        if (s.empty() || s.size() > 9)
            return false;
        for (char ch : s)
            if (ch < '0' || ch > '9')
                return false;
        return true;
    };
    const std::size_t dot = text.find('.');
    if (dot == std::string_view::npos)
        return std::nullopt;
    const std::string_view g = text.substr(0, dot);
    const std::string_view i = text.substr(dot + 1);
    if (!isDigits(g) || !isDigits(i))
        return std::nullopt;
    FeaturePointId id;
    std::from_chars(g.data(), g.data() + g.size(), id.group);
    std::from_chars(i.data(), i.data() + i.size(), id.index);
    return id;
}

std::string formatFeaturePointId(FeaturePointId id)
{
    return std::to_string(id.group) + '.' + std::to_string(id.index);
}

}  // namespace fdp
