// Every fdptool command reads its arguments the same way (src/cli/arguments.h): --help prints the usage and
// exits 0; an unknown option, an option without its value and an input too many are refused with exit status 2,
// the same words and the command's usage.
#include "tool_run.h"

#include <gtest/gtest.h>

#include <string>

namespace {

using namespace fdp::cli_test;

struct CommandCase {
    const char* command;
    const char* valued;  // an option that takes a value
    const char* inputs;  // as many inputs as the command takes
    const char* extra;   // what it says about one more
};

class ArgumentsTest : public ::testing::TestWithParam<CommandCase> {};

TEST_P(ArgumentsTest, MistakesAreRefusedInTheSameWords)
{
    const CommandCase& c = GetParam();
    const std::string command = c.command;
    const std::string prefix = "fdptool " + command + ": ";
    const std::string usage = "usage: fdptool " + command;

    const ToolRun help = runFdptool(command + " " + c.inputs + " --help", Stderr::Dropped);
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_EQ(help.out.rfind(usage, 0), 0u) << help.out;

    const ToolRun unknown = runFdptool(command + " " + c.inputs + " --frobnicate");
    EXPECT_EQ(unknown.exitCode, 2);
    EXPECT_NE(unknown.out.find(prefix + "unknown option '--frobnicate'\n" + usage), std::string::npos) << unknown.out;

    const ToolRun noValue = runFdptool(command + " " + c.inputs + " " + c.valued);
    EXPECT_EQ(noValue.exitCode, 2);
    EXPECT_NE(noValue.out.find(prefix + "option '" + c.valued + "' needs a value\n"), std::string::npos) << noValue.out;

    const ToolRun extra = runFdptool(command + " " + c.inputs + " one-more.wrl");
    EXPECT_EQ(extra.exitCode, 2);
    EXPECT_NE(extra.out.find(prefix + "'one-more.wrl' is extra: " + c.extra + "\n"), std::string::npos) << extra.out;
}

INSTANTIATE_TEST_SUITE_P(
    Fdptool, ArgumentsTest,
    ::testing::Values(CommandCase{"export", "--format", "a.wrl b.fdp", "give one model and one .fdp file"},
                      CommandCase{"import", "-o", "a.wrl b.csv", "give one model and one input file"},
                      CommandCase{"lips", "-o", "a.wrl b.fdp", "give one model and one .fdp file"},
                      CommandCase{"rematch", "--output", "a.wrl b.fdp", "give one model and one .fdp file"},
                      CommandCase{"validate", "--profile", "a.wrl b.fdp", "give one model and one .fdp file"},
                      CommandCase{"suggest", "--guide", "a.wrl", "give one model"},
                      CommandCase{"convert", "-o", "a.obj", "give one input model"},
                      CommandCase{"render", "--size", "a.wrl", "give one model"},
                      CommandCase{"clone", "--pose", "a.wrl b.fdp", "give one model and one .fdp file"}),
    [](const auto& info) { return std::string(info.param.command); });

}  // namespace
