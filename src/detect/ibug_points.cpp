#include "ibug_points.h"

namespace fdp::detect {

namespace {

using enum LandmarkTag;

const std::vector<LandmarkPoint>& table()
{
    static const std::vector<LandmarkPoint> points = {
        {{2, 1}, {8}, Silhouette},
        {{2, 2}, {62}, Definition},
        {{2, 3}, {66}, Definition},
        {{2, 4}, {64}, Definition},
        {{2, 5}, {60}, Definition},
        {{2, 6}, {63}, Near},
        {{2, 7}, {61}, Near},
        {{2, 8}, {65}, Near},
        {{2, 9}, {67}, Near},
        {{2, 11}, {9, 10}, Silhouette},
        {{2, 12}, {6, 7}, Silhouette},
        {{2, 13}, {12, 13}, Silhouette},
        {{2, 14}, {3, 4}, Silhouette},
        {{3, 1}, {43, 44}, Near},
        {{3, 2}, {37, 38}, Near},
        {{3, 3}, {46, 47}, Near},
        {{3, 4}, {40, 41}, Near},
        {{3, 5}, {42, 43, 44, 45, 46, 47}, Near, true},
        {{3, 6}, {36, 37, 38, 39, 40, 41}, Near, true},
        {{3, 7}, {45}, Definition},
        {{3, 8}, {39}, Definition},
        {{3, 11}, {42}, Definition},
        {{3, 12}, {36}, Definition},
        {{4, 1}, {22}, Definition},
        {{4, 2}, {21}, Definition},
        {{4, 3}, {24}, Near},
        {{4, 4}, {19}, Near},
        {{4, 5}, {26}, Definition},
        {{4, 6}, {17}, Definition},
        {{8, 1}, {51}, Definition},
        {{8, 2}, {57}, Definition},
        {{8, 3}, {54}, Definition},
        {{8, 4}, {48}, Definition},
        {{8, 5}, {52, 53}, Near},
        {{8, 6}, {49, 50}, Near},
        {{8, 7}, {55, 56}, Near},
        {{8, 8}, {58, 59}, Near},
        {{8, 9}, {50}, Definition},
        {{8, 10}, {52}, Definition},
        {{9, 1}, {34}, Near},
        {{9, 2}, {32}, Near},
        {{9, 3}, {30}, Definition},
        {{9, 4}, {31}, Near},
        {{9, 5}, {35}, Near},
        {{9, 12}, {28, 29}, Near},
        {{9, 15}, {33}, Definition},
    };
    return points;
}

}  // namespace

std::span<const LandmarkPoint> landmarkPoints() { return table(); }

float tagWeight(LandmarkTag tag)
{
    switch (tag) {
        case Definition: return 1.0f;
        case Near: return 0.8f;
        case Silhouette: return 0.4f;
    }
    return 0.0f;
}

std::string_view tagText(LandmarkTag tag)
{
    switch (tag) {
        case Definition: return "landmark";
        case Near: return "near a landmark";
        case Silhouette: return "landmark on the silhouette";
    }
    return "";
}

}  // namespace fdp::detect
