#pragma once

#include <ostream>
#include <string>
#include <string_view>

namespace fdp::cli {

// Minimal streaming JSON output: the caller writes the structure, this takes care of commas and escaping.
class JsonWriter {
public:
    explicit JsonWriter(std::ostream& out) : m_out(out) {}

    void beginObject();
    void endObject();
    void beginArray();
    void endArray();
    void key(std::string_view name);
    void value(std::string_view s);
    void value(const char* s) { value(std::string_view(s)); }
    void value(double d);
    void value(long long n);
    void value(int n) { value(static_cast<long long>(n)); }
    void value(std::size_t n) { value(static_cast<long long>(n)); }
    void value(bool b);
    void null();

private:
    void separate();

    std::ostream& m_out;
    bool m_first = true;
    bool m_afterKey = false;
};

}  // namespace fdp::cli
