// Reading ahead: the pieces a stream is read in, and the windows the Input builds of them, whatever the piece
// size, the room before a piece, the reads the stream gives and whether a thread reads ahead.

#include "vrml/flatten.h"
#include "vrml/input.h"
#include "vrml/loader.h"
#include "vrml/parser.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <random>
#include <string>
#include <tuple>

namespace fdp::vrml {
namespace {

// `text` in reads of 1 to `maxRead` bytes (a pipe or zlib gives such short reads); fails with `failure` once
// `failAt` bytes are read.
class ScriptedStream final : public ByteStream {
public:
    ScriptedStream(std::string text, std::size_t maxRead, std::size_t failAt = std::string::npos,
                   std::string failure = {})
        : m_text(std::move(text)), m_maxRead(maxRead), m_failAt(failAt), m_failure(std::move(failure))
    {}
    long read(char* dst, std::size_t size, std::string& error) override
    {
        if (m_at >= m_failAt) {
            error = m_failure;
            return -1;
        }
        const std::size_t limit = std::min({size, m_maxRead, m_text.size() - m_at, m_failAt - m_at});
        const std::size_t n = limit == 0 ? 0 : 1 + m_random() % limit;
        std::copy_n(m_text.data() + m_at, n, dst);
        m_at += n;
        return long(n);
    }
    std::uint64_t position() const override { return m_at; }

private:
    std::string m_text;
    std::size_t m_maxRead;
    std::size_t m_failAt;
    std::string m_failure;
    std::size_t m_at = 0;
    std::minstd_rand m_random{3};
};

std::string someText(std::size_t size)
{
    std::string text;
    for (std::size_t i = 0; text.size() < size; ++i)
        text += char('a' + i % 26);
    return text;
}

class ReadAheadTest : public ::testing::TestWithParam<bool> {};

TEST_P(ReadAheadTest, PiecesHoldTheStreamInOrderThenEnd)
{
    const std::string text = someText(1000);
    ReadAhead ahead(std::make_unique<ScriptedStream>(text, 7), 64, 16, GetParam());
    std::string seen;
    std::uint64_t position = 0;
    for (;;) {
        Piece piece = ahead.take();
        ASSERT_LE(piece.size, 64u);
        EXPECT_GE(piece.position, position);
        position = piece.position;
        seen.append(piece.data(ahead.front()), piece.size);
        const bool end = piece.end;
        ahead.giveBack(std::move(piece));
        if (end)
            break;
        ASSERT_LE(seen.size(), text.size()) << "a piece not flagged as the last one past the end";
    }
    EXPECT_EQ(seen, text);
    EXPECT_EQ(position, text.size());
    const Piece after = ahead.take();
    EXPECT_TRUE(after.end);
    EXPECT_EQ(after.size, 0u);
    EXPECT_TRUE(after.error.empty());
}

TEST_P(ReadAheadTest, AFailedReadEndsTheStreamWithItsReason)
{
    ReadAhead ahead(std::make_unique<ScriptedStream>(someText(1000), 5, 300, "the disk went away"), 64, 0, GetParam());
    std::size_t bytes = 0;
    Piece piece;
    do {
        ahead.giveBack(std::move(piece));
        piece = ahead.take();
        bytes += piece.size;
    } while (!piece.end);
    EXPECT_EQ(bytes, 300u);
    EXPECT_EQ(piece.error, "the disk went away");
    EXPECT_EQ(ahead.take().error, "the disk went away") << "every later piece says it too";
}

INSTANTIATE_TEST_SUITE_P(Reading, ReadAheadTest, ::testing::Bool(),
                         [](const auto& info) { return info.param ? "Threaded" : "OnTheCallersThread"; });

TEST(ReadAhead, StopsItsThreadWhenDroppedWithPiecesUntaken)
{
    // The thread fills every buffer and waits for one back; dropping the reader must not wait for that.
    auto ahead = std::make_unique<ReadAhead>(std::make_unique<ScriptedStream>(someText(1 << 20), 4096), 256, 0, true);
    Piece first = ahead->take();
    EXPECT_EQ(first.size, 256u);
    ahead.reset();
    SUCCEED();
}

// piece size, room before a piece, largest read, threaded
using InputCase = std::tuple<std::size_t, std::size_t, std::size_t, bool>;

class InputWindowTest : public ::testing::TestWithParam<InputCase> {};

// Random refills, keeping from a random place and asking for a random number of bytes, some more than a piece
// or than the room before one: the window always holds the stream's bytes at its offset, and as many as asked
// for until the stream ends.
TEST_P(InputWindowTest, WindowsAlwaysHoldTheStreamsBytes)
{
    const auto [pieceSize, front, maxRead, threaded] = GetParam();
    const std::string text = someText(5000) + std::string("\n0123456789") + someText(777);
    auto input =
        Input::fromStream(std::make_unique<ScriptedStream>(text, maxRead), text.size(), pieceSize, front, threaded);
    std::minstd_rand random(11);
    int refills = 0;
    while (!input->atEof()) {
        const std::size_t window = std::size_t(input->end() - input->begin());
        const std::size_t keep = window == 0 ? 0 : random() % (window + 1);
        const std::size_t want = 1 + random() % (3 * pieceSize);
        const std::uint64_t keptOffset = input->baseOffset() + keep;
        const std::size_t kept = window - keep;
        input->refill(input->begin() + keep, kept + want);
        ++refills;
        ASSERT_EQ(input->baseOffset(), keptOffset);
        const std::size_t now = std::size_t(input->end() - input->begin());
        ASSERT_EQ(std::string(input->begin(), now), text.substr(keptOffset, now)) << "refill " << refills;
        if (!input->atEof())
            ASSERT_GE(now, kept + want) << "refill " << refills;
        else
            ASSERT_EQ(keptOffset + now, text.size());
    }
    const char* const begin = input->begin();
    const std::uint64_t base = input->baseOffset();
    EXPECT_FALSE(input->refill(input->end(), 1)) << "nothing more after the end";
    EXPECT_EQ(input->begin(), begin) << "and the window stays";
    EXPECT_EQ(input->baseOffset(), base);
    EXPECT_EQ(input->sourcePosition(), text.size());
    EXPECT_TRUE(input->error().empty());
    EXPECT_GT(refills, 10);
}

INSTANTIATE_TEST_SUITE_P(Reading, InputWindowTest,
                         ::testing::Values(InputCase{64, 64, 7, true}, InputCase{64, 64, 7, false},
                                           InputCase{16, 0, 3, true}, InputCase{100, 10, 100, true},
                                           InputCase{1, 1, 1, false}, InputCase{300, 4000, 13, true}));

// A model with every kind of token, comments and a multi-line string, and a mistake near its end.
std::string modelText()
{
    std::string text =
        "#VRML V2.0 utf8\n# exported\nWorldInfo { title \"a title\\nover \\\"two\\\" lines\" }\n"
        "DEF Skin Transform { translation 0 0.5 -1e-2 children [\n"
        "  Shape { appearance Appearance { material Material { diffuseColor 0.8 0.6 0.5 } }\n"
        "    geometry IndexedFaceSet { coord Coordinate { point [\n";
    for (int i = 0; i < 400; ++i)
        text += "      " + std::to_string(i * 0.01) + " " + std::to_string(-i) + "," + std::to_string(i % 7) +
                (i % 50 == 0 ? " # a comment inside the array\n" : "\n");
    text += "    ] }\n    coordIndex [";
    for (int i = 0; i + 2 < 400; ++i)
        text += " " + std::to_string(i) + " " + std::to_string(i + 1) + " " + std::to_string(i + 2) + " -1,";
    text += " ] } } ] }\n";
    return text;
}

std::string parseAndFlatten(Input& input, Diagnostics& diagnostics)
{
    ParsedFile parsed;
    if (!parseVrml(input, "model.wrl", {}, parsed, diagnostics))
        return "(no scene)";
    Scene scene;
    if (!flattenScene(parsed, {}, {}, scene, diagnostics))
        return "(no scene)";
    std::string summary;
    for (const Surface& s : scene.surfaces) {
        summary += s.name + ":" + std::to_string(s.positions.size()) + "/" + std::to_string(s.triangles.size());
        for (const glm::vec3& p : s.positions)
            summary += " " + std::to_string(p.x) + "," + std::to_string(p.y) + "," + std::to_string(p.z);
    }
    return summary;
}

std::string formatted(const Diagnostics& diagnostics)
{
    std::string text;
    for (const Diagnostic& d : diagnostics)
        text += d.format() + "\n";
    return text;
}

TEST(InputPieces, AModelParsesTheSameInAnyPiecesAsInOneWindow)
{
    for (const std::string& text : {modelText(), modelText().replace(modelText().size() - 40, 3, "1x2")}) {
        Diagnostics expectedDiagnostics;
        auto whole = Input::fromText(text);
        const std::string expected = parseAndFlatten(*whole, expectedDiagnostics);
        for (const auto& [piece, front] : {std::pair{1, 0}, std::pair{7, 3}, std::pair{64, 64}, std::pair{4096, 0}}) {
            Diagnostics diagnostics;
            auto input = Input::fromStream(std::make_unique<ScriptedStream>(text, 5), text.size(), std::size_t(piece),
                                           std::size_t(front), true);
            EXPECT_EQ(parseAndFlatten(*input, diagnostics), expected) << "pieces of " << piece;
            EXPECT_EQ(formatted(diagnostics), formatted(expectedDiagnostics)) << "pieces of " << piece;
        }
    }
}

TEST(InputPieces, AReadErrorIsReportedWithItsReasonAndPlace)
{
    const std::string text = modelText();
    auto input = Input::fromStream(std::make_unique<ScriptedStream>(text, 100, 2000, "the disk went away"), text.size(),
                                   256, 256, true);
    Diagnostics diagnostics;
    EXPECT_EQ(parseAndFlatten(*input, diagnostics), "(no scene)");
    const std::string message = formatted(diagnostics);
    EXPECT_NE(message.find("the disk went away"), std::string::npos) << message;
    EXPECT_NE(message.find("model.wrl:"), std::string::npos) << message;
}

}  // namespace
}  // namespace fdp::vrml
