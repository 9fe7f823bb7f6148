#include "arguments.h"

#include <algorithm>

namespace fdp::cli {

namespace {

bool among(const std::vector<std::string_view>& names, std::string_view a)
{
    return std::find(names.begin(), names.end(), a) != names.end();
}

}  // namespace

bool Arguments::flag(std::string_view name) const { return std::find(flags.begin(), flags.end(), name) != flags.end(); }

const std::string* Arguments::value(std::initializer_list<std::string_view> names) const
{
    for (auto v = values.rbegin(); v != values.rend(); ++v)
        if (std::find(names.begin(), names.end(), v->first) != names.end())
            return &v->second;
    return nullptr;
}

std::string Arguments::valueOr(std::initializer_list<std::string_view> names) const
{
    const std::string* v = value(names);
    return v ? *v : std::string();
}

std::optional<Arguments> readArguments(std::span<const std::string_view> args, const ArgumentSpec& spec,
                                       const CommandText& command, std::ostream& out, std::ostream& err, int& exitCode)
{
    const auto mistake = [&](const std::string& message) {
        err << "fdptool " << command.name << ": " << message << "\n" << command.usage;
        exitCode = 2;
        return std::nullopt;
    };
    Arguments read;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string_view a = args[i];
        if (a == "--help" || a == "-h") {
            out << command.usage;
            exitCode = 0;
            return std::nullopt;
        }
        if (among(spec.flags, a)) {
            read.flags.emplace_back(a);
        } else if (among(spec.valued, a)) {
            if (i + 1 >= args.size())
                return mistake("option '" + std::string(a) + "' needs a value");
            read.values.emplace_back(std::string(a), std::string(args[++i]));
        } else if (a.starts_with("-") && !(spec.dashIsInput && a == "-")) {
            return mistake("unknown option '" + std::string(a) + "'");
        } else if (read.inputs.size() < spec.maxInputs) {
            read.inputs.emplace_back(a);
        } else {
            return mistake("'" + std::string(a) + "' is extra: " + std::string(spec.extra));
        }
    }
    return read;
}

}  // namespace fdp::cli
