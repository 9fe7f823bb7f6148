#pragma once

// Comparing rendered images with the baselines in tests/render/baselines/ and measuring what a draw changed.
// FDP_UPDATE_BASELINES=1 writes the baselines instead; look at every one before committing it.
#include "image/png_io.h"

#include <glm/vec4.hpp>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace fdp::render::test {

inline const std::string kBaselineDir = FDP_TEST_DATA_DIR "/../render/baselines";
inline const std::string kOutputDir = FDP_BINARY_DIR "/render_test_output";

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;
    glm::ivec4 at(int x, int y) const
    {
        const std::uint8_t* p = rgba.data() + (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4;
        return {p[0], p[1], p[2], p[3]};
    }
};

inline bool differs(const std::uint8_t* a, const std::uint8_t* b)
{
    for (int c = 0; c < 4; ++c)
        if (std::abs(int(a[c]) - int(b[c])) > 16)
            return true;
    return false;
}

inline bool differsAt(const Image& a, const Image& b, int x, int y)
{
    const std::size_t i = (std::size_t(y) * std::size_t(a.width) + std::size_t(x)) * 4;
    return differs(a.rgba.data() + i, b.rgba.data() + i);
}

inline void writeImage(const std::string& path, const Image& image)
{
    image::TextureImage t{image.width, image.height, image.rgba};
    std::string error;
    EXPECT_TRUE(writePngFile(path, t, &error)) << error;
}

// Fails when more than 0.5 % of the pixels differ by more than 16 in a channel, or when the baseline is missing;
// then writes <name>.actual.png and <name>.diff.png (differences in red over a faded baseline) to the build tree.
inline void expectMatchesBaseline(const std::string& name, const Image& actual)
{
    const std::string baselinePath = kBaselineDir + "/" + name + ".png";
    const char* update = std::getenv("FDP_UPDATE_BASELINES");
    if (update && std::string(update) == "1") {
        std::filesystem::create_directories(kBaselineDir);
        writeImage(baselinePath, actual);
        std::cout << "[ baseline ] wrote " << baselinePath << '\n';
        return;
    }
    std::filesystem::create_directories(kOutputDir);
    const std::string actualPath = kOutputDir + "/" + name + ".actual.png";
    const std::string diffPath = kOutputDir + "/" + name + ".diff.png";
    image::TextureImage baseline;
    std::string error;
    if (!readPngFile(baselinePath, baseline, &error)) {
        writeImage(actualPath, actual);
        ADD_FAILURE() << "no baseline " << baselinePath << " (" << error << "); the image is in " << actualPath
                      << "; run with FDP_UPDATE_BASELINES=1 to accept it after looking at it";
        return;
    }
    if (baseline.width != actual.width || baseline.height != actual.height) {
        writeImage(actualPath, actual);
        ADD_FAILURE() << name << ": baseline is " << baseline.width << "x" << baseline.height << ", the image "
                      << actual.width << "x" << actual.height << "; actual: " << actualPath;
        return;
    }
    Image diff{actual.width, actual.height, std::vector<std::uint8_t>(actual.rgba.size())};
    std::size_t different = 0;
    for (std::size_t i = 0; i < actual.rgba.size(); i += 4) {
        const bool d = differs(actual.rgba.data() + i, baseline.rgba.data() + i);
        different += d;
        const std::uint8_t grey = std::uint8_t((baseline.rgba[i] + baseline.rgba[i + 1] + baseline.rgba[i + 2]) / 9);
        diff.rgba[i] = d ? 255 : grey;
        diff.rgba[i + 1] = d ? 0 : grey;
        diff.rgba[i + 2] = d ? 0 : grey;
        diff.rgba[i + 3] = 255;
    }
    const std::size_t total = std::size_t(actual.width) * std::size_t(actual.height);
    if (double(different) > 0.005 * double(total)) {
        writeImage(actualPath, actual);
        writeImage(diffPath, diff);
        ADD_FAILURE() << name << ": " << different << " of " << total << " pixels differ from " << baselinePath
                      << "\n  actual: " << actualPath << "\n  diff:   " << diffPath;
    }
}

// Width in pixels of what differs from `plain` along row y, from the first changed pixel to the last.
inline int changedRun(const Image& a, const Image& plain, int y)
{
    int first = -1, last = -1;
    for (int x = 0; x < a.width; ++x)
        if (differs(a.rgba.data() + (std::size_t(y) * std::size_t(a.width) + std::size_t(x)) * 4,
                    plain.rgba.data() + (std::size_t(y) * std::size_t(a.width) + std::size_t(x)) * 4)) {
            if (first < 0)
                first = x;
            last = x;
        }
    return first < 0 ? 0 : last - first + 1;
}

// Width in pixels of the unbroken run of pixels that differ from `plain` along row y through x: one marker's
// width when others on the row do not touch it. 0 when (x, y) itself is unchanged.
inline int runThrough(const Image& a, const Image& plain, int x, int y)
{
    if (!differsAt(a, plain, x, y))
        return 0;
    int first = x, last = x;
    while (first > 0 && differsAt(a, plain, first - 1, y))
        --first;
    while (last + 1 < a.width && differsAt(a, plain, last + 1, y))
        ++last;
    return last - first + 1;
}

}  // namespace fdp::render::test
