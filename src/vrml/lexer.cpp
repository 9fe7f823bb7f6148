#include "lexer.h"

#include "digits.h"
#include "page_warmer.h"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <type_traits>

namespace fdp::vrml {

namespace {

constexpr std::size_t kMaxToken = 4096;

// Character classes of annex A: IdFirstChar and IdRestChar.
// And, for runs of numbers: what separates them (blanks and commas, line ends), and what may not follow one.
enum Separator : std::uint8_t { kNotSeparator, kBlank, kLineEnd };
struct CharTable {
    bool idFirst[256];
    bool idRest[256];
    bool number[256];
    bool gluedToNumber[256];  // number or idRest: "12a", "1.5.3"
    Separator separator[256];
    constexpr CharTable() : idFirst(), idRest(), number(), gluedToNumber(), separator()
    {
        for (int c = 0; c < 256; ++c) {
            const bool excluded = c <= 0x20 || c == '"' || c == '#' || c == '\'' || c == ',' || c == '.' || c == '[' ||
                                  c == '\\' || c == ']' || c == '{' || c == '}' || c == 0x7f;
            idRest[c] = !excluded;
            idFirst[c] = !excluded && !(c >= '0' && c <= '9') && c != '+' && c != '-';
            number[c] = (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.' || c == 'e' || c == 'E' ||
                        c == 'x' || c == 'X' || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
            gluedToNumber[c] = number[c] || idRest[c];
            separator[c] = c == ' ' || c == '\t' || c == ',' ? kBlank : c == '\n' || c == '\r' ? kLineEnd : kNotSeparator;
        }
    }
};
constexpr CharTable kChars;

inline bool isDigit(char c) { return c >= '0' && c <= '9'; }

constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// The digits of a decimal as they are read: at most 19 significant ones in `value` (exact in 64 bits), the power
// of ten that goes with them, and whether a non-zero digit had to be dropped.
struct Mantissa {
    std::uint64_t value = 0;
    int significant = 0;
    int exponent = 0;
    bool any = false;
    bool lost = false;
};

// The digits from `s` into `m`, eight at a time while the mantissa has room for them, one at a time after
// that; `Fraction`: after the point. Returns where the digits end. (Inlined, so `m` stays in registers.)
template <bool Fraction>
[[gnu::always_inline]] inline const char* readDigits(const char* s, const char* end, Mantissa& m)
{
    for (;;) {
        if (end - s >= 8 && m.significant <= 11) {
            std::uint64_t v;
            const int n = digits::leadingDigits8(s, v);
            if (n == 0)
                return s;
            m.any = true;
            m.value = m.value * digits::kPow10[n] + v;
            if (m.value)
                m.significant += n;  // leading zeros of the chunk may count: a bound, never too few
            if (Fraction)
                m.exponent -= n;
            s += n;
            if (n < 8)
                return s;
            continue;
        }
        if (s == end || !isDigit(*s))
            return s;
        m.any = true;
        if (m.significant < 19) {
            m.value = m.value * 10 + unsigned(*s - '0');
            if (m.value)
                ++m.significant;
            if (Fraction)
                --m.exponent;
        } else {
            if (!Fraction)
                ++m.exponent;
            m.lost |= *s != '0';
        }
        ++s;
    }
}

// Converts the number at `s` (sign, digits, point, exponent) and returns where it ends, or null when no
// number starts there. The decimals exporters write ("-0.123456", "6.13594e-005") have at most 19
// significant digits and a small exponent: then mantissa and power of ten are exact doubles and one
// multiplication or division rounds correctly. Anything else goes to from_chars.
template <typename T>
[[gnu::always_inline]] inline const char* scanNumber(const char* s, const char* end, T& out)
{
    const char* const start = s;
    bool negative = false;
    if (s < end && (*s == '+' || *s == '-')) {
        negative = *s == '-';
        ++s;
    }
    Mantissa m;
    s = readDigits<false>(s, end, m);
    if (s < end && *s == '.')
        s = readDigits<true>(s + 1, end, m);
    std::uint64_t mantissa = m.value;
    int exponent = m.exponent;
    const bool anyDigit = m.any, lost = m.lost;
    if (!anyDigit)
        return nullptr;
    if (s < end && (*s == 'e' || *s == 'E')) {
        ++s;
        bool negativeExp = false;
        if (s < end && (*s == '+' || *s == '-')) {
            negativeExp = *s == '-';
            ++s;
        }
        if (s == end || !isDigit(*s))
            return nullptr;
        int e = 0;
        for (; s < end && isDigit(*s); ++s)
            if (e < 100000)
                e = e * 10 + (*s - '0');
        exponent += negativeExp ? -e : e;
    }
    if (mantissa == 0) {
        out = negative ? T(-0.0) : T(0.0);
        return s;
    }
    if (!lost && mantissa < (std::uint64_t(1) << 53) && exponent >= -22 && exponent <= 22) {
        double value = double(mantissa);
        value = exponent < 0 ? value / kPow10[-exponent] : value * kPow10[exponent];
        out = T(negative ? -value : value);
        return s;
    }
    const char* digits = start + ((*start == '+' || *start == '-') ? 1 : 0);
    T value{};
    const auto result = std::from_chars(digits, s, value);
    if (result.ptr != s && result.ec != std::errc::result_out_of_range)
        return nullptr;
    if (result.ec == std::errc::result_out_of_range)
        value = exponent > 0 ? std::numeric_limits<T>::infinity() : T(0);
    out = negative ? -value : value;
    return s;
}

// The decimal digits from `s`, at most `limit` of them (eight read at once where eight bytes remain): returns
// where they end, their value in `v`.
[[gnu::always_inline]] inline const char* scanDigits(const char* s, const char* end, std::uint64_t& v,
                                                    std::ptrdiff_t limit)
{
    const char* q = s;
    v = 0;
    if (end - s >= 8) {
        const int n = digits::leadingDigits8(s, v);
        q += n;
        if (n < 8)
            return q;
    }
    while (q < end && isDigit(*q) && q - s < limit)
        v = v * 10 + unsigned(*q++ - '0');
    return q;
}

// A decimal int32 without its sign, from `s`: where its digits end, or null when there are none or it is out
// of range (the caller's careful path then says why).
[[gnu::always_inline]] inline const char* scanInt(const char* s, const char* end, bool negative, std::int32_t& out)
{
    std::uint64_t v;
    const char* q = scanDigits(s, end, v, 11);
    if (q == s || q - s >= 11 || v > (negative ? 2147483648ULL : 2147483647ULL))
        return nullptr;
    out = negative ? std::int32_t(-std::int64_t(v)) : std::int32_t(v);
    return q;
}

template <typename T>
bool parseNumber(const char* s, const char* end, T& out)
{
    return scanNumber(s, end, out) == end;
}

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

namespace {

// One helper thread that parses the second half of a window while the lexer's thread parses the first.
class HalfWorker {
public:
    HalfWorker() : m_thread([this] { loop(); }) {}
    ~HalfWorker()
    {
        {
            std::lock_guard<std::mutex> lock(m_mutex);
            m_quit = true;
        }
        m_wake.notify_one();
        m_thread.join();
    }
    // Runs `job`, which wait() waits for, then `after`, which it does not: the next job starts once it is done.
    void start(std::function<void()> job, std::function<void()> after = {})
    {
        {
            std::lock_guard<std::mutex> lock(m_mutex);
            m_job = std::move(job);
            m_after = std::move(after);
            m_done = false;
        }
        m_wake.notify_one();
    }
    void wait()
    {
        std::unique_lock<std::mutex> lock(m_mutex);
        m_finished.wait(lock, [this] { return m_done; });
    }

private:
    void loop()
    {
        std::unique_lock<std::mutex> lock(m_mutex);
        for (;;) {
            m_wake.wait(lock, [this] { return m_quit || m_job; });
            if (m_quit)
                return;
            std::function<void()> job = std::move(m_job);
            std::function<void()> after = std::move(m_after);
            m_job = nullptr;
            m_after = nullptr;
            lock.unlock();
            job();
            lock.lock();
            m_done = true;
            m_finished.notify_one();
            if (after) {
                lock.unlock();
                after();
                lock.lock();
            }
        }
    }

    std::mutex m_mutex;
    std::condition_variable m_wake;
    std::condition_variable m_finished;
    std::function<void()> m_job;
    std::function<void()> m_after;
    bool m_done = true;
    bool m_quit = false;
    std::thread m_thread;
};

// Past the spaces at `p`, eight at a time.
inline const char* skipSpaces(const char* p, const char* end)
{
    while (end - p >= 8) {
        std::uint64_t word;
        std::memcpy(&word, p, 8);
        if constexpr (std::endian::native == std::endian::big)
            word = __builtin_bswap64(word);
        const std::uint64_t x = word ^ 0x2020202020202020ULL;  // zero bytes where the spaces are
        // The top bit of each byte that is not zero (no carry leaves a byte: at most 0x7F + 0x7F).
        const std::uint64_t notSpace = (((x & 0x7F7F7F7F7F7F7F7FULL) + 0x7F7F7F7F7F7F7F7FULL) | x) & 0x8080808080808080ULL;
        if (notSpace)
            return p + (std::countr_zero(notSpace) >> 3);
        p += 8;
    }
    while (p < end && *p == ' ')
        ++p;
    return p;
}

// How many bytes after `p` the common numbers below may read: a sign, eight bytes of digits, a point, eight more.
constexpr std::ptrdiff_t kCommonNumberReach = 18;

// The number exporters write almost always, at `p`: an optional '-', one to seven digits and, for a float,
// optionally a point and up to seven more, then a separator. Converted exactly as scanInt and scanNumber convert
// it (the same digits, the same one division), in fewer steps. Returns where it ends, or null for anything else
// (a '+', eight digits or more, an exponent, no digit before the point), which the caller reads the general way.
// `p` must have kCommonNumberReach readable bytes.
template <typename T>
[[gnu::always_inline]] inline const char* scanCommonNumber(const char* p, T& out)
{
    const bool negative = *p == '-';
    const char* s = p + negative;
    std::uint64_t whole;
    const int n = digits::leadingDigits8(s, whole);
    if (n == 0 || n == 8)
        return nullptr;
    s += n;
    if constexpr (std::is_same_v<T, std::int32_t>) {
        if (kChars.separator[static_cast<unsigned char>(*s)] == kNotSeparator)
            return nullptr;
        out = negative ? std::int32_t(-std::int64_t(whole)) : std::int32_t(whole);  // fewer than 8 digits: in range
        return s;
    } else {
        std::uint64_t mantissa = whole;
        int decimals = 0;
        if (*s == '.') {
            std::uint64_t fraction;
            decimals = digits::leadingDigits8(s + 1, fraction);
            if (decimals == 8)
                return nullptr;
            mantissa = mantissa * digits::kPow10[decimals] + fraction;
            s += 1 + decimals;
        }
        if (kChars.separator[static_cast<unsigned char>(*s)] == kNotSeparator)
            return nullptr;
        const double value = double(mantissa) / kPow10[decimals];  // both exact: one correctly rounded division
        out = T(negative ? -value : value);
        return s;
    }
}

// Numbers and separators only, from `p` to `end` (which the caller cut at white space). Returns false at
// anything else: the caller then reads the run again the careful way, which reports the exact problem.
template <typename T>
bool parseRun(const char* p, const char* end, std::vector<T>& out, std::uint64_t& lines, const char*& lineStart)
{
    while (p < end) {
        if (end - p >= kCommonNumberReach && (isDigit(*p) || *p == '-')) {
            T value;
            if (const char* after = scanCommonNumber(p, value)) {
                out.push_back(value);
                // The usual separators at once: ", ", or ",\n" or "\n" and the next line's indentation.
                const bool comma = after[0] == ',';
                if (after[comma] == '\n') {
                    p = lineStart = after + comma + 1;
                    ++lines;
                    p = skipSpaces(p, end);
                } else {
                    p = after + (comma && after[1] == ' ') * 2;
                }
                continue;
            }
        }
        const char c = *p;
        const Separator separator = kChars.separator[static_cast<unsigned char>(c)];
        if (separator == kBlank) {
            ++p;
            continue;
        }
        if (separator == kLineEnd) {
            ++p;
            if (c == '\r' && p < end && *p == '\n')
                ++p;
            ++lines;
            lineStart = p;
            p = skipSpaces(p, end);  // the indentation of the next line
            continue;
        }
        T value;
        const char* after;
        if constexpr (std::is_same_v<T, std::int32_t>) {
            after = scanInt(p + (c == '-' || c == '+'), end, c == '-', value);
            if (!after)
                return false;
        } else {
            after = scanNumber(p, end, value);
            if (!after)
                return false;
        }
        if (after < end && kChars.gluedToNumber[static_cast<unsigned char>(*after)])
            return false;
        out.push_back(value);
        p = after;
    }
    return true;
}

}  // namespace

// The next, larger block for the array being read: allocated once the array fills half of its own, and faulted in
// by the helper a slice per window, so that growing is a copy into ready pages instead of this thread waiting
// for the kernel to clear them.
template <typename T>
struct SpareBlock {
    std::vector<T> block;
    std::size_t warmed = 0;  // elements from the start whose pages the helper has faulted in
};

struct Lexer::Bulk {
    HalfWorker worker;
    std::vector<float> floats;
    std::vector<std::int32_t> ints;
    SpareBlock<float> spareFloats;
    SpareBlock<std::int32_t> spareInts;
};

Lexer::~Lexer() = default;

// The numbers of a large array, one window at a time, on two cores: the window up to ']' (or up to its last
// white space) is cut at a line end near its middle and each half is converted on its own thread. Returns
// false, having consumed nothing, when the window is small or holds anything but numbers.
template <typename T>
bool Lexer::readNumbersInBulk(std::vector<T>& out)
{
    // Below this many bytes, handing half to the helper costs more than it saves.
    constexpr std::size_t kMinBulk = 64 * 1024;
    // After a run that failed, the careful path reads up to its end before bulk is tried again.
    if (m_input.baseOffset() + std::uint64_t(m_p - m_input.begin()) < m_bulkRetryAt)
        return false;
    // Slide the window on rather than read the tail of this one number by number.
    if (std::size_t(m_input.end() - m_p) < Input::kChunk && !m_input.atEof())
        ensure(Input::kChunk);
    const char* const begin = m_p;
    const char* const windowEnd = m_input.end();
    if (std::size_t(windowEnd - begin) < kMinBulk)
        return false;
    // Whatever makes this stretch unfit for bulk holds up to `until`: do not look again before it. (Up to the
    // end of the array, not of the window: the next array in the window may well be fit.)
    const auto notBefore = [&](const char* until) {
        m_bulkRetryAt = m_input.baseOffset() + std::uint64_t(until - m_input.begin());
        return false;
    };
    const std::size_t span = std::size_t(windowEnd - begin);
    const char* stop = static_cast<const char*>(std::memchr(begin, ']', span));
    if (std::memchr(begin, '#', std::size_t((stop ? stop : windowEnd) - begin)))
        return notBefore(stop ? stop : windowEnd);  // comments inside the array: the careful path
    if (!stop) {
        if (m_input.atEof())
            return notBefore(windowEnd);
        stop = windowEnd;
        while (stop > begin && stop[-1] != '\n')
            --stop;  // a number may continue in the next window: stop at the last line end
        if (std::size_t(stop - begin) < kMinBulk)
            return notBefore(windowEnd);  // long lines: this window is read the careful way
    }
    if (std::size_t(stop - begin) < kMinBulk)
        return notBefore(stop);  // the array ends soon: read its tail the careful way, then look again
    const char* middle = begin + (stop - begin) / 2;
    while (middle < stop && *middle != '\n')
        ++middle;
    if (middle == stop)
        return notBefore(stop);
    ++middle;
    if (!m_bulk)
        m_bulk = std::make_unique<Bulk>();
    std::vector<T>& second = [this]() -> std::vector<T>& {
        if constexpr (std::is_same_v<T, float>)
            return m_bulk->floats;
        else
            return m_bulk->ints;
    }();
    SpareBlock<T>& spare = [this]() -> SpareBlock<T>& {
        if constexpr (std::is_same_v<T, float>)
            return m_bulk->spareFloats;
        else
            return m_bulk->spareInts;
    }();
    second.clear();
    std::uint64_t secondLines = 0;
    const char* secondLineStart = nullptr;
    bool secondOk = false;
    const std::size_t before = out.size();
    // Grow geometrically: reserving just this window's share each time would copy the whole array each time.
    const std::size_t share = std::size_t(stop - begin) / 6;
    const std::size_t needed = before + share;
    if (out.capacity() < needed) {
        if (spare.block.capacity() >= needed) {
            spare.block.assign(out.begin(), out.end());
            out.swap(spare.block);
            std::vector<T>().swap(spare.block);
        } else {
            out.reserve(std::max(needed, 2 * out.capacity()));
        }
        spare.warmed = 0;
    }
    if (2 * out.size() >= out.capacity() && spare.block.capacity() < 2 * out.capacity()) {
        std::vector<T>().swap(spare.block);
        spare.block.reserve(2 * out.capacity());
        spare.warmed = 0;
    }
    // Having converted its half, the helper faults in the pages the next window will fill, which this thread
    // would otherwise wait for (it also copies the helper's numbers in), and a slice of the spare block.
    const std::size_t warmEnd = std::min(out.capacity(), needed + 2 * share);
    const T* const warmFrom = out.data() + needed;
    const std::size_t warmBytes = warmEnd > needed ? (warmEnd - needed) * sizeof(T) : 0;
    const std::size_t spareEnd =
        std::min(std::min(spare.block.capacity(), out.capacity() + 2 * share), spare.warmed + 4 * share);
    const T* const spareFrom = spare.block.data() + spare.warmed;
    const std::size_t spareBytes = spareEnd > spare.warmed ? (spareEnd - spare.warmed) * sizeof(T) : 0;
    spare.warmed = std::max(spare.warmed, spareEnd);
    // The faulting in is not waited for; should the memory be reallocated or freed meanwhile, it only costs time.
    m_bulk->worker.start([&] { secondOk = parseRun(middle, stop, second, secondLines, secondLineStart); },
                         [warmFrom, warmBytes, spareFrom, spareBytes] {
                             prefaultForWriting(warmFrom, warmBytes);
                             prefaultForWriting(spareFrom, spareBytes);
                         });
    std::uint64_t firstLines = 0;
    const char* firstLineStart = nullptr;
    const bool firstOk = parseRun(begin, middle, out, firstLines, firstLineStart);
    m_bulk->worker.wait();
    if (!firstOk || !secondOk) {
        out.resize(before);
        m_bulkRetryAt = m_input.baseOffset() + std::uint64_t(stop - m_input.begin());
        return false;
    }
    out.insert(out.end(), second.begin(), second.end());
    const char* lastLineStart = secondLineStart ? secondLineStart : firstLineStart;
    m_line += firstLines + secondLines;
    if (lastLineStart) {
        m_lineStart = m_input.baseOffset() + std::uint64_t(lastLineStart - m_input.begin());
        m_lineContinuations = 0;
    }
    m_p = stop;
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
