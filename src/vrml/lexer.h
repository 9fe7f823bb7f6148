#pragma once

#include "diagnostic.h"
#include "input.h"

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace fdp::vrml {

class BulkNumberReader;

// Tokenizer for the VRML97 classic encoding (ISO/IEC 14772-1, clause 5 and annex A). It reads straight from
// the Input window: numbers are converted in place (no token objects for the millions of numbers a face
// model holds), white space, commas and comments are skipped, and line and column are tracked for messages.
// Every read function skips leading white space first and returns false, consuming nothing, when the next
// token is not of the kind asked for; the parser then reports what it expected.
class Lexer {
public:
    enum class Token {
        End,
        Identifier,
        String,
        Number,
        OpenBrace,
        CloseBrace,
        OpenBracket,
        CloseBracket,
        Period,
        Other
    };

    // Starts `skip` bytes into the input's window (past a byte order mark).
    explicit Lexer(Input& input, std::size_t skip = 0);
    ~Lexer();

    // The kind of the next token (after white space); Token::End at the end of the input.
    Token peek();
    // The position of the next token (after white space).
    SourcePos pos();
    // "'Transform'", "'{'", "the number 12", "a string", "the end of the file": for "expected X but found Y".
    std::string describeNext();

    // Consumes the single-character token `c` ({ } [ ] .) when it comes next.
    bool accept(char c);
    bool readIdentifier(std::string& out);
    // Compares the next identifier with `word` and consumes it when equal.
    bool acceptKeyword(std::string_view word);
    bool readString(std::string& out);
    bool readFloat(float& out);
    bool readDouble(double& out);
    // Decimal or 0x hexadecimal; hexadecimal values up to 0xFFFFFFFF wrap to int32 (SFImage pixels use them).
    bool readInt(std::int32_t& out);
    // TRUE or FALSE.
    bool readBool(bool& out);
    // Appends numbers up to the first token that is not one (left for the caller: ']' normally). Returns false
    // at a badly formed number, with lastFound() saying what it was. readInts takes decimal and hexadecimal.
    bool readFloats(std::vector<float>& out);
    bool readInts(std::vector<std::int32_t>& out);

    // Why the last read failed when the next token had the right kind but a bad form ("number out of range",
    // "unterminated string"); empty otherwise. Cleared by each read.
    const std::string& lastProblem() const { return m_problem; }
    // When the last read failed on a badly formed token, what was found, for "expected X but found Y"
    // ("the invalid number '1.2.3'", "'2.5'", "'4294967296', which is out of range"); empty otherwise.
    const std::string& lastFound() const { return m_found; }
    // Why the input stopped early (a read error or damaged gzip data); empty at a normal end.
    const std::string& inputError() const { return m_input.error(); }

    // Skips one token of any kind (used to resynchronise after unknown content); false at the end.
    bool skipToken();

private:
    void skipSpace();
    bool ensure(std::size_t n);
    // Length of the run of number characters at the cursor; ensures they are in the window.
    std::size_t numberSpan();
    bool finishNumber(std::size_t length);
    std::string badToken(std::size_t length) const;
    template <typename T>
    bool readNumbers(std::vector<T>& out);
    template <typename T>
    bool readNumbersInBulk(std::vector<T>& out);
    // Offset in the whole stream of `p`, a position in the window.
    std::uint64_t streamOffset(const char* p) const;
    std::unique_ptr<BulkNumberReader> m_bulk;  // the helper thread, started by the first large array
    std::uint64_t m_bulkRetryAt = 0;

    Input& m_input;
    const char* m_p;
    std::uint64_t m_line = 1;
    std::uint64_t m_lineStart = 0;          // stream offset of the first character of the current line
    std::uint64_t m_lineContinuations = 0;  // UTF-8 continuation bytes consumed on the current line
    std::string m_problem;
    std::string m_found;
};

// Exposed for tests and benchmarks: converts a VRML number token (sign, digits, point, exponent) exactly as
// the lexer does. Returns false when `text` is not a whole number token.
bool parseFloatToken(std::string_view text, float& out);
bool parseDoubleToken(std::string_view text, double& out);

}  // namespace fdp::vrml
