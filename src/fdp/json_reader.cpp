#include "fdp/json_reader.h"

#include <cctype>
#include <iterator>
#include <vector>

namespace fdp {

namespace {

using nlohmann::json;

constexpr std::size_t kMaxDepth = 64;

// Walks the text for nlohmann's lexer and counts what it has taken, so that the SAX handler below knows how far the
// lexer has read when an event arrives (nlohmann reports a position only with errors).
class CountingIterator {
public:
    using iterator_category = std::input_iterator_tag;
    using value_type = char;
    using difference_type = std::ptrdiff_t;
    using pointer = const char*;
    using reference = const char&;

    CountingIterator(const char* at, std::size_t* taken) : m_at(at), m_taken(taken) {}

    reference operator*() const { return *m_at; }
    CountingIterator& operator++()
    {
        ++m_at;
        ++*m_taken;
        return *this;
    }
    CountingIterator operator++(int)
    {
        CountingIterator before = *this;
        ++*this;
        return before;
    }
    bool operator==(const CountingIterator& other) const { return m_at == other.m_at; }
    bool operator!=(const CountingIterator& other) const { return m_at != other.m_at; }

private:
    const char* m_at;
    std::size_t* m_taken;
};

bool isDigit(char c) { return c >= '0' && c <= '9'; }

// Where the number nlohmann accepted at `start` ends (its lexer reads one character past a number).
std::size_t numberEnd(std::string_view text, std::size_t at)
{
    const auto digits = [&] {
        while (at < text.size() && isDigit(text[at]))
            ++at;
    };
    if (at < text.size() && text[at] == '-')
        ++at;
    if (at < text.size() && text[at] == '0')
        ++at;
    else
        digits();
    if (at + 1 < text.size() && text[at] == '.' && isDigit(text[at + 1])) {
        ++at;
        digits();
    }
    if (at < text.size() && (text[at] == 'e' || text[at] == 'E')) {
        ++at;
        if (at < text.size() && (text[at] == '+' || text[at] == '-'))
            ++at;
        digits();
    }
    return at;
}

// The "while parsing <context> - " part of nlohmann's syntax error: "value", "object key", "object separator",
// "object" or "array"; "value" when there is none (a number too large).
std::string parsingContext(const std::string& what)
{
    const std::size_t from = what.find("while parsing ");
    if (from == std::string::npos)
        return "value";
    const std::size_t begin = from + 14, end = what.find(" - ", begin);
    return what.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
}

// Builds the document from nlohmann's SAX events, noting where each value starts, and turns nlohmann's syntax
// errors into JsonSyntaxError at the character the message is about.
class LocatingBuilder {
public:
    LocatingBuilder(std::string_view text, const std::size_t& taken, JsonDocument& document)
        : m_text(text), m_taken(taken), m_document(document)
    {}

    bool null() { return addValue(nullptr, valueStart(), m_taken); }
    bool boolean(bool b) { return addValue(b, valueStart(), m_taken); }
    bool number_integer(json::number_integer_t n) { return addNumber(n); }
    bool number_unsigned(json::number_unsigned_t n) { return addNumber(n); }
    bool number_float(json::number_float_t d, const std::string&) { return addNumber(d); }
    bool string(std::string& s) { return addValue(std::move(s), valueStart(), m_taken); }
    bool binary(json::binary_t&) { return false; }  // only the binary formats have these
    bool start_object(std::size_t) { return open(json::object()); }
    bool start_array(std::size_t) { return open(json::array()); }
    bool end_object() { return close(); }
    bool end_array() { return close(); }
    bool key(std::string& name)
    {
        Frame& frame = m_frames.back();
        frame.keyIgnored = !frame.value || frame.value->contains(name);
        frame.key = std::move(name);
        moveOn(Event::Key, m_taken);
        return true;
    }
    bool parse_error(std::size_t position, const std::string&, const json::exception& e)
    {
        m_error = translate(position, e.what());
        return false;
    }

    const std::optional<JsonSyntaxError>& error() const { return m_error; }
    // Where the text goes on after the last value nlohmann read (it stops at a NUL byte as at the end).
    std::size_t afterLastValue() const { return skipSpace(m_lastEnd); }

private:
    enum class Event { None, Opened, Key, Value };
    struct Frame {
        json* value = nullptr;  // null inside a repeated member, whose content is dropped
        std::string pointer;
        std::string key;
        bool keyIgnored = false;
    };
    struct Slot {
        json* value = nullptr;
        std::string pointer;
    };

    std::size_t skipSpace(std::size_t at) const
    {
        while (at < m_text.size() &&
               (m_text[at] == ' ' || m_text[at] == '\t' || m_text[at] == '\n' || m_text[at] == '\r'))
            ++at;
        return at;
    }
    // Where the token after the last event starts; `separated` when a ',' or ':' came between them.
    std::size_t tokenStart(bool separated) const
    {
        const std::size_t at = skipSpace(m_lastEnd);
        if (separated && at < m_text.size() && (m_text[at] == ',' || m_text[at] == ':'))
            return skipSpace(at + 1);
        return at;
    }
    std::size_t valueStart() const { return tokenStart(m_last == Event::Key || m_last == Event::Value); }
    void moveOn(Event event, std::size_t end)
    {
        m_last = event;
        m_lastEnd = end;
    }

    // A number runs on into a sign, point, exponent or digit ("1-2", "0.5.", "01"): one bad value, as the reader
    // has always said, rather than a good number and then something unexpected.
    bool addNumber(json number)
    {
        const std::size_t start = valueStart(), end = numberEnd(m_text, start);
        if (end < m_text.size() && std::string_view("+-.eE0123456789").find(m_text[end]) != std::string_view::npos) {
            m_error = JsonSyntaxError{start, "expected a value"};
            return false;
        }
        return addValue(std::move(number), start, end);
    }
    bool addValue(json value, std::size_t start, std::size_t end)
    {
        if (!place(std::move(value), start))
            return false;
        moveOn(Event::Value, end);
        return true;
    }
    bool open(json container)
    {
        const std::size_t start = valueStart();
        std::optional<Slot> slot = place(std::move(container), start);
        if (!slot)
            return false;
        m_frames.push_back({slot->value, std::move(slot->pointer), {}, false});
        moveOn(Event::Opened, m_taken);
        return true;
    }
    bool close()
    {
        m_frames.pop_back();
        moveOn(Event::Value, m_taken);
        return true;
    }

    // Stores a value where the open containers say; nullopt (after setting the error) when nested too deeply.
    std::optional<Slot> place(json value, std::size_t start)
    {
        if (m_frames.size() > kMaxDepth) {
            m_error = JsonSyntaxError{start, "nested too deeply"};
            return std::nullopt;
        }
        Slot slot;
        if (m_frames.empty()) {
            m_document.root = std::move(value);
            slot.value = &m_document.root;
        } else if (Frame& frame = m_frames.back(); frame.value && frame.value->is_array()) {
            frame.value->push_back(std::move(value));
            slot = {&frame.value->back(), itemPointer(frame.pointer, frame.value->size() - 1)};
        } else if (frame.value && !frame.keyIgnored) {
            json& member = (*frame.value)[frame.key];
            member = std::move(value);
            slot = {&member, memberPointer(frame.pointer, frame.key)};
        } else {
            return slot;  // inside a repeated member: dropped
        }
        m_document.offsets[slot.pointer] = start;
        return slot;
    }

    JsonSyntaxError translate(std::size_t position, const std::string& what) const;
    JsonSyntaxError stringError(std::size_t position, const std::string& what) const;

    std::string_view m_text;
    const std::size_t& m_taken;
    JsonDocument& m_document;
    std::vector<Frame> m_frames;
    Event m_last = Event::None;
    std::size_t m_lastEnd = 0;
    std::optional<JsonSyntaxError> m_error;
};

JsonSyntaxError LocatingBuilder::translate(std::size_t position, const std::string& what) const
{
    if (what.find("; expected end of input") != std::string::npos)
        return {afterLastValue(), "unexpected text after the JSON value"};
    const std::string context = parsingContext(what);
    if (context == "object separator")
        return {tokenStart(false), "expected ':' after the member name"};
    if (context == "object")
        return {tokenStart(false), "expected ',' or '}' in an object"};
    if (context == "array")
        return {tokenStart(false), "expected ',' or ']' in an array"};
    if (what.find("invalid string: ") != std::string::npos)
        return stringError(position, what);
    if (context == "object key")
        return {tokenStart(m_last == Event::Value), "expected a member name in quotes"};
    const std::size_t start = valueStart();
    if (start >= m_text.size())
        return {start, "expected a value, found the end of the file"};
    return {start, "expected a value"};  // a bad literal or number, or a token that cannot start a value
}

// `position` is how many characters nlohmann's lexer had read, the one it stopped at included.
JsonSyntaxError LocatingBuilder::stringError(std::size_t position, const std::string& what) const
{
    const std::size_t at = position > 0 ? position - 1 : 0;
    if (what.find("missing closing quote") != std::string::npos || at >= m_text.size())
        return {m_text.size(), "unterminated string"};
    if (what.find("control character") != std::string::npos)
        return {at, "control character in a string"};
    if (what.find("after backslash") != std::string::npos)
        return {at, "bad escape in a string"};
    if (what.find("UTF-8") != std::string::npos)
        return {at, "a string that is not UTF-8"};
    const std::size_t escape = m_text.rfind("\\u", at);  // "\u" without four hex digits, or a lone surrogate
    return {escape == std::string_view::npos ? at : escape + 1, "bad \\u escape"};
}

}  // namespace

std::size_t JsonDocument::offsetOf(const std::string& pointer) const
{
    const auto found = offsets.find(pointer);
    return found == offsets.end() ? 0 : found->second;
}

std::string memberPointer(const std::string& parent, std::string_view name)
{
    std::string pointer = parent + '/';
    for (const char c : name)
        pointer += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
    return pointer;
}

std::string itemPointer(const std::string& parent, std::size_t index) { return parent + '/' + std::to_string(index); }

JsonReadResult readJson(std::string_view text)
{
    JsonReadResult result;
    if (text.starts_with('\xEF'))  // nlohmann would skip a byte-order mark; the format has never allowed one
        return {std::nullopt, {0, "expected a value"}};
    JsonDocument document;
    std::size_t taken = 0;
    LocatingBuilder builder(text, taken, document);
    const bool parsed = json::sax_parse(CountingIterator(text.data(), &taken),
                                        CountingIterator(text.data() + text.size(), &taken), &builder);
    if (!parsed) {
        result.error = builder.error().value_or(JsonSyntaxError{0, "expected a value"});
        return result;
    }
    if (const std::size_t after = builder.afterLastValue(); after < text.size()) {
        result.error = {after, "unexpected text after the JSON value"};
        return result;
    }
    result.document = std::move(document);
    return result;
}

}  // namespace fdp
