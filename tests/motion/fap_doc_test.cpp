#include "motion/fap_table.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fdp::motion {
namespace {

std::vector<std::string> cells(const std::string& row)
{
    std::vector<std::string> out;
    std::stringstream in(row);
    std::string cell;
    std::getline(in, cell, '|');  // before the first bar
    while (std::getline(in, cell, '|')) {
        const auto b = cell.find_first_not_of(' '), e = cell.find_last_not_of(' ');
        out.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
    }
    return out;
}

std::string number(float v)
{
    std::ostringstream s;
    s << v;
    return s.str();
}

// docs/motion-cloning.md's FAP table is the one the code has: numbers, names, units, points, full values, ranges.
TEST(FapDoc, TheDocumentedTableIsTheCodes)
{
    std::ifstream doc(FDP_TEST_DATA_DIR "/../../docs/motion-cloning.md");
    ASSERT_TRUE(doc) << "docs/motion-cloning.md";
    std::vector<std::vector<std::string>> rows;
    for (std::string line; std::getline(doc, line);)
        if (line.rfind("| ", 0) == 0 && line.size() > 2 && std::isdigit(static_cast<unsigned char>(line[2])))
            if (auto c = cells(line); c.size() >= 8 && c[1].size() > 2 && c[1].front() == '`')
                rows.push_back(c);
    ASSERT_EQ(rows.size(), lowLevelFaps().size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const FapInfo& f = lowLevelFaps()[i];
        const auto& c = rows[i];
        EXPECT_EQ(c[0], std::to_string(f.number));
        EXPECT_EQ(c[1], "`" + std::string(f.name) + "`");
        EXPECT_EQ(c[2], unitName(f.unit)) << f.name;
        EXPECT_EQ(c[3], f.description) << f.name;
        EXPECT_EQ(c[5], f.point) << f.name;
        EXPECT_EQ(c[6], number(f.fullValue)) << f.name;
        EXPECT_EQ(c[7], number(f.minValue) + " .. " + number(f.maxValue)) << f.name;
    }
}

}  // namespace
}  // namespace fdp::motion
