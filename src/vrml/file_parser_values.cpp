#include "file_parser.h"

#include <algorithm>

namespace fdp::vrml::parsing {

namespace {

std::string describeType(FieldType type)
{
    const int n = floatsPerElement(type);
    std::string name(fieldTypeName(type));
    if (n > 1)
        return name + " (" + std::to_string(n) + " numbers)";
    return name;
}

}  // namespace

bool FileParser::parseValue(Scope& scope, FieldType type, FieldValue& v, const std::string& name, int depth)
{
    v.type = type;
    const bool multiple = isMultiple(type);
    if (multiple && m_lex.accept('[')) {
        if (!parseElements(scope, type, v, name, depth, true))
            return false;
        return true;
    }
    return parseElements(scope, type, v, name, depth, false);
}

template <typename T>
void FileParser::adopt(std::vector<T>& scratch, std::vector<T>& target)
{
    if (scratch.size() * sizeof(T) >= (std::size_t(1) << 20) && scratch.size() >= scratch.capacity() / 2) {
        target.swap(scratch);
        scratch.clear();
    } else {
        target.assign(scratch.begin(), scratch.end());
    }
}

bool FileParser::failValue(FieldType type, const std::string& name)
{
    return expected(describeType(type) + " for " + quoted(name));
}

bool FileParser::parseElements(Scope& scope, FieldType type, FieldValue& v, const std::string& name, int depth,
                               bool bracketed)
{
    const int perElement = floatsPerElement(type);
    if (perElement > 0 && bracketed)
        return parseFloatArray(type, v, name);
    if (perElement > 0)
        return parseFloatTuple(type, perElement, v, name);
    if ((type == FieldType::MFInt32) && bracketed)
        return parseIntArray(v, name);
    switch (type) {
        case FieldType::SFInt32:
        case FieldType::MFInt32: return parseIntElement(v, name, bracketed);
        case FieldType::SFTime:
        case FieldType::MFTime: return parseTimes(v, name, bracketed);
        case FieldType::SFBool:
            if (!m_lex.readBool(v.boolean))
                return expected("TRUE or FALSE for " + quoted(name));
            return true;
        case FieldType::SFString:
        case FieldType::MFString: return parseStrings(v, name, bracketed);
        case FieldType::SFImage: return parseImage(v, name);
        case FieldType::SFNode:
            if (m_lex.acceptKeyword("NULL"))
                return true;
            [[fallthrough]];
        case FieldType::MFNode: return parseNodes(scope, v, name, depth, bracketed);
        default: return failValue(type, name);
    }
}

bool FileParser::parseFloatArray(FieldType type, FieldValue& v, const std::string& name)
{
    const int perElement = floatsPerElement(type);
    std::vector<float>& out = m_floatScratch;
    out.clear();
    if (!m_lex.readFloats(out))
        return expected(describeType(type) + " or ']' for " + quoted(name));
    if (out.size() % std::size_t(perElement) != 0)
        return failValue(type, name);
    if (!m_lex.accept(']'))
        return expected(describeType(type) + " or ']' for " + quoted(name));
    adopt(out, v.floats);
    return true;
}

bool FileParser::parseFloatTuple(FieldType type, int perElement, FieldValue& v, const std::string& name)
{
    v.floats.resize(std::size_t(perElement));
    for (int i = 0; i < perElement; ++i)
        if (!m_lex.readFloat(v.floats[std::size_t(i)]))
            return failValue(type, name);
    return true;
}

bool FileParser::parseIntArray(FieldValue& v, const std::string& name)
{
    std::vector<std::int32_t>& out = m_intScratch;
    out.clear();
    if (!m_lex.readInts(out) || !m_lex.accept(']'))
        return expected("an integer or ']' for " + quoted(name));
    adopt(out, v.ints);
    return true;
}

bool FileParser::parseIntElement(FieldValue& v, const std::string& name, bool bracketed)
{
    std::vector<std::int32_t>& out = m_intScratch;
    out.clear();
    for (;;) {
        if (bracketed && m_lex.accept(']'))
            break;
        std::int32_t x;
        if (!m_lex.readInt(x))
            return expected(std::string(bracketed ? "an integer or ']'" : "an integer") + " for " + quoted(name));
        out.push_back(x);
        if (!bracketed)
            break;
    }
    v.ints.assign(out.begin(), out.end());
    return true;
}

bool FileParser::parseTimes(FieldValue& v, const std::string& name, bool bracketed)
{
    for (;;) {
        if (bracketed && m_lex.accept(']'))
            return true;
        double t;
        if (!m_lex.readDouble(t))
            return expected(std::string(bracketed ? "a time or ']'" : "a time") + " for " + quoted(name));
        v.times.push_back(t);
        if (!bracketed)
            return true;
    }
}

bool FileParser::parseStrings(FieldValue& v, const std::string& name, bool bracketed)
{
    for (;;) {
        if (bracketed && m_lex.accept(']'))
            return true;
        std::string s;
        if (!m_lex.readString(s))
            return expected(std::string(bracketed ? "a string or ']'" : "a string") + " for " + quoted(name));
        v.strings.push_back(std::move(s));
        if (!bracketed)
            return true;
    }
}

bool FileParser::parseNodes(Scope& scope, FieldValue& v, const std::string& name, int depth, bool bracketed)
{
    for (;;) {
        if (bracketed && m_lex.accept(']'))
            return true;
        if (m_lex.peek() != Lexer::Token::Identifier)
            return expected(std::string(bracketed ? "a node or ']'" : "a node") + " for " + quoted(name));
        if (bracketed && m_lex.acceptKeyword("NULL"))
            continue;
        NodePtr child;
        if (!parseNodeStatement(scope, child, depth + 1))
            return false;
        if (child)
            v.nodes.push_back(std::move(child));
        if (!bracketed)
            return true;
    }
}

bool FileParser::parseImage(FieldValue& v, const std::string& name)
{
    std::int32_t width, height, components;
    const SourcePos pos = m_lex.pos();
    if (!m_lex.readInt(width) || !m_lex.readInt(height) || !m_lex.readInt(components))
        return expected("the width, height and components of the SFImage " + quoted(name));
    if (width < 0 || height < 0 || components < 0 || components > 4)
        return error(pos, "SFImage " + quoted(name) + " has an invalid size " + std::to_string(width) + " x " +
                              std::to_string(height) + " x " + std::to_string(components));
    const std::int64_t pixels = std::int64_t(width) * height;
    if (pixels > (std::int64_t(1) << 24))
        return error(pos, "SFImage " + quoted(name) + " (" + std::to_string(width) + " x " + std::to_string(height) +
                              " pixels) is larger than 16 megapixels; the file is refused");
    v.ints = {width, height, components};
    v.ints.reserve(std::size_t(std::min<std::int64_t>(pixels, 1 << 20)) + 3);  // the pixels may not be there
    for (std::int64_t i = 0; i < pixels; ++i) {
        std::int32_t p;
        if (!m_lex.readInt(p))
            return expected("pixel " + std::to_string(i + 1) + " of " + std::to_string(pixels) + " of " + quoted(name));
        v.ints.push_back(p);
    }
    return true;
}

}  // namespace fdp::vrml::parsing
