#pragma once

// Reading a VRML97 file with Coin3D and collecting what its IndexedFaceSets hold in world space, for the
// differential test (coin_diff_test.cpp) and the count tool the real-file check runs (coin_counts.cpp).

#include <glm/vec3.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace fdp::coin {

struct FaceSet {
    std::size_t pointCount = 0;
    std::size_t triangleCount = 0;
    std::vector<glm::dvec3> points;  // world space
};

struct CoinScene {
    bool ok = false;
    std::string messages;  // what Coin said while reading
    std::vector<FaceSet> faceSets;
};

// Reads `path` (the file's folder first on Coin's search path, so relative Inlines resolve) with every LOD
// showing its first level, as fdpedit does. Starts Coin on first use. `ok` is false when Coin refuses the file.
CoinScene readWithCoin(const std::string& path);

// The same for text in memory; `firstLevel` false leaves the LOD ranges as the text gives them.
CoinScene readTextWithCoin(const std::string& text, bool firstLevel);

// The animation nodes Coin made of a file (motion/animated_vrml.h's output): every CoordinateInterpolator with
// its DEF name, the counts of its key and keyValue, the DEF name of the node its set_fraction is routed from and
// of the Coordinate its value_changed is routed to (empty when not routed); every TimeSensor.
struct CoinInterpolator {
    std::string name;
    std::size_t keys = 0;
    std::size_t keyValues = 0;
    std::string fractionFrom;
    std::string valueTo;
};
struct CoinTimeSensor {
    std::string name;
    bool loop = false;
    double cycleInterval = 0.0;
};
struct CoinAnimation {
    bool ok = false;
    std::string messages;
    std::size_t faceSets = 0;
    std::vector<CoinInterpolator> interpolators;  // in file order
    std::vector<CoinTimeSensor> timeSensors;
};
CoinAnimation readAnimationWithCoin(const std::string& path);

// Ends what the first read started (SoDB::finish); later reads start Coin again.
void finishCoin();

}  // namespace fdp::coin
