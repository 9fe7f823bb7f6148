#pragma once
// Running the real fdptool binary (FDPTOOL_PATH) from the CLI tests: its exit status and what it printed.

#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace fdp::cli_test {

struct ToolRun {
    int exitCode = -1;  // -1 when it did not exit normally
    std::string out;
};

// Runs `command` through the shell and collects its standard output.
inline ToolRun runShell(const std::string& command)
{
    ToolRun r;
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe)
        return r;
    std::array<char, 4096> buf;
    std::size_t n;
    while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0)
        r.out.append(buf.data(), n);
    const int status = pclose(pipe);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

enum class Stderr { Folded, Dropped };

// fdptool with `arguments`, a shell fragment the caller quoted; standard error folded into the output or dropped.
inline ToolRun runFdptool(const std::string& arguments, Stderr err = Stderr::Folded)
{
    return runShell(std::string("'") + FDPTOOL_PATH + "' " + arguments +
                    (err == Stderr::Folded ? " 2>&1" : " 2>/dev/null"));
}

}  // namespace fdp::cli_test
