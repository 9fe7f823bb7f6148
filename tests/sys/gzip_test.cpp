// sys/gzip.h: every compression level gives a stream that reads back as the text; the fastest is not the smallest.
#include "sys/gzip.h"
#include "temp_folder.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace fdp::sys {
namespace {

TEST(Gzip, EveryLevelReadsBack)
{
    std::string text;
    for (int i = 0; i < 20000; ++i)
        text += std::to_string(i * 7 % 1000) + " 0." + std::to_string(i % 97) + " -1,\n";
    testing_support::TempFolder folder;
    std::size_t fastest = 0, smallest = 0;
    for (int level : {-1, 1, 9}) {
        std::string gz;
        ASSERT_TRUE(gzipText(text, gz, level)) << level;
        ASSERT_GE(gz.size(), 2u);
        EXPECT_EQ(static_cast<unsigned char>(gz[0]), 0x1f);
        const std::string path = (folder.path() / ("t" + std::to_string(level) + ".gz")).string();
        std::ofstream(path, std::ios::binary) << gz;
        std::string back;
        ASSERT_TRUE(readMaybeGzippedFile(path, back, nullptr)) << level;
        EXPECT_EQ(back, text) << level;
        if (level == 1)
            fastest = gz.size();
        if (level == 9)
            smallest = gz.size();
    }
    EXPECT_GT(fastest, smallest);
}

}  // namespace
}  // namespace fdp::sys
