#include "lexer.h"

#include "bulk_number_reader.h"
#include "char_classes.h"
#include "number_scan.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <limits>
#include <type_traits>

namespace fdp::vrml {

namespace {

constexpr std::size_t kMaxToken = 4096;

using chars::isDigit;
using chars::kChars;
using number_scan::parseNumber;
using number_scan::scanInt;
using number_scan::scanNumber;

}  // namespace

bool parseFloatToken(std::string_view text, float& out)
{
    return parseNumber(text.data(), text.data() + text.size(), out);
}

bool parseDoubleToken(std::string_view text, double& out)
{
    return parseNumber(text.data(), text.data() + text.size(), out);
}

Lexer::Lexer(Input& input, std::size_t skip) : m_input(input), m_p(input.begin() + skip) {}

bool Lexer::ensure(std::size_t n)
{
    if (std::size_t(m_input.end() - m_p) >= n)
        return true;
    const std::uint64_t offset = m_input.baseOffset() + std::uint64_t(m_p - m_input.begin());
    m_input.refill(m_p, n);
    m_p = m_input.begin() + (offset - m_input.baseOffset());
    return std::size_t(m_input.end() - m_p) >= n;
}

void Lexer::skipSpace()
{
    for (;;) {
        if (m_p == m_input.end() && !ensure(1))
            return;
        const char c = *m_p;
        if (c == ' ' || c == '\t' || c == ',') {
            ++m_p;
        } else if (c == '\n' || c == '\r') {
            ++m_p;
            if (c == '\r') {
                if (ensure(1) && *m_p == '\n')
                    ++m_p;
            }
            ++m_line;
            m_lineStart = m_input.baseOffset() + std::uint64_t(m_p - m_input.begin());
            m_lineContinuations = 0;
        } else if (c == '#') {
            for (;;) {
                const char* stop = static_cast<const char*>(std::memchr(m_p, '\n', std::size_t(m_input.end() - m_p)));
                const char* cr =
                    static_cast<const char*>(std::memchr(m_p, '\r', std::size_t((stop ? stop : m_input.end()) - m_p)));
                if (cr)
                    stop = cr;
                if (stop) {
                    m_p = stop;
                    break;
                }
                m_p = m_input.end();
                if (!ensure(1))
                    return;
            }
        } else if (static_cast<unsigned char>(c) < 0x20 && c != 0) {
            ++m_p;  // other control characters (form feed, vertical tab) count as white space
        } else {
            return;
        }
    }
}

SourcePos Lexer::pos()
{
    skipSpace();
    const std::uint64_t offset = m_input.baseOffset() + std::uint64_t(m_p - m_input.begin());
    // Columns count characters, as editors show them: UTF-8 continuation bytes do not count.
    return {
        int(std::min<std::uint64_t>(m_line, std::numeric_limits<int>::max())),
        int(std::min<std::uint64_t>(offset - m_lineStart - m_lineContinuations + 1, std::numeric_limits<int>::max()))};
}

Lexer::Token Lexer::peek()
{
    skipSpace();
    if (m_p == m_input.end())
        return Token::End;
    const unsigned char c = static_cast<unsigned char>(*m_p);
    switch (c) {
        case '{': return Token::OpenBrace;
        case '}': return Token::CloseBrace;
        case '[': return Token::OpenBracket;
        case ']': return Token::CloseBracket;
        case '"': return Token::String;
        case '.':
            if (ensure(2) && isDigit(m_p[1]))
                return Token::Number;
            return Token::Period;
        default: break;
    }
    if (isDigit(char(c)) || c == '+' || c == '-')
        return Token::Number;
    if (kChars.idFirst[c])
        return Token::Identifier;
    return Token::Other;
}

std::string Lexer::describeNext()
{
    switch (peek()) {
        case Token::End:
            return m_input.error().empty() ? "the end of the file" : "unreadable input (" + m_input.error() + ")";
        case Token::String: return "a string";
        case Token::Number: {
            const std::size_t n = numberSpan();
            return "the number " + std::string(m_p, std::min<std::size_t>(n, 40));
        }
        case Token::Identifier: {
            ensure(64);
            std::size_t n = 0;
            while (m_p + n < m_input.end() && n < 60 && kChars.idRest[static_cast<unsigned char>(m_p[n])])
                ++n;
            return "'" + std::string(m_p, n) + "'";
        }
        case Token::Other: {
            const unsigned char c = static_cast<unsigned char>(*m_p);
            if (c == 0)
                return "a NUL byte (is this a binary file?)";
            if (c < 0x20 || c >= 0x7f) {
                char hex[8];
                std::snprintf(hex, sizeof hex, "0x%02X", c);
                return std::string("the byte ") + hex;
            }
            return std::string("'") + char(c) + "'";
        }
        default: return std::string("'") + *m_p + "'";
    }
}

bool Lexer::accept(char c)
{
    skipSpace();
    if (m_p == m_input.end() || *m_p != c)
        return false;
    if (c == '.' && peek() == Token::Number)
        return false;
    ++m_p;
    return true;
}

bool Lexer::readIdentifier(std::string& out)
{
    m_problem.clear();
    m_found.clear();
    if (peek() != Token::Identifier)
        return false;
    ensure(kMaxToken);
    const char* start = m_p;
    const char* end = m_input.end();
    const char* q = m_p;
    while (q < end && kChars.idRest[static_cast<unsigned char>(*q)])
        ++q;
    if (q == end && !m_input.atEof()) {
        m_problem = "identifier longer than 4096 characters";
        return false;
    }
    out.assign(start, q);
    for (const char* s = start; s < q; ++s)
        m_lineContinuations += (static_cast<unsigned char>(*s) & 0xC0) == 0x80;
    m_p = q;
    return true;
}

bool Lexer::acceptKeyword(std::string_view word)
{
    if (peek() != Token::Identifier)
        return false;
    ensure(word.size() + 1);
    const std::size_t avail = std::size_t(m_input.end() - m_p);
    if (avail < word.size() || std::memcmp(m_p, word.data(), word.size()) != 0)
        return false;
    if (avail > word.size() && kChars.idRest[static_cast<unsigned char>(m_p[word.size()])])
        return false;
    m_p += word.size();
    return true;
}

bool Lexer::readString(std::string& out)
{
    m_problem.clear();
    m_found.clear();
    if (peek() != Token::String)
        return false;
    const SourcePos start = pos();
    ++m_p;
    out.clear();
    for (;;) {
        if (m_p == m_input.end() && !ensure(1)) {
            m_problem = "unterminated string (opened at line " + std::to_string(start.line) + ", column " +
                        std::to_string(start.column) + ")";
            return false;
        }
        const char c = *m_p++;
        if (c == '"')
            return true;
        if (c == '\\') {
            if (m_p == m_input.end() && !ensure(1))
                continue;
            out += *m_p++;  // VRML97 defines only \" and \\; any other escaped character stands for itself
            continue;
        }
        if (c == '\n') {
            ++m_line;
            m_lineStart = m_input.baseOffset() + std::uint64_t(m_p - m_input.begin());
            m_lineContinuations = 0;
        } else if ((static_cast<unsigned char>(c) & 0xC0) == 0x80) {
            ++m_lineContinuations;
        }
        out += c;
    }
}

std::size_t Lexer::numberSpan()
{
    ensure(kMaxToken);
    const char* q = m_p;
    const char* end = m_input.end();
    while (q < end && kChars.number[static_cast<unsigned char>(*q)])
        ++q;
    return std::size_t(q - m_p);
}

// The whole word at the cursor that starts with `length` number characters, for messages.
std::string Lexer::badToken(std::size_t length) const
{
    std::size_t n = length;
    while (m_p + n < m_input.end() && n < 40 && (kChars.idRest[static_cast<unsigned char>(m_p[n])] || m_p[n] == '.'))
        ++n;
    return std::string(m_p, std::min<std::size_t>(n, 40));
}

// A number must end at a delimiter: "1.5foo" is one bad token, not a number and a name.
bool Lexer::finishNumber(std::size_t length)
{
    const char* after = m_p + length;
    if (after < m_input.end() && kChars.idRest[static_cast<unsigned char>(*after)]) {
        m_found = "the invalid number '" + badToken(length) + "'";
        return false;
    }
    m_p = after;
    return true;
}

bool Lexer::readFloat(float& out)
{
    m_problem.clear();
    m_found.clear();
    if (peek() != Token::Number)
        return false;
    const std::size_t n = numberSpan();
    if (!parseNumber(m_p, m_p + n, out)) {
        m_found = "the invalid number '" + badToken(n) + "'";
        return false;
    }
    return finishNumber(n);
}

bool Lexer::readDouble(double& out)
{
    m_problem.clear();
    m_found.clear();
    if (peek() != Token::Number)
        return false;
    const std::size_t n = numberSpan();
    if (!parseNumber(m_p, m_p + n, out)) {
        m_found = "the invalid number '" + badToken(n) + "'";
        return false;
    }
    return finishNumber(n);
}

bool Lexer::readInt(std::int32_t& out)
{
    m_problem.clear();
    m_found.clear();
    if (peek() != Token::Number)
        return false;
    const std::size_t n = numberSpan();
    const char* s = m_p;
    const char* end = m_p + n;
    bool negative = false;
    if (s < end && (*s == '+' || *s == '-')) {
        negative = *s == '-';
        ++s;
    }
    std::uint64_t value = 0;
    bool ok = s < end;
    std::uint64_t limit = negative ? 0x80000000ull : 0x7fffffffull;
    if (end - s > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
        limit = 0xffffffffull;
        for (s += 2; s < end && ok; ++s) {
            const char c = *s;
            unsigned d = isDigit(c)               ? unsigned(c - '0')
                         : (c >= 'a' && c <= 'f') ? unsigned(c - 'a' + 10)
                         : (c >= 'A' && c <= 'F') ? unsigned(c - 'A' + 10)
                                                  : 99u;
            ok = d < 16;
            value = value * 16 + d;
            if (value > limit)
                break;
        }
    } else {
        for (; s < end && ok; ++s) {
            ok = isDigit(*s);
            value = value * 10 + unsigned(*s - '0');
            if (value > limit)
                break;
        }
    }
    if (!ok || s != end) {
        const std::string text = badToken(n);
        if (ok && value > limit)
            m_found = "'" + text + "', which is out of range";
        else
            m_found = "'" + text + "'";
        return false;
    }
    const auto magnitude = std::int64_t(value);
    out = negative ? std::int32_t(-magnitude) : std::int32_t(std::uint32_t(value));
    return finishNumber(n);
}

bool Lexer::readBool(bool& out)
{
    if (acceptKeyword("TRUE")) {
        out = true;
        return true;
    }
    if (acceptKeyword("FALSE")) {
        out = false;
        return true;
    }
    return false;
}

bool Lexer::skipToken()
{
    std::string scratch;
    switch (peek()) {
        case Token::End: return false;
        case Token::Identifier:
            if (!readIdentifier(scratch))
                ++m_p;
            return true;
        case Token::String: readString(scratch); return true;
        case Token::Number: {
            const std::size_t n = numberSpan();
            m_p += std::max<std::size_t>(n, 1);
            return true;
        }
        default: ++m_p; return true;
    }
}

Lexer::~Lexer() = default;

std::uint64_t Lexer::streamOffset(const char* p) const
{
    return m_input.baseOffset() + std::uint64_t(p - m_input.begin());
}

// A large array's numbers, a window at a time, on two cores (bulk_number_reader.h). Returns false, having
// consumed nothing, when the window is small or holds anything but numbers.
template <typename T>
bool Lexer::readNumbersInBulk(std::vector<T>& out)
{
    // After a run that failed, the careful path reads up to its end before bulk is tried again.
    if (streamOffset(m_p) < m_bulkRetryAt)
        return false;
    // Slide the window on rather than read the tail of this one number by number.
    if (std::size_t(m_input.end() - m_p) < Input::kChunk && !m_input.atEof())
        ensure(Input::kChunk);
    const BulkStretch stretch = findBulkStretch(m_p, m_input.end(), m_input.atEof());
    if (!stretch.fit()) {
        if (stretch.unfitUntil)
            m_bulkRetryAt = streamOffset(stretch.unfitUntil);
        return false;
    }
    if (!m_bulk)
        m_bulk = std::make_unique<BulkNumberReader>();
    BulkLines lines;
    if (!m_bulk->read(stretch, out, lines)) {
        m_bulkRetryAt = streamOffset(stretch.stop);
        return false;
    }
    m_line += lines.count;
    if (lines.lastStart) {
        m_lineStart = streamOffset(lines.lastStart);
        m_lineContinuations = 0;
    }
    m_p = stretch.stop;
    return true;
}

// Numbers of an MF field are the bulk of a model: read them in one tight loop over the window, without the
// per-token bookkeeping of readFloat.
template <typename T>
bool Lexer::readNumbers(std::vector<T>& out)
{
    m_problem.clear();
    m_found.clear();
    for (;;) {
        if (std::size_t(m_input.end() - m_p) < kMaxToken && !m_input.atEof())
            ensure(kMaxToken);
        if (readNumbersInBulk(out))
            continue;
        const char* p = m_p;
        const char* const end = m_input.end();
        while (p < end && (*p == ' ' || *p == ',' || *p == '\t'))
            ++p;
        m_p = p;
        if (p == end) {
            if (!ensure(1))
                return true;
            continue;
        }
        const char c = *p;
        if (c == '\n' || c == '\r' || c == '#') {
            skipSpace();
            continue;
        }
        if (!isDigit(c) && c != '-' && c != '+' && c != '.')
            return true;
        T value;
        const char* after = nullptr;
        if constexpr (std::is_same_v<T, std::int32_t>) {
            // Decimal integers in range; anything else (hexadecimal, a point, overflow) takes readInt's path.
            const char* q = scanInt(p + (c == '-' || c == '+'), end, c == '-', value);
            if (q && (q == end || !kChars.number[static_cast<unsigned char>(*q)])) {
                after = q;
            } else {
                std::int32_t slow;
                if (!readInt(slow))
                    return false;
                out.push_back(slow);
                continue;
            }
        } else {
            after = scanNumber(p, end, value);
        }
        if (!after || (after < end && (kChars.number[static_cast<unsigned char>(*after)] ||
                                       kChars.idRest[static_cast<unsigned char>(*after)]))) {
            m_found = "the invalid number '" + badToken(std::size_t((after ? after : p + 1) - p)) + "'";
            return false;
        }
        out.push_back(value);
        m_p = after;
    }
}

bool Lexer::readFloats(std::vector<float>& out) { return readNumbers(out); }
bool Lexer::readInts(std::vector<std::int32_t>& out) { return readNumbers(out); }

}  // namespace fdp::vrml
