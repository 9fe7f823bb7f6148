#include "sys/atomic_file.h"
#include "temp_folder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <csignal>

#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fdp::sys {
namespace {

namespace fs = std::filesystem;

using testing_support::TempFolder;

void writeText(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

std::string readText(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

mode_t modeOf(const fs::path& path)
{
    struct stat st {};
    EXPECT_EQ(::stat(path.c_str(), &st), 0) << path;
    return st.st_mode & 07777;
}

TEST(AtomicFile, WritesANewFileWithTheUmaskDefaultMode)
{
    TempFolder folder;
    const fs::path target = folder.path() / "new.txt";
    const mode_t saved = ::umask(027);
    std::string error;
    const bool written = writeFileAtomically(target.string(), "hello\n", &error);
    ::umask(saved);
    ASSERT_TRUE(written) << error;
    EXPECT_EQ(readText(target), "hello\n");
    EXPECT_EQ(modeOf(target), 0640u);
    EXPECT_EQ(folder.names(), std::vector<std::string>{"new.txt"});
}

TEST(AtomicFile, ReplacingKeepsTheModeOfTheOldFile)
{
    TempFolder folder;
    const fs::path target = folder.path() / "face.fdp";
    writeText(target, "old");
    ASSERT_EQ(::chmod(target.c_str(), 0640), 0);
    std::string error;
    ASSERT_TRUE(writeFileAtomically(target.string(), "new", &error)) << error;
    EXPECT_EQ(readText(target), "new");
    EXPECT_EQ(modeOf(target), 0640u);

    // The streamed form too, and an unusual mode: what was there is what stays.
    ASSERT_EQ(::chmod(target.c_str(), 0604), 0);
    ASSERT_TRUE(writeFileAtomically(
        target.string(), [](std::ostream& out) { return static_cast<bool>(out << "streamed"); }, &error))
        << error;
    EXPECT_EQ(readText(target), "streamed");
    EXPECT_EQ(modeOf(target), 0604u);
    EXPECT_EQ(folder.names(), std::vector<std::string>{"face.fdp"});
}

TEST(AtomicFile, StreamsMoreThanItsBuffer)
{
    TempFolder folder;
    const fs::path target = folder.path() / "big.wrl";
    std::string expected;
    for (int i = 0; i < 50000; ++i)
        expected += std::to_string(i) + (i % 7 == 0 ? "\n" : " ");
    const std::string block(200000, 'x');
    expected += block;
    std::string error;
    ASSERT_TRUE(writeFileAtomically(
        target.string(),
        [&block](std::ostream& out) {
            for (int i = 0; i < 50000; ++i)
                out << i << (i % 7 == 0 ? '\n' : ' ');
            out.write(block.data(), static_cast<std::streamsize>(block.size()));
            return true;
        },
        &error))
        << error;
    EXPECT_EQ(readText(target), expected);
}

// Works as root too: a file size limit makes write() fail part of the way through the temporary.
TEST(AtomicFile, AFailedWriteLeavesTheOldFileAndSaysWhy)
{
    TempFolder folder;
    const fs::path target = folder.path() / "face.fdp";
    writeText(target, "old");
    const std::string big(100000, 'b');

    rlimit saved{};
    ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
    rlimit small = saved;
    small.rlim_cur = 4096;
    auto* previous = std::signal(SIGXFSZ, SIG_IGN);
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    std::string error;
    std::string streamError;
    const bool written = writeFileAtomically(target.string(), big, &error);
    const bool streamed = writeFileAtomically(
        target.string(), [&big](std::ostream& out) { return static_cast<bool>(out << big); }, &streamError);
    ::setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, previous);

    EXPECT_FALSE(written);
    EXPECT_FALSE(streamed);
    for (const std::string& message : {error, streamError}) {
        EXPECT_EQ(message.rfind("cannot write '" + (folder.path() / ".face.fdp.tmp-").string(), 0), 0u) << message;
        EXPECT_NE(message.find("': File too large"), std::string::npos) << message;
    }
    EXPECT_EQ(readText(target), "old");
    EXPECT_EQ(folder.names(), std::vector<std::string>{"face.fdp"});
}

TEST(AtomicFile, AWriterThatFailsMidwayLeavesTheOldFileAndNoTemporary)
{
    TempFolder folder;
    const fs::path target = folder.path() / "face.wrl";
    writeText(target, "old");
    std::string error;
    const bool written = writeFileAtomically(
        target.string(),
        [](std::ostream& out) {
            out << std::string(100000, 'a');  // past the buffer: part of it is already in the temporary
            return false;
        },
        &error);
    EXPECT_FALSE(written);
    EXPECT_NE(error.find("cannot write '" + (folder.path() / ".face.wrl.tmp-").string()), std::string::npos) << error;
    EXPECT_EQ(readText(target), "old");
    EXPECT_EQ(folder.names(), std::vector<std::string>{"face.wrl"});
}

TEST(AtomicFile, AWriterThatThrowsLeavesTheOldFileAndNoTemporary)
{
    TempFolder folder;
    const fs::path target = folder.path() / "face.wrl";
    writeText(target, "old");
    EXPECT_THROW(writeFileAtomically(
                     target.string(),
                     [](std::ostream& out) -> bool {
                         out << "partial";
                         throw std::runtime_error("generator failed");
                     },
                     nullptr),
                 std::runtime_error);
    EXPECT_EQ(readText(target), "old");
    EXPECT_EQ(folder.names(), std::vector<std::string>{"face.wrl"});
}

TEST(AtomicFile, AReadOnlyFolderLeavesTheOldFileAndSaysWhy)
{
    if (::geteuid() == 0)
        GTEST_SKIP() << "root writes into read-only folders; the failing-writer tests cover a failed save";
    TempFolder folder;
    const fs::path target = folder.path() / "face.fdp";
    writeText(target, "old");
    fs::permissions(folder.path(), fs::perms::owner_read | fs::perms::owner_exec);
    std::string error;
    const bool written = writeFileAtomically(target.string(), "new", &error);
    fs::permissions(folder.path(), fs::perms::owner_all);
    EXPECT_FALSE(written);
    EXPECT_EQ(error, "cannot create a temporary file in '" + folder.path().string() + "': Permission denied");
    EXPECT_EQ(readText(target), "old");
    EXPECT_EQ(folder.names(), std::vector<std::string>{"face.fdp"});
}

TEST(AtomicFile, AMissingFolderNamesTheFolderAndTheReason)
{
    TempFolder folder;
    const fs::path target = folder.path() / "no-such-folder" / "x.wrl";
    std::string error;
    EXPECT_FALSE(writeFileAtomically(target.string(), "new", &error));
    EXPECT_EQ(error, "cannot create a temporary file in '" + (folder.path() / "no-such-folder").string() +
                         "': No such file or directory");
    EXPECT_FALSE(writeFileAtomically(target.string(), "new", nullptr));
}

TEST(AtomicFile, AFolderInTheWayOfTheRenameStaysAndNoTemporaryIsLeft)
{
    TempFolder folder;
    const fs::path target = folder.path() / "taken.wrl";
    fs::create_directories(target / "inside");
    std::string error;
    EXPECT_FALSE(writeFileAtomically(target.string(), "new", &error));
    EXPECT_EQ(error.rfind("cannot rename '", 0), 0u) << error;
    EXPECT_NE(error.find("' to '" + target.string() + "': Is a directory"), std::string::npos) << error;
    EXPECT_TRUE(fs::is_directory(target / "inside"));
    EXPECT_EQ(folder.names(), std::vector<std::string>{"taken.wrl"});
}

TEST(AtomicFile, APathWithoutAFileNameIsRefused)
{
    TempFolder folder;
    std::string error;
    EXPECT_FALSE(writeFileAtomically(folder.path().string() + "/", "new", &error));
    EXPECT_EQ(error, "the path names no file");
    EXPECT_TRUE(folder.names().empty());
}

// A bare file name lives in the working folder: the temporary goes there and "." is the folder synced.
TEST(AtomicFile, ABareFileNameIsWrittenInTheWorkingFolder)
{
    TempFolder folder;
    const fs::path previous = fs::current_path();
    fs::current_path(folder.path());
    std::string error;
    const bool written = writeFileAtomically("bare.txt", "here", &error);
    fs::current_path(previous);
    ASSERT_TRUE(written) << error;
    EXPECT_EQ(readText(folder.path() / "bare.txt"), "here");
    EXPECT_EQ(folder.names(), std::vector<std::string>{"bare.txt"});
}

TEST(AtomicFile, SyncDirectorySyncsAFolderAndExplainsAFailure)
{
    TempFolder folder;
    std::string error;
    EXPECT_TRUE(syncDirectory(folder.path().string(), &error)) << error;
    EXPECT_TRUE(syncDirectory(".", &error)) << error;

    const fs::path missing = folder.path() / "gone";
    EXPECT_FALSE(syncDirectory(missing.string(), &error));
    EXPECT_EQ(error, "cannot open the folder '" + missing.string() + "': No such file or directory");

    const fs::path file = folder.path() / "file.txt";
    writeText(file, "x");
    EXPECT_FALSE(syncDirectory(file.string(), &error));
    EXPECT_EQ(error, "cannot open the folder '" + file.string() + "': Not a directory");
    EXPECT_FALSE(syncDirectory(file.string(), nullptr));
}

}  // namespace
}  // namespace fdp::sys
