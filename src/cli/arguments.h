#pragma once

// The arguments of one fdptool command read against what it takes: flags, options that take a value, and a few
// inputs. The first mistake is reported in the words every command uses ("option '-o' needs a value", "unknown
// option '--x'", "'b.fdp' is extra: ..."); what a value means is the command's to check.

#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fdp::cli {

struct ArgumentSpec {
    std::vector<std::string_view> flags;   // options without a value
    std::vector<std::string_view> valued;  // options followed by a value
    std::size_t maxInputs = 1;
    std::string_view extra;   // the message for one input too many, after the input
    bool dashIsInput = true;  // a lone '-' is an input (standard input or output), not an option
};

struct Arguments {
    std::vector<std::string> inputs;
    std::vector<std::string> flags;
    std::vector<std::pair<std::string, std::string>> values;  // in the order given

    bool flag(std::string_view name) const;
    // The value of the last of `names` given, or null.
    const std::string* value(std::initializer_list<std::string_view> names) const;
    // The same, or empty when none was given.
    std::string valueOr(std::initializer_list<std::string_view> names) const;
    // Input `i`, or empty when there are fewer.
    std::string input(std::size_t i) const { return i < inputs.size() ? inputs[i] : std::string(); }
};

// The command's name and usage text, for the help and the mistakes.
struct CommandText {
    std::string_view name;
    std::string_view usage;
};

// The arguments; or nullopt when the command is to exit at once with `exitCode`: 0 after printing the usage to
// `out` for --help, 2 after printing "fdptool NAME: MISTAKE" and the usage to `err`.
std::optional<Arguments> readArguments(std::span<const std::string_view> args, const ArgumentSpec& spec,
                                       const CommandText& command, std::ostream& out, std::ostream& err, int& exitCode);

}  // namespace fdp::cli
