// Hostile and broken input through the real fdptool binary, with a time and a memory limit on every run:
// - every file of the malformed VRML corpus (tests/data/malformed/expected.tsv) through `fdptool info`: error rows
//   exit 1 and print their diagnostic with file, line and column; the others exit 0 and print their warning;
// - the command lines of tests/data/hostile/expected.tsv (the table's header explains its columns): .fdp files
//   naming surfaces and vertices the model lacks, NaN, Inf, huge counts, binary garbage, textures that are not
//   images, remote urls, Inline cycles, paths outside the model's folder, expansion bombs.
#include "tool_run.h"
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::string kData = FDP_TEST_DATA_DIR;
constexpr int kSeconds = 30;
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;  // ASan reserves terabytes of address space: no ulimit -v
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif
// Address space for one fdptool run: far above what these small files need, far below a runaway expansion.
constexpr long kMemoryKiB = 4L * 1024 * 1024;

using namespace fdp::cli_test;

std::string quoted(const std::string& s)
{
    std::string q = "'";
    for (char c : s)
        q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// Runs fdptool with `arguments` (each quoted), standard error folded into the output, under `timeout` and, when
// not sanitized, `ulimit -v`. A run killed by the timeout exits 124.
ToolRun run(const std::vector<std::string>& arguments)
{
    std::string command = kSanitized ? std::string() : "ulimit -v " + std::to_string(kMemoryKiB) + "; ";
    command += "timeout " + std::to_string(kSeconds) + " " + quoted(FDPTOOL_PATH);
    for (const std::string& a : arguments)
        command += " " + quoted(a);
    command += " 2>&1";
    return runShell(command);
}

std::vector<std::string> split(const std::string& line, char separator)
{
    std::vector<std::string> out;
    std::stringstream in(line);
    std::string part;
    while (std::getline(in, part, separator))
        if (!part.empty() || separator == '\t')
            out.push_back(part);
    return out;
}

std::string replaced(std::string text, const std::string& from, const std::string& to)
{
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
    return text;
}

// The rows of a tab-separated table, comments and empty lines left out; each with its line number.
std::vector<std::pair<int, std::vector<std::string>>> rows(const fs::path& table)
{
    std::vector<std::pair<int, std::vector<std::string>>> out;
    std::ifstream in(table);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number)
        if (!line.empty() && line[0] != '#')
            out.emplace_back(number, split(line, '\t'));
    return out;
}

// --- the malformed VRML corpus through fdptool info ---------------------------------------------------------

struct CorpusRow {
    std::string file, severity, message;
    int line = 0, column = 0, tableLine = 0;
    std::string in;
};

std::vector<CorpusRow> corpus()
{
    std::vector<CorpusRow> out;
    for (const auto& [number, cells] : rows(fs::path(kData) / "malformed" / "expected.tsv")) {
        if (cells.size() != 7)
            continue;  // the VRML suite reports malformed rows
        out.push_back({cells[0], cells[1], cells[4], std::atoi(cells[2].c_str()), std::atoi(cells[3].c_str()), number,
                       cells[6] == "-" ? std::string() : cells[6]});
    }
    return out;
}

void PrintTo(const CorpusRow& row, std::ostream* os) { *os << row.file; }

class MalformedThroughFdptool : public ::testing::TestWithParam<CorpusRow> {};

TEST_P(MalformedThroughFdptool, ExitsWithItsStatusAndPrintsItsDiagnostic)
{
    const CorpusRow& row = GetParam();
    SCOPED_TRACE("malformed/expected.tsv line " + std::to_string(row.tableLine));
    const ToolRun r = run({"info", kData + "/malformed/" + row.file});
    ASSERT_NE(r.exitCode, 124) << row.file << " did not finish within " << kSeconds << " s";
    if (row.severity == "error") {
        EXPECT_EQ(r.exitCode, 1) << r.out;
        // "file:line:column: error: ", or "file: error: " for a limit on the whole scene.
        const std::string place =
            row.line > 0 ? ":" + std::to_string(row.line) + ":" + std::to_string(row.column) : std::string();
        const std::string where = (row.in.empty() ? row.file : row.in) + place + ": error: ";
        EXPECT_NE(r.out.find(where), std::string::npos) << "expected " << where << "\n" << r.out;
    } else {
        EXPECT_EQ(r.exitCode, 0) << r.out;
        EXPECT_NE(r.out.find("surfaces: "), std::string::npos) << r.out;
    }
    if (row.severity != "none")
        EXPECT_NE(r.out.find(row.message), std::string::npos) << "expected ..." << row.message << "...\n" << r.out;
    else
        EXPECT_NE(r.out.find("warnings: 0"), std::string::npos) << r.out;
}

std::string corpusName(const testing::TestParamInfo<CorpusRow>& info)
{
    std::string name;
    for (char c : info.param.file)
        name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(Corpus, MalformedThroughFdptool, ::testing::ValuesIn(corpus()), corpusName);

// --- hostile command lines ----------------------------------------------------------------------------------

struct HostileRow {
    std::string arguments;
    int exit = 0;
    std::string message;
    int tableLine = 0;
};

std::vector<HostileRow> hostile()
{
    std::vector<HostileRow> out;
    for (const auto& [number, cells] : rows(fs::path(kData) / "hostile" / "expected.tsv"))
        out.push_back({cells.at(0), std::atoi(cells.at(1).c_str()), cells.at(2), number});
    return out;
}

void PrintTo(const HostileRow& row, std::ostream* os) { *os << row.arguments; }

class HostileInput : public ::testing::TestWithParam<HostileRow> {};

TEST_P(HostileInput, GivesItsMessageAndExitStatus)
{
    const HostileRow& row = GetParam();
    SCOPED_TRACE("hostile/expected.tsv line " + std::to_string(row.tableLine));
    char folder[] = "/tmp/fdp-hostile-XXXXXX";
    ASSERT_NE(mkdtemp(folder), nullptr);
    std::vector<std::string> arguments;
    for (const std::string& a : split(row.arguments, ' '))
        arguments.push_back(replaced(replaced(a, "{data}", kData), "{out}", std::string(folder) + "/out"));
    const ToolRun r = run(arguments);
    fs::remove_all(folder);
    ASSERT_NE(r.exitCode, 124) << row.arguments << " did not finish within " << kSeconds << " s";
    EXPECT_EQ(r.exitCode, row.exit) << row.arguments << "\n" << r.out;
    const std::string message = replaced(row.message, "{data}", kData);
    EXPECT_NE(r.out.find(message), std::string::npos) << "expected ..." << message << "...\n" << r.out;
}

INSTANTIATE_TEST_SUITE_P(Table, HostileInput, ::testing::ValuesIn(hostile()),
                         [](const testing::TestParamInfo<HostileRow>& info) {
                             return "line" + std::to_string(info.param.tableLine);
                         });

TEST(HostileCorpus, IsLargeEnough)
{
    EXPECT_GE(corpus().size() + hostile().size(), 60u);
    EXPECT_GE(hostile().size(), 20u);
}

}  // namespace
