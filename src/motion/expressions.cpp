#include "expressions.h"

#include <algorithm>
#include <array>
#include <initializer_list>
#include <utility>
#include <vector>

namespace fdp::motion {

namespace {

using Values = std::initializer_list<std::pair<int, float>>;

Pose pose(Values values)
{
    Pose p;
    for (auto [fap, value] : values)
        p[fap] = value;
    return p;
}

// Left and right together: {fap of the left side, value} gives the left FAP and the right one (fap + 1), as the
// table pairs them (53 stretch_l_cornerlip_o, 54 stretch_r_cornerlip_o).
Pose both(Values single, Values paired)
{
    Pose p = pose(single);
    for (auto [fap, value] : paired) {
        p[fap] = value;
        p[fap + 1] = value;
    }
    return p;
}

// The six expressions of FAP 2, as facial action the literature describes them (Ekman's action units, in
// Pandzic and Forchheimer, "MPEG-4 Facial Animation", chapter 2): values in FAP units.
const std::array<Preset, 6>& expressionTable()
{
    static const std::array<Preset, 6> table = {{
        {"joy", both({{3, 120}, {51, -60}}, {{59, 280}, {53, 150}, {12, 220}, {6, 100}, {41, 200}, {21, 180}})},
        {"sadness", both({{16, 80}}, {{31, 250}, {33, -60}, {35, -120}, {59, -180}, {12, -150}, {19, 250}})},
        {"anger",
         both({{16, 60}, {17, 60}}, {{31, -280}, {37, 80}, {33, -180}, {35, -60}, {19, 120}, {21, 150}, {61, 60}})},
        {"fear", both({{3, 260}}, {{31, 320}, {33, 220}, {35, 120}, {37, 40}, {19, -220}, {53, 160}, {6, 120}})},
        {"disgust",
         both({{51, -220}, {63, 80}}, {{61, 100}, {55, -200}, {59, -100}, {31, -160}, {21, 220}, {41, 120}})},
        {"surprise", both({{3, 650}}, {{31, 420}, {33, 420}, {35, 380}, {19, -260}, {53, -80}})},
    }};
    return table;
}

// The 14 visemes of FAP 1 (ISO/IEC 14496-2 table of visemes: the phonemes named), as mouth shapes.
const std::array<Preset, 14>& visemeTable()
{
    static const std::array<Preset, 14> table = {{
        {"viseme 1: p b m", both({{16, 100}, {17, 100}}, {})},
        {"viseme 2: f v", both({{3, 120}, {16, -250}, {52, -150}}, {{59, 40}})},
        {"viseme 3: T D (th)", both({{3, 220}, {44, 200}, {45, 150}}, {})},
        {"viseme 4: t d", both({{3, 200}, {44, 320}}, {})},
        {"viseme 5: k g", both({{3, 320}, {46, 220}}, {})},
        {"viseme 6: tS dZ S (ch, sh)", both({{3, 200}, {16, 300}, {17, 300}}, {{53, -120}})},
        {"viseme 7: s z", both({{3, 100}}, {{53, 120}})},
        {"viseme 8: n l", both({{3, 250}, {44, 300}}, {})},
        {"viseme 9: r", both({{3, 260}, {16, 200}, {17, 200}}, {{53, -160}})},
        {"viseme 10: A: (father)", both({{3, 850}, {51, -100}, {52, -150}}, {})},
        {"viseme 11: e (bed)", both({{3, 420}}, {{53, 160}, {59, 60}})},
        {"viseme 12: I (tip)", both({{3, 260}}, {{53, 260}, {59, 110}})},
        {"viseme 13: Q (top)", both({{3, 620}, {16, 200}, {17, 200}}, {{53, -220}})},
        {"viseme 14: U (book)", both({{3, 260}, {16, 350}, {17, 350}}, {{53, -320}})},
    }};
    return table;
}

const Preset& expression(std::string_view name)
{
    for (const Preset& p : expressionTable())
        if (p.name == name)
            return p;
    return expressionTable()[0];
}

const Preset& viseme(int number) { return visemeTable()[std::size_t(number - 1)]; }

const std::vector<Keyframe>& sequence()
{
    static const std::vector<Keyframe> keys = [] {
        const Pose neutral;
        const Pose jaw = pose({{3, 900}});
        const Pose blink = both({}, {{19, 1024}, {21, 200}});
        const Pose brows = both({}, {{31, 400}, {33, 400}, {35, 350}});
        return std::vector<Keyframe>{
            {0.0f, neutral},
            {0.8f, jaw},
            {1.4f, jaw},
            {2.2f, neutral},
            {3.0f, expression("joy").pose},
            {3.8f, expression("joy").pose},
            {4.4f, neutral},
            {4.6f, blink},
            {4.8f, neutral},
            {5.6f, brows},
            {6.2f, brows},
            {6.8f, neutral},
            {7.2f, viseme(10).pose},
            {7.6f, viseme(14).pose},
            {8.0f, viseme(12).pose},
            {8.4f, viseme(1).pose},
            {8.8f, viseme(11).pose},
            {9.4f, neutral},
        };
    }();
    return keys;
}

}  // namespace

std::span<const Preset> expressions() { return expressionTable(); }
std::span<const Preset> visemes() { return visemeTable(); }
std::span<const Keyframe> testSequence() { return sequence(); }
float testSequenceDuration() { return sequence().back().time; }

Pose poseAt(std::span<const Keyframe> keyframes, float time)
{
    if (keyframes.empty())
        return {};
    if (time <= keyframes.front().time)
        return keyframes.front().pose;
    if (time >= keyframes.back().time)
        return keyframes.back().pose;
    auto next = std::upper_bound(keyframes.begin(), keyframes.end(), time,
                                 [](float t, const Keyframe& k) { return t < k.time; });
    const Keyframe& b = *next;
    const Keyframe& a = *(next - 1);
    const float span = b.time - a.time;
    const float w = span > 0.0f ? (time - a.time) / span : 1.0f;
    // Smoothstep between keys: the face eases in and out of each pose as an animator's curves would.
    const float s = w * w * (3.0f - 2.0f * w);
    Pose p;
    for (std::size_t i = 0; i < p.values.size(); ++i)
        p.values[i] = a.pose.values[i] + s * (b.pose.values[i] - a.pose.values[i]);
    return p;
}

}  // namespace fdp::motion
