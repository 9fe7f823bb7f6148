// The eyes' texture: a procedural iris, so the guide face's pupils (3.5, 3.6) and lids read at a glance.
#include "face_generator.h"

#include <glm/common.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace fdp::facegen {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kPupil = 0.075f;  // radii in texture units (the cornea is the disc of radius 0.2)
constexpr float kIris = 0.2f;
constexpr float kLimbus = 0.025f;  // the dark ring's width inside the iris edge

// 0 below `edge - width/2`, 1 above `edge + width/2`, smooth between: anti-aliased edges.
float step(float edge, float width, float x) { return glm::smoothstep(edge - width * 0.5f, edge + width * 0.5f, x); }

// Deterministic value noise over the angle, for the iris fibres.
float fibres(float angle)
{
    float v = 0.0f;
    float amplitude = 0.5f;
    for (int octave = 0; octave < 4; ++octave) {
        const float frequency = float(23 << octave);
        v +=
            amplitude * std::sin(angle * frequency + float(octave) * 1.7f + std::sin(angle * float(5 + octave)) * 2.0f);
        amplitude *= 0.5f;
    }
    return 0.5f + 0.5f * v;  // about 0..1
}

glm::vec3 colourAt(float u, float v)
{
    const float dx = u - 0.5f;
    const float dy = v - 0.5f;
    const float r = std::sqrt(dx * dx + dy * dy);
    const float angle = std::atan2(dy, dx);
    const float aa = 1.5f / 256.0f;

    const glm::vec3 sclera{0.94f, 0.93f, 0.90f};
    // Hazel: a warm ring around the pupil fading to green-brown, streaked by the fibres.
    const float t = glm::clamp((r - kPupil) / (kIris - kPupil), 0.0f, 1.0f);
    glm::vec3 iris = glm::mix(glm::vec3(0.55f, 0.36f, 0.16f), glm::vec3(0.30f, 0.33f, 0.20f), t);
    iris *= 0.75f + 0.45f * fibres(angle + 0.04f * std::sin(r * 60.0f));
    // The collarette: a lighter ring a third of the way out.
    iris += glm::vec3(0.10f, 0.08f, 0.04f) * (1.0f - glm::clamp(std::abs(t - 0.3f) * 8.0f, 0.0f, 1.0f));
    // The limbal ring darkens the outer edge.
    iris *= 1.0f - 0.65f * step(kIris - kLimbus, kLimbus, r);
    const glm::vec3 pupil{0.03f, 0.03f, 0.035f};

    glm::vec3 c = glm::mix(pupil, iris, step(kPupil, aa, r));
    c = glm::mix(c, sclera, step(kIris, aa, r));
    return glm::clamp(c, 0.0f, 1.0f);
}

}  // namespace

IrisImage irisImage(int size)
{
    IrisImage image;
    size = std::max(size, 8);
    image.width = size;
    image.height = size;
    image.rgba.resize(std::size_t(size) * std::size_t(size) * 4);
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const glm::vec3 c = colourAt((float(x) + 0.5f) / float(size), 1.0f - (float(y) + 0.5f) / float(size));
            std::uint8_t* px = &image.rgba[(std::size_t(y) * std::size_t(size) + std::size_t(x)) * 4];
            for (int i = 0; i < 3; ++i)
                px[i] = std::uint8_t(std::lround(c[i] * 255.0f));
            px[3] = 255;
        }
    }
    return image;
}

}  // namespace fdp::facegen
