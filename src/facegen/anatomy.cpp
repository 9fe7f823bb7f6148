#include "anatomy.h"

namespace fdp::facegen::detail {

namespace {

// splitmix64: a tiny, well-mixed generator whose sequence depends on nothing but the seed.
struct SplitMix {
    std::uint64_t state;
    std::uint64_t next()
    {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    // Uniform in [lo, hi].
    float range(float lo, float hi) { return lo + (hi - lo) * float(next() >> 40) / float(1u << 24); }
};

}  // namespace

Anatomy makeAnatomy(int variant)
{
    Anatomy a;
    if (variant == 0)
        return a;

    SplitMix rng{0x5EEDF00Dull ^ (std::uint64_t(std::uint32_t(variant)) * 0x100000001B3ull)};
    rng.next();
    a.faceWidth = rng.range(0.92f, 1.08f);
    a.faceHeight = rng.range(0.93f, 1.07f);
    a.noseLength = rng.range(0.85f, 1.18f);
    a.mouthWidth = rng.range(0.86f, 1.14f);
    a.eyeSpacing = rng.range(0.93f, 1.07f);
    a.jawWidth = rng.range(0.86f, 1.14f);

    a.leftEye = a.fromCanonical({a.leftEye.x * a.eyeSpacing, a.leftEye.y, a.leftEye.z});
    a.mouthY *= a.faceHeight;
    a.mouthCornerX *= a.mouthWidth * a.faceWidth;
    a.occlusalY *= a.faceHeight;
    a.archHalfWidth *= a.faceWidth * (0.5f + 0.5f * a.mouthWidth);
    a.spineTop = a.fromCanonical(a.spineTop);
    a.rayOrigin = a.fromCanonical(a.rayOrigin);
    return a;
}

}  // namespace fdp::facegen::detail
