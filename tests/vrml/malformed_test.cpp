// The VRML reader against a corpus of malformed and hostile files (tests/data/malformed). Each file has a row in
// expected.tsv naming the diagnostic it must give (severity, line, column, message) and what still loads; the
// table's header explains the columns. A file without a row, a row without a file, a crash or a load that takes
// longer than a few seconds fails.

#include "vrml/loader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <future>
#include <memory>
#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

namespace fdp::vrml {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(FDP_TEST_DATA_DIR) / "malformed";
const fs::path kTable = kCorpus / "expected.tsv";
// The corpus files are a few KiB; any of them that takes this long to load is a hang or an expansion bomb. The
// slowest, proto_bomb.wrl, copies 123k nodes before its limit trips: about 0.3 s of CPU time, several times that under
// ASan + UBSan, so the sanitizer build scales the budget by the sanitizers' slowdown.
#if defined(__SANITIZE_ADDRESS__)
constexpr int kSanitizerSlowdown = 4;
#else
constexpr int kSanitizerSlowdown = 1;
#endif
constexpr std::chrono::seconds kLoadBudget{5 * kSanitizerSlowdown};
constexpr std::uintmax_t kMaxFileSize = 64 * 1024;
constexpr std::size_t kMinRows = 40;

enum class Expect { Error, Warning, None };

struct Row {
    std::string file;
    Expect severity = Expect::Error;
    int line = 0;
    int column = 0;
    std::string message;
    int surfaces = -1;  // -1 on error rows
    std::string in;     // the file the diagnostic names when it is not `file` (an Inline's); empty otherwise
    int tableLine = 0;
};

void PrintTo(const Row& row, std::ostream* os) { *os << row.file; }

struct Table {
    std::vector<Row> rows;
    std::vector<std::string> problems;
};

std::vector<std::string> splitTabs(const std::string& line)
{
    std::vector<std::string> out;
    std::size_t start = 0;
    for (;;) {
        const std::size_t tab = line.find('\t', start);
        out.push_back(line.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
        if (tab == std::string::npos)
            return out;
        start = tab + 1;
    }
}

bool parseInt(const std::string& text, int& out)
{
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, out);
    return ec == std::errc() && ptr == end;
}

// Reads expected.tsv once. Malformed rows and duplicate files are left out and listed as problems, so that one
// bad row fails TableIsWellFormed instead of aborting the registration of every test.
const Table& table()
{
    static const Table loaded = [] {
        Table t;
        std::ifstream in(kTable);
        if (!in) {
            t.problems.push_back("cannot open " + kTable.string());
            return t;
        }
        std::set<std::string> seen;
        std::string line;
        for (int number = 1; std::getline(in, line); ++number) {
            if (!line.empty() && line.back() == '\r')
                line.pop_back();
            if (line.empty() || line.front() == '#')
                continue;
            const std::string where = "expected.tsv line " + std::to_string(number) + ": ";
            const std::vector<std::string> cells = splitTabs(line);
            if (cells.size() != 7) {
                t.problems.push_back(where + "expected 7 tab-separated columns, found " + std::to_string(cells.size()));
                continue;
            }
            Row row;
            row.file = cells[0];
            row.tableLine = number;
            if (cells[1] == "error")
                row.severity = Expect::Error;
            else if (cells[1] == "warning")
                row.severity = Expect::Warning;
            else if (cells[1] == "none")
                row.severity = Expect::None;
            else {
                t.problems.push_back(where + "severity must be error, warning or none, not '" + cells[1] + "'");
                continue;
            }
            if (!parseInt(cells[2], row.line) || !parseInt(cells[3], row.column) || row.line < 0 || row.column < 0) {
                t.problems.push_back(where + "line and column must be numbers >= 0");
                continue;
            }
            row.message = cells[4] == "-" ? std::string() : cells[4];
            if (row.severity == Expect::Error) {
                if (cells[5] != "-") {
                    t.problems.push_back(where + "an error row gives no scene, so its surface count must be '-'");
                    continue;
                }
            } else if (!parseInt(cells[5], row.surfaces) || row.surfaces < 0) {
                t.problems.push_back(where + "the surface count must be a number >= 0");
                continue;
            }
            if (row.severity != Expect::None && row.message.empty()) {
                t.problems.push_back(where + "an error or warning row needs a message");
                continue;
            }
            row.in = cells[6] == "-" ? std::string() : cells[6];
            if (!seen.insert(row.file).second) {
                t.problems.push_back(where + "a second row for " + row.file);
                continue;
            }
            t.rows.push_back(std::move(row));
        }
        return t;
    }();
    return loaded;
}

// gtest names allow letters, digits and '_': "gzip_valid.wrl.gz" becomes "gzip_valid_wrl_gz", "empty.wrl" "empty".
std::string testName(const testing::TestParamInfo<Row>& info)
{
    std::string name = info.param.file;
    if (name.ends_with(".wrl"))
        name.resize(name.size() - 4);
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)))
            c = '_';
    return name;
}

// Loads on a detached thread, so that a reader that hangs fails this test instead of stalling the whole run. The
// thread of a load that overran is left behind to finish or to end with the process.
std::optional<LoadResult> loadWithinBudget(const fs::path& path)
{
    auto promise = std::make_shared<std::promise<LoadResult>>();
    std::future<LoadResult> future = promise->get_future();
    std::thread([promise, path = path.string()] {
        try {
            promise->set_value(loadFile(path));
        } catch (...) {
            promise->set_exception(std::current_exception());
        }
    }).detach();
    if (future.wait_for(kLoadBudget) != std::future_status::ready)
        return std::nullopt;
    return future.get();
}

std::string severityName(Expect e) { return e == Expect::Error ? "error" : e == Expect::Warning ? "warning" : "none"; }

std::string describe(const Row& row)
{
    return (row.in.empty() ? row.file : row.in) + ":" + std::to_string(row.line) + ":" + std::to_string(row.column) +
           ": " + severityName(row.severity) + ": ..." + row.message + "...";
}

std::string listing(const Diagnostics& diagnostics)
{
    if (diagnostics.empty())
        return "  (no diagnostics)\n";
    std::string out;
    for (const Diagnostic& d : diagnostics)
        out += "  " + d.format() + "\n";
    return out;
}

bool matches(const Diagnostic& d, const Row& row, Severity severity)
{
    const std::string& file = row.in.empty() ? row.file : row.in;
    return d.severity == severity && fs::path(d.file).filename() == file && d.pos.line == row.line &&
           d.pos.column == row.column && d.message.find(row.message) != std::string::npos;
}

class MalformedFile : public testing::TestWithParam<Row> {};

TEST_P(MalformedFile, GivesTheExpectedDiagnostic)
{
    const Row& row = GetParam();
    SCOPED_TRACE("expected.tsv line " + std::to_string(row.tableLine));
    const std::optional<LoadResult> result = loadWithinBudget(kCorpus / row.file);
    ASSERT_TRUE(result) << row.file << " did not load within " << kLoadBudget.count() << " s (a hang?)";
    const Diagnostics& diagnostics = result->diagnostics;
    EXPECT_EQ(result->ok(), result->errorMessage().empty()) << "scene and errors disagree:\n" << listing(diagnostics);

    switch (row.severity) {
        case Expect::Error: {
            EXPECT_FALSE(result->scene) << "a file with an error must give no scene";
            const auto firstError = std::find_if(diagnostics.begin(), diagnostics.end(),
                                                 [](const Diagnostic& d) { return d.severity == Severity::Error; });
            ASSERT_NE(firstError, diagnostics.end()) << "expected the error\n  " << describe(row) << "\nbut got:\n"
                                                     << listing(diagnostics);
            EXPECT_TRUE(matches(*firstError, row, Severity::Error))
                << "expected the first error to be\n  " << describe(row) << "\nbut got:\n"
                << listing(diagnostics);
            break;
        }
        case Expect::Warning: {
            ASSERT_TRUE(result->scene) << "expected the file to load, but got:\n" << listing(diagnostics);
            const bool found = std::any_of(diagnostics.begin(), diagnostics.end(),
                                           [&](const Diagnostic& d) { return matches(d, row, Severity::Warning); });
            EXPECT_TRUE(found) << "expected the warning\n  " << describe(row) << "\nbut got:\n" << listing(diagnostics);
            EXPECT_EQ(result->scene->surfaces.size(), std::size_t(row.surfaces));
            break;
        }
        case Expect::None:
            ASSERT_TRUE(result->scene) << "expected the file to load, but got:\n" << listing(diagnostics);
            EXPECT_TRUE(diagnostics.empty()) << "expected no diagnostics, but got:\n" << listing(diagnostics);
            EXPECT_EQ(result->scene->surfaces.size(), std::size_t(row.surfaces));
            break;
    }
}

INSTANTIATE_TEST_SUITE_P(Corpus, MalformedFile, testing::ValuesIn(table().rows), testName);

TEST(MalformedCorpus, TableIsWellFormed)
{
    for (const std::string& problem : table().problems)
        ADD_FAILURE() << problem;
    EXPECT_GE(table().rows.size(), kMinRows);
}

TEST(MalformedCorpus, EveryFileHasARowAndEveryRowAFile)
{
    std::set<std::string> rows;
    for (const Row& row : table().rows)
        rows.insert(row.file);
    std::set<std::string> files;
    std::error_code ec;
    for (const fs::directory_entry& entry : fs::directory_iterator(kCorpus, ec)) {
        const std::string name = entry.path().filename().string();
        if (name != kTable.filename())
            files.insert(name);
    }
    ASSERT_FALSE(ec) << "cannot list " << kCorpus << ": " << ec.message();
    for (const std::string& file : files)
        EXPECT_TRUE(rows.count(file)) << file << " has no row in expected.tsv";
    for (const std::string& row : rows)
        EXPECT_TRUE(files.count(row)) << "expected.tsv names " << row << ", which is not in " << kCorpus;
}

TEST(MalformedCorpus, FilesAreSmall)
{
    for (const Row& row : table().rows) {
        std::error_code ec;
        const std::uintmax_t size = fs::file_size(kCorpus / row.file, ec);
        if (!ec) {
            EXPECT_LE(size, kMaxFileSize) << row.file << " is too large for a corpus file";
        }
    }
}

}  // namespace
}  // namespace fdp::vrml
