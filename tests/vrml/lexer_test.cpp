#include "vrml/digits.h"
#include "vrml/input.h"
#include "vrml/lexer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <unistd.h>
#include <charconv>
#include <memory>
#include <random>
#include <string>

namespace fdp::vrml {
namespace {

struct FloatCase {
    const char* text;
    float expected;
};

class FloatTokenTest : public ::testing::TestWithParam<FloatCase> {};

TEST_P(FloatTokenTest, ConvertsLikeTheStandardLibrary)
{
    const FloatCase& c = GetParam();
    float value = 12345.0f;
    ASSERT_TRUE(parseFloatToken(c.text, value)) << c.text;
    EXPECT_EQ(value, c.expected) << c.text;
    EXPECT_EQ(std::signbit(value), std::signbit(c.expected)) << c.text;
}

INSTANTIATE_TEST_SUITE_P(Lexer, FloatTokenTest,
                         ::testing::Values(FloatCase{"0", 0.0f}, FloatCase{"-0", -0.0f}, FloatCase{"1", 1.0f},
                                           FloatCase{"+2.5", 2.5f}, FloatCase{"-0.465706", -0.465706f},
                                           FloatCase{".5", 0.5f}, FloatCase{"5.", 5.0f}, FloatCase{"-.25", -0.25f},
                                           FloatCase{"6.13594e-005", 6.13594e-005f}, FloatCase{"1E3", 1000.0f},
                                           FloatCase{"1e+2", 100.0f}, FloatCase{"3.4028234e38", 3.4028234e38f},
                                           FloatCase{"1.17549435e-38", 1.17549435e-38f},
                                           FloatCase{"0.000000000000000000000000001", 1e-27f},
                                           FloatCase{"123456789012345678901234567890", 1.2345679e29f},
                                           FloatCase{"0.1234567890123456789012345", 0.12345679f}));

TEST(Lexer, RejectsMalformedNumbers)
{
    float f;
    for (const char* bad : {"", "-", "+", ".", "1e", "1e+", "1.2.3", "1..2", "e5", "--1", "1x"})
        EXPECT_FALSE(parseFloatToken(bad, f)) << bad;
}

// Every float printed with 6 to 9 significant digits, as exporters write them, converts to exactly the float
// std::from_chars gives (the fast path must round correctly).
TEST(Lexer, FastPathAgreesWithFromChars)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> mantissa(-1.0f, 1.0f);
    std::uniform_int_distribution<int> exponent(-12, 12);
    char buf[64];
    for (int i = 0; i < 200000; ++i) {
        const float x = mantissa(rng) * std::pow(10.0f, float(exponent(rng)));
        const int digits = 6 + i % 4;
        const int n = std::snprintf(buf, sizeof buf, (i % 3) ? "%.*g" : "%.*e", digits, double(x));
        float expected = 0, actual = 0;
        std::from_chars(buf + (buf[0] == '-' ? 1 : 0), buf + n, expected);
        if (buf[0] == '-')
            expected = -expected;
        ASSERT_TRUE(parseFloatToken(std::string_view(buf, std::size_t(n)), actual)) << buf;
        ASSERT_EQ(actual, expected) << buf;
    }
}

std::string writeTemp(const std::string& text)
{
    char path[] = "/tmp/fdp-bulk-XXXXXX";
    const int fd = mkstemp(path);
    EXPECT_GE(fd, 0);
    EXPECT_EQ(write(fd, text.data(), text.size()), ssize_t(text.size()));
    close(fd);
    return path;
}

// `text` in a temporary file, opened as the loader opens files (read in windows, large arrays on the bulk path);
// the file is removed when done, whether the test passed or not.
struct TempFile {
    const std::string path;
    std::string error;
    std::unique_ptr<Input> input;
    std::unique_ptr<Lexer> lexer;
    explicit TempFile(const std::string& text) : path(writeTemp(text))
    {
        input = Input::openFile(path, error);
        if (input)
            lexer = std::make_unique<Lexer>(*input);
    }
    ~TempFile() { unlink(path.c_str()); }
};

struct Lexed {
    std::string text;
    std::unique_ptr<Input> input;
    Lexer lexer;
    explicit Lexed(std::string t) : text(std::move(t)), input(Input::fromText(text)), lexer(*input) {}
};

TEST(Lexer, SkipsCommentsCommasAndWhiteSpaceAndTracksPositions)
{
    const std::string text = "# comment\n  , ,Transform # another\n\t{ 1,2 }";
    Lexed l(text);
    EXPECT_EQ(l.lexer.pos().line, 2);
    EXPECT_EQ(l.lexer.pos().column, 6);
    std::string id;
    ASSERT_TRUE(l.lexer.readIdentifier(id));
    EXPECT_EQ(id, "Transform");
    EXPECT_EQ(l.lexer.pos().line, 3);
    EXPECT_EQ(l.lexer.pos().column, 2);
    EXPECT_TRUE(l.lexer.accept('{'));
    std::int32_t a = 0, b = 0;
    EXPECT_TRUE(l.lexer.readInt(a));
    EXPECT_TRUE(l.lexer.readInt(b));
    EXPECT_EQ(a, 1);
    EXPECT_EQ(b, 2);
    EXPECT_TRUE(l.lexer.accept('}'));
    EXPECT_EQ(l.lexer.peek(), Lexer::Token::End);
}

TEST(Lexer, CountsWindowsAndOldMacLineEnds)
{
    Lexed l("a\r\nb\rc\n\nd");
    std::string id;
    for (int expectedLine : {1, 2, 3, 5}) {
        EXPECT_EQ(l.lexer.pos().line, expectedLine);
        ASSERT_TRUE(l.lexer.readIdentifier(id));
    }
}

TEST(Lexer, IdentifiersFollowTheGrammar)
{
    Lexed l("ME_Cube.001 a+b-c 3D _x \xC3\xA9t\xC3\xA9");
    std::string id;
    ASSERT_TRUE(l.lexer.readIdentifier(id));
    EXPECT_EQ(id, "ME_Cube");                         // '.' ends an identifier (ROUTE a.b)
    EXPECT_EQ(l.lexer.peek(), Lexer::Token::Number);  // and ".001" is a number
    float f;
    ASSERT_TRUE(l.lexer.readFloat(f));
    std::int32_t n;
    ASSERT_TRUE(l.lexer.readIdentifier(id));
    EXPECT_EQ(id, "a+b-c");
    EXPECT_FALSE(l.lexer.readIdentifier(id));  // a digit cannot start one
    EXPECT_FALSE(l.lexer.readInt(n));          // and "3D" is not a number either
    EXPECT_EQ(l.lexer.lastFound(), "'3D'");
    l.lexer.skipToken();
    ASSERT_TRUE(l.lexer.readIdentifier(id));
    EXPECT_EQ(id, "_x");
    ASSERT_TRUE(l.lexer.readIdentifier(id));
    EXPECT_EQ(id, "\xC3\xA9t\xC3\xA9");  // UTF-8 names are identifiers
}

TEST(Lexer, StringsWithEscapesAndNewlines)
{
    Lexed l("\"a \\\"quoted\\\" \\\\ path\" \"two\nlines\" x");
    std::string s;
    ASSERT_TRUE(l.lexer.readString(s));
    EXPECT_EQ(s, "a \"quoted\" \\ path");
    ASSERT_TRUE(l.lexer.readString(s));
    EXPECT_EQ(s, "two\nlines");
    EXPECT_EQ(l.lexer.pos().line, 2);
}

TEST(Lexer, UnterminatedStringSaysWhereItOpened)
{
    Lexed l("\n  \"never closed");
    std::string s;
    EXPECT_FALSE(l.lexer.readString(s));
    EXPECT_NE(l.lexer.lastProblem().find("line 2, column 3"), std::string::npos) << l.lexer.lastProblem();
}

TEST(Lexer, IntegersDecimalHexAndRange)
{
    Lexed l("-1 2147483647 -2147483648 0xFF 0xFFFFFFFF 2147483648");
    std::int32_t v;
    ASSERT_TRUE(l.lexer.readInt(v));
    EXPECT_EQ(v, -1);
    ASSERT_TRUE(l.lexer.readInt(v));
    EXPECT_EQ(v, 2147483647);
    ASSERT_TRUE(l.lexer.readInt(v));
    EXPECT_EQ(v, -2147483647 - 1);
    ASSERT_TRUE(l.lexer.readInt(v));
    EXPECT_EQ(v, 255);
    ASSERT_TRUE(l.lexer.readInt(v));
    EXPECT_EQ(v, -1);  // SFImage pixels wrap
    EXPECT_FALSE(l.lexer.readInt(v));
    EXPECT_EQ(l.lexer.lastFound(), "'2147483648', which is out of range");
}

TEST(Lexer, FloatGluedToAWordIsOneBadToken)
{
    Lexed l("1.5foo");
    float f;
    EXPECT_FALSE(l.lexer.readFloat(f));
    EXPECT_EQ(l.lexer.lastFound(), "the invalid number '1.5foo'");
}

TEST(Lexer, BoolKeywordsNeedWholeWords)
{
    Lexed l("TRUE FALSEHOOD");
    bool b = false;
    EXPECT_TRUE(l.lexer.readBool(b));
    EXPECT_TRUE(b);
    EXPECT_FALSE(l.lexer.readBool(b));
}

// Tokens that straddle the reader's 1 MiB window must read as if the text were contiguous.
TEST(Lexer, TokensAcrossWindowBoundaries)
{
    std::string text;
    std::vector<float> expected;
    for (int i = 0; text.size() < 3 * Input::kChunk; ++i) {
        const float v = float(i) * 0.001953125f - 17.5f;
        char buf[32];
        const auto r = std::to_chars(buf, buf + sizeof buf, v);
        text.append(buf, r.ptr);
        text += (i % 7 == 0) ? "\n" : " ";
        expected.push_back(v);
    }
    const TempFile file(text);
    ASSERT_TRUE(file.lexer) << file.error;
    Lexer& lexer = *file.lexer;
    for (std::size_t i = 0; i < expected.size(); ++i) {
        float f;
        ASSERT_TRUE(lexer.readFloat(f)) << "number " << i;
        ASSERT_EQ(f, expected[i]) << "number " << i;
    }
    EXPECT_EQ(lexer.peek(), Lexer::Token::End);
}

}  // namespace
}  // namespace fdp::vrml

namespace fdp::vrml {
namespace {

// Large arrays are converted on two threads a window at a time; the result, the line count and the place of
// a bad number must be exactly what the one-number-at-a-time path gives.

TEST(Lexer, BulkArraysMatchTheCarefulPath)
{
    std::string text;
    std::vector<float> expected;
    std::vector<std::int32_t> expectedInts;
    int lines = 0;
    for (int i = 0; text.size() < 5 * Input::kChunk; ++i) {
        const float v = float(i % 1000) * 0.0137f - 3.0f;
        char buf[32];
        const auto r = std::to_chars(buf, buf + sizeof buf, v);
        text.append(buf, r.ptr);
        text += (i % 3 == 2) ? (i % 2 ? ",\r\n" : ",\n") : " ";
        lines += i % 3 == 2;
        expected.push_back(v);
    }
    text += "] ";
    for (int i = 0; text.size() < 9 * Input::kChunk; ++i) {
        text += std::to_string(i % 7 == 6 ? -1 : i * 37 % 100003);
        text += i % 8 == 7 ? "\n" : ", ";
        lines += i % 8 == 7;
        expectedInts.push_back(i % 7 == 6 ? -1 : i * 37 % 100003);
    }
    text += "]\nend";
    ++lines;
    const TempFile file(text);
    ASSERT_TRUE(file.lexer) << file.error;
    Lexer& lexer = *file.lexer;
    std::vector<float> floats;
    ASSERT_TRUE(lexer.readFloats(floats));
    ASSERT_EQ(floats.size(), expected.size());
    EXPECT_EQ(floats, expected);
    ASSERT_TRUE(lexer.accept(']'));
    std::vector<std::int32_t> ints;
    ASSERT_TRUE(lexer.readInts(ints));
    EXPECT_EQ(ints, expectedInts);
    ASSERT_TRUE(lexer.accept(']'));
    EXPECT_EQ(lexer.pos().line, lines + 1);
    EXPECT_EQ(lexer.pos().column, 1);
}

// Arrays of every length one after the other, some ending inside a window and the next one starting there, one
// with a comment and one on a single long line: each must come out whole whichever path reads which part.
TEST(Lexer, ArraysOfEveryLengthInARowMatchTheCarefulPath)
{
    std::string text;
    std::vector<std::vector<std::int32_t>> expected;
    int lines = 0;
    int value = 0;
    for (const std::size_t bytes :
         {std::size_t(5000), std::size_t(70000), std::size_t(300000), std::size_t(40), std::size_t(900000),
          std::size_t(200000), std::size_t(2500000), std::size_t(130000)}) {
        std::vector<std::int32_t>& array = expected.emplace_back();
        const bool oneLine = bytes == 200000;
        const std::size_t start = text.size();
        for (int i = 0; text.size() - start < bytes; ++i, ++value) {
            array.push_back(value % 9 == 8 ? -1 : value % 65537);
            text += std::to_string(array.back());
            const bool lineEnd = !oneLine && i % 4 == 3;
            text += lineEnd ? ",\n" : ", ";
            lines += lineEnd;
            if (bytes == 300000 && i == 20000) {
                text += "# a comment in the middle\n";
                ++lines;
            }
        }
        text += "]\n";
        ++lines;
    }
    text += "end";
    const TempFile file(text);
    ASSERT_TRUE(file.lexer) << file.error;
    Lexer& lexer = *file.lexer;
    for (std::size_t a = 0; a < expected.size(); ++a) {
        SCOPED_TRACE("array " + std::to_string(a));
        std::vector<std::int32_t> ints;
        ASSERT_TRUE(lexer.readInts(ints));
        EXPECT_EQ(ints, expected[a]);
        ASSERT_TRUE(lexer.accept(']'));
    }
    EXPECT_EQ(lexer.pos().line, lines + 1);
    EXPECT_EQ(lexer.pos().column, 1);
}

TEST(Lexer, BadNumberDeepInABulkArrayIsReportedWhereItIs)
{
    std::string text;
    int line = 1;
    while (text.size() < 3 * Input::kChunk) {
        text += "0.25 -1.5 2\n";
        ++line;
    }
    text += "0.25 1.2.3 2\n";
    for (int i = 0; i < 1000; ++i)
        text += "1 2 3\n";
    text += "]";
    const TempFile file(text);
    ASSERT_TRUE(file.lexer) << file.error;
    Lexer& lexer = *file.lexer;
    std::vector<float> floats;
    EXPECT_FALSE(lexer.readFloats(floats));
    EXPECT_EQ(lexer.lastFound(), "the invalid number '1.2.3'");
    EXPECT_EQ(lexer.pos().line, line);
    EXPECT_EQ(lexer.pos().column, 6);
}

// The eight-at-a-time digit reader against the obvious loop: every count of leading digits, followed by every
// byte that is not a digit (the borrows and carries of the word arithmetic start there).
TEST(Lexer, EightDigitsAtATimeMatchOneAtATime)
{
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> digit(0, 9), byte(0, 255);
    for (int n = 0; n <= 8; ++n)
        for (int stop = 0; stop < 256; ++stop) {
            if (stop >= '0' && stop <= '9')
                continue;
            for (int round = 0; round < 20; ++round) {
                char text[8];
                std::uint64_t expected = 0;
                for (int i = 0; i < 8; ++i) {
                    const int d = digit(rng);
                    text[i] = i < n ? char('0' + d) : i == n ? char(stop) : char(byte(rng));
                    if (i < n)
                        expected = expected * 10 + std::uint64_t(d);
                }
                if (round == 0 && n < 8)
                    std::fill(text + n + 1, text + 8, char(stop));
                std::uint64_t value = 12345;
                ASSERT_EQ(digits::leadingDigits8(text, value), n) << std::string(text, 8);
                ASSERT_EQ(value, expected) << std::string(text, 8);
            }
        }
}

// A large array (the bulk path, eight digits and eight spaces at a time) of numbers of every shape an exporter
// or a hand might write: 1 to 20 significant digits, leading zeros, signs, exponents; lines indented by 0 to 19
// spaces or a tab, Unix and Windows line ends. Each must convert to what std::from_chars gives.
TEST(Lexer, BulkNumbersOfEveryShapeConvertLikeFromChars)
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::uniform_int_distribution<int> power(-30, 30), any(0, 1 << 30);
    std::string floatText, intText;
    std::vector<float> expectedFloats;
    std::vector<std::int32_t> expectedInts;
    const auto separate = [&](std::string& text, int i) {
        if (i % 5 != 4) {
            text += (i % 3) ? ", " : " ";
            return;
        }
        text += (i % 2) ? ",\r\n" : "\n";
        text += (i % 21 == 4) ? std::string("\t") : std::string(std::size_t(i % 20), ' ');
    };
    char buf[64];
    // The edges of the common numbers' short path: seven and eight digits on either side of the point, a point
    // with no digit after it, negative zeros, leading zeros. First, where the bulk path reads them (the tail of
    // an array is read the careful way).
    for (const char* token : {"5.", "-5.", "-0", "-0.0", "0.0000000", "0.00000000", "9999999.9999999",
                              "9999999.99999999", "99999999.9", "1234567", "12345678", "-0001234.5000", "0.5e1"}) {
        const std::string t = token;
        const bool minus = t[0] == '-';
        float expected = 0;
        const auto r = std::from_chars(t.data() + minus, t.data() + t.size(), expected);
        ASSERT_EQ(r.ptr, t.data() + t.size()) << t;
        expectedFloats.push_back(minus ? -expected : expected);
        floatText += t + " ";
    }
    for (int i = 0; floatText.size() < 4 * Input::kChunk; ++i) {
        const double x = unit(rng) * std::pow(10.0, power(rng) / 3);
        const int digits = 1 + i % 20;
        const char* format = (i % 4 == 0) ? "%.*e" : (i % 4 == 1) ? "%.*f" : "%.*g";
        int n = std::snprintf(buf, sizeof buf, format, digits, x);
        if (i % 7 == 0 && buf[0] != '-')
            n = std::snprintf(buf, sizeof buf, "+%s", std::string(buf, std::size_t(n)).c_str());
        const char* digitsFrom = buf + (buf[0] == '-' || buf[0] == '+');
        float expected = 0;
        const auto r = std::from_chars(digitsFrom, buf + n, expected);
        ASSERT_EQ(r.ptr, buf + n) << buf;
        expectedFloats.push_back(buf[0] == '-' ? -expected : expected);
        floatText.append(buf, std::size_t(n));
        separate(floatText, i);
    }
    for (const std::int32_t v : {0, 1234567, -1234567, 12345678, -12345678, 7})
        expectedInts.push_back(v);
    intText += " -0 1234567,-1234567\t012345678 -12345678\n0000007 ";
    for (int i = 0; intText.size() < 4 * Input::kChunk; ++i) {
        const int digits = 1 + i % 10;
        std::int64_t v = any(rng) % (digits >= 10 ? 2147483647LL : std::int64_t(std::pow(10.0, digits)));
        if (i % 3 == 0)
            v = -v;
        expectedInts.push_back(std::int32_t(v));
        intText += (i % 11 == 0 && v >= 0 ? "+" : "") + std::to_string(v);
        separate(intText, i);
    }
    expectedInts.push_back(INT32_MIN);
    intText += " -2147483648 ";
    expectedInts.push_back(INT32_MAX);
    intText += "2147483647 ";
    const TempFile file(floatText + "]\n" + intText + "]\nend");
    ASSERT_TRUE(file.lexer) << file.error;
    Lexer& lexer = *file.lexer;
    std::vector<float> floats;
    ASSERT_TRUE(lexer.readFloats(floats)) << lexer.lastFound();
    ASSERT_EQ(floats.size(), expectedFloats.size());
    for (std::size_t i = 0; i < floats.size(); ++i)
        ASSERT_EQ(std::bit_cast<std::uint32_t>(floats[i]), std::bit_cast<std::uint32_t>(expectedFloats[i])) << i;
    ASSERT_TRUE(lexer.accept(']'));
    std::vector<std::int32_t> ints;
    ASSERT_TRUE(lexer.readInts(ints)) << lexer.lastFound();
    EXPECT_EQ(ints, expectedInts);
    ASSERT_TRUE(lexer.accept(']'));
}

}  // namespace
}  // namespace fdp::vrml
