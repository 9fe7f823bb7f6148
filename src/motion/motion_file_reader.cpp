// readMotion: NAME.morphs.json into a MotionSet, every value checked (docs/motion-cloning.md, "Storage").

#include "motion_file.h"

#include "fap_table.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fdp::motion {

namespace {

using nlohmann::json;

// A reading problem: where in the JSON document ("targets[3].surfaces[0].offsets") and what was expected.
struct Problem {
    std::string where;
    std::string expected;
};

const json& member(const json& object, const char* key, const std::string& where)
{
    if (!object.is_object())
        throw Problem{where, "an object"};
    auto it = object.find(key);
    if (it == object.end())
        throw Problem{where, std::string("a member \"") + key + "\""};
    return *it;
}

double number(const json& value, const std::string& where)
{
    if (!value.is_number() || !std::isfinite(value.get<double>()))
        throw Problem{where, "a finite number"};
    return value.get<double>();
}

std::int64_t integer(const json& value, const std::string& where, std::int64_t min, std::int64_t max)
{
    if (!value.is_number_integer())
        throw Problem{where, "a whole number"};
    const std::int64_t v = value.get<std::int64_t>();
    if (v < min || v > max)
        throw Problem{where, "a whole number from " + std::to_string(min) + " to " + std::to_string(max)};
    return v;
}

const json& array(const json& value, const std::string& where)
{
    if (!value.is_array())
        throw Problem{where, "an array"};
    return value;
}

SurfaceDisplacement readDisplacement(const json& j, const std::string& where, double step,
                                     const std::vector<MotionSet::SurfaceRecord>& surfaces)
{
    SurfaceDisplacement d;
    d.surface = int(integer(member(j, "surface", where), where + ".surface", 0, std::int64_t(surfaces.size()) - 1));
    const json& steps = array(member(j, "vertexSteps", where), where + ".vertexSteps");
    const json& offsets = array(member(j, "offsets", where), where + ".offsets");
    if (offsets.size() != steps.size() * 3)
        throw Problem{where + ".offsets", "3 numbers for each of the " + std::to_string(steps.size()) + " vertices"};
    const std::size_t count = surfaces[std::size_t(d.surface)].vertexCount;
    std::int64_t vertex = -1;
    d.vertices.reserve(steps.size());
    d.offsets.reserve(steps.size());
    for (std::size_t i = 0; i < steps.size(); ++i) {
        const std::string at = where + ".vertexSteps[" + std::to_string(i) + "]";
        const std::int64_t s = integer(steps[i], at, i == 0 ? 0 : 1, std::numeric_limits<std::uint32_t>::max());
        vertex = (i == 0 ? 0 : vertex) + s;
        if (vertex >= std::int64_t(count))
            throw Problem{at, "a vertex below the surface's " + std::to_string(count) + " vertices"};
        d.vertices.push_back(std::uint32_t(vertex));
        glm::vec3 o;
        for (int k = 0; k < 3; ++k)
            o[k] = float(number(offsets[3 * i + std::size_t(k)],
                                where + ".offsets[" + std::to_string(3 * i + std::size_t(k)) + "]") *
                         step);
        d.offsets.push_back(o);
    }
    return d;
}

MorphTarget readTarget(const json& j, const std::string& where, const std::vector<MotionSet::SurfaceRecord>& surfaces)
{
    MorphTarget t;
    t.fap = int(integer(member(j, "fap", where), where + ".fap", kFirstLowLevelFap, kLastFap));
    t.value = float(number(member(j, "value", where), where + ".value"));
    if (t.value == 0.0f)
        throw Problem{where + ".value", "a FAP value other than 0"};
    const double step = number(member(j, "step", where), where + ".step");
    if (!(step > 0.0))
        throw Problem{where + ".step", "a positive number"};
    const json& list = array(member(j, "surfaces", where), where + ".surfaces");
    for (std::size_t i = 0; i < list.size(); ++i) {
        t.surfaces.push_back(readDisplacement(list[i], where + ".surfaces[" + std::to_string(i) + "]", step, surfaces));
        if (t.surfaces.size() > 1 && t.surfaces.back().surface <= t.surfaces[t.surfaces.size() - 2].surface)
            throw Problem{where + ".surfaces[" + std::to_string(i) + "].surface", "surfaces in ascending order"};
    }
    return t;
}

MotionSet readRoot(const json& root)
{
    const json& format = member(root, "format", "the document");
    if (!format.is_string() || format.get<std::string>() != "fdpedit-morph-targets")
        throw Problem{"format", "\"fdpedit-morph-targets\""};
    if (integer(member(root, "version", "the document"), "version", 0, 1000) != 1)
        throw Problem{"version", "version 1 (this fdpedit reads no other)"};
    MotionSet motion;
    const json& surfaces = array(member(root, "surfaces", "the document"), "surfaces");
    for (std::size_t i = 0; i < surfaces.size(); ++i) {
        const std::string at = "surfaces[" + std::to_string(i) + "]";
        const json& name = member(surfaces[i], "name", at);
        if (!name.is_string())
            throw Problem{at + ".name", "a string"};
        motion.surfaces.push_back({name.get<std::string>(), std::size_t(integer(member(surfaces[i], "vertexCount", at),
                                                                                at + ".vertexCount", 0, 1LL << 32))});
    }
    const json& targets = array(member(root, "targets", "the document"), "targets");
    for (std::size_t i = 0; i < targets.size(); ++i) {
        const std::string at = "targets[" + std::to_string(i) + "]";
        motion.targets.push_back(readTarget(targets[i], at, motion.surfaces));
        if (i > 0 && motion.targets[i].fap <= motion.targets[i - 1].fap)
            throw Problem{at + ".fap", "FAPs in ascending order, each once"};
    }
    return motion;
}

// 1-based line and column of byte `offset` of `text`.
std::string position(std::string_view text, std::size_t offset)
{
    offset = std::min(offset, text.size());
    const std::size_t line = std::size_t(std::count(text.begin(), text.begin() + std::ptrdiff_t(offset), '\n')) + 1;
    const std::size_t lineStart = text.rfind('\n', offset == 0 ? 0 : offset - 1);
    const std::size_t column = offset - (lineStart == std::string_view::npos ? 0 : lineStart + 1) + 1;
    return std::to_string(line) + ":" + std::to_string(column);
}

}  // namespace

MotionReadResult readMotion(std::string_view text, const std::string& path)
{
    MotionReadResult result;
    json root;
    try {
        root = json::parse(text.begin(), text.end());
    } catch (const json::parse_error& e) {
        // nlohmann's byte is 1-based and points just past the offending character.
        const std::size_t at = e.byte > 0 ? std::size_t(e.byte - 1) : 0;
        std::string what = e.what();
        const auto cut = what.find("syntax error");
        result.error = path + ":" + position(text, at) +
                       ": error: not JSON: " + (cut == std::string::npos ? what : what.substr(cut));
        return result;
    }
    try {
        result.motion = readRoot(root);
        result.ok = true;
    } catch (const Problem& p) {
        result.error = path + ": error: " + p.where + ": expected " + p.expected;
    }
    return result;
}

}  // namespace fdp::motion
