#include "json_writer.h"

#include "fdp/json_text.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace fdp::cli {

void JsonWriter::separate()
{
    if (m_afterKey) {
        m_afterKey = false;
        return;
    }
    if (!m_first)
        m_out << ',';
    m_first = false;
}

void JsonWriter::beginObject()
{
    separate();
    m_out << '{';
    m_first = true;
}

void JsonWriter::endObject()
{
    m_out << '}';
    m_first = false;
}

void JsonWriter::beginArray()
{
    separate();
    m_out << '[';
    m_first = true;
}

void JsonWriter::endArray()
{
    m_out << ']';
    m_first = false;
}

void JsonWriter::key(std::string_view name)
{
    separate();
    m_out << '"' << jsonEscape(name) << "\":";
    m_afterKey = true;
}

void JsonWriter::value(std::string_view s)
{
    separate();
    m_out << '"' << jsonEscape(s) << '"';
}

void JsonWriter::value(double d)
{
    separate();
    if (!std::isfinite(d)) {
        m_out << "null";
        return;
    }
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, d);
    m_out.write(buf, r.ptr - buf);
}

void JsonWriter::value(long long n)
{
    separate();
    m_out << n;
}

void JsonWriter::value(bool b)
{
    separate();
    m_out << (b ? "true" : "false");
}

void JsonWriter::null()
{
    separate();
    m_out << "null";
}

}  // namespace fdp::cli
