#include "parser.h"

#include "lexer.h"
#include "proto_expansion.h"
#include "value_skip.h"

#include <algorithm>
#include <cstring>
#include <optional>
#include <unordered_map>
#include <unordered_set>

namespace fdp::vrml {

namespace {

// Names visible while parsing: DEF names are per file or per PROTO body; PROTO names are looked up outwards.
struct Scope {
    Scope* parent = nullptr;
    const ProtoDecl* proto = nullptr;  // set while parsing that PROTO's body (IS is allowed there)
    std::unordered_map<std::string, NodePtr> defs;
    std::unordered_map<std::string, std::shared_ptr<ProtoDecl>> protos;

    std::shared_ptr<ProtoDecl> findProto(const std::string& name) const
    {
        for (const Scope* s = this; s; s = s->parent)
            if (auto it = s->protos.find(name); it != s->protos.end())
                return it->second;
        return nullptr;
    }
};

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

std::string describeType(FieldType type)
{
    const int n = floatsPerElement(type);
    std::string name(fieldTypeName(type));
    if (n > 1)
        return name + " (" + std::to_string(n) + " numbers)";
    return name;
}

class Parser {
public:
    Parser(Input& input, const std::string& path, const ParseOptions& options, Diagnostics& diagnostics)
        : m_bomLength(prime(input)), m_lex(input, m_bomLength), m_input(input), m_path(path), m_options(options),
          m_diagnostics(diagnostics)
    {}

    bool run(ParsedFile& out)
    {
        out.path = m_path;
        if (!checkHeader())
            return false;
        Scope scope;
        if (!parseStatements(scope, out.roots, out.routes, /*insideBraces=*/false, 0)) {
            noteMetadataCount();
            return false;
        }
        for (auto& [name, proto] : scope.protos)
            out.protos.push_back(proto);
        noteMetadataCount();
        return true;
    }

private:
    // The one warning about X3D metadata learns at the end how many there were.
    void noteMetadataCount()
    {
        if (m_metadataCount > 1)
            m_diagnostics[m_metadataWarning].message +=
                " (" + std::to_string(m_metadataCount) + " in this file, the others not reported one by one)";
    }

    // ---- diagnostics -------------------------------------------------------------------------------------
    bool error(SourcePos pos, std::string message)
    {
        if (!m_failed)
            m_diagnostics.push_back({Severity::Error, m_path, pos, std::move(message)});
        m_failed = true;
        return false;
    }
    // "expected X but found Y" at the next token; a lexer problem ("invalid number") takes precedence.
    bool expected(const std::string& what)
    {
        if (!m_lex.lastProblem().empty())
            return error(m_lex.pos(), m_lex.lastProblem());
        if (!m_lex.lastFound().empty())
            return error(m_lex.pos(), "expected " + what + " but found " + m_lex.lastFound());
        return error(m_lex.pos(), "expected " + what + " but found " + m_lex.describeNext());
    }
    void warning(SourcePos pos, std::string message)
    {
        m_diagnostics.push_back({Severity::Warning, m_path, pos, std::move(message)});
    }

    // ---- header --------------------------------------------------------------------------------------------
    // Brings the first bytes into the window before the lexer starts; returns the length of a UTF-8 BOM.
    static std::size_t prime(Input& input)
    {
        if (input.end() - input.begin() < 256)
            input.refill(input.begin(), 256);
        const std::string_view head(input.begin(), std::size_t(input.end() - input.begin()));
        return head.starts_with("\xEF\xBB\xBF") ? 3 : 0;
    }

    bool checkHeader()
    {
        std::string_view head(m_input.begin(), std::size_t(m_input.end() - m_input.begin()));
        if (head.empty())
            return error({1, 1}, m_input.error().empty() ? "the file is empty: expected the header '#VRML V2.0 utf8'"
                                                         : "cannot read the file: " + m_input.error());
        const std::string_view firstLine = head.substr(0, std::min(head.find_first_of("\r\n"), std::size_t(120)));
        std::string_view line = firstLine;
        if (line.starts_with("\xEF\xBB\xBF"))
            line.remove_prefix(3);
        if (line.starts_with("#VRML V2.0")) {
            const std::string_view rest = line.substr(10);
            if (!rest.starts_with(" utf8"))
                warning({1, 12}, "the header should read '#VRML V2.0 utf8'; reading it as VRML97 anyway");
            return true;
        }
        if (line.starts_with("#VRML V1.0"))
            return error({1, 1},
                         "this is a VRML 1.0 file; fdpedit reads VRML97 ('#VRML V2.0 utf8'): export the "
                         "model again as VRML97 / VRML 2.0");
        if (line.starts_with("#X3D") || line.starts_with("<?xml") || line.starts_with("<X3D"))
            return error({1, 1},
                         "this is an X3D file; fdpedit reads VRML97 ('#VRML V2.0 utf8'): export the model "
                         "as VRML97 (.wrl)");
        std::string shown;
        for (char c : line.substr(0, 40))
            shown += (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) ? '?' : c;
        return error({1, 1}, "not a VRML97 file: the first line must be '#VRML V2.0 utf8' but it is '" + shown + "'");
    }

    // ---- statements ----------------------------------------------------------------------------------------
    // Statements up to the end of the input, or up to the closing brace of a PROTO body when insideBraces.
    bool parseStatements(Scope& scope, std::vector<NodePtr>& nodes, std::vector<Route>& routes, bool insideBraces,
                         int depth)
    {
        for (;;) {
            const Lexer::Token t = m_lex.peek();
            if (t == Lexer::Token::End) {
                if (!m_lex.inputError().empty())
                    return error(m_lex.pos(), "the file cannot be read to its end: " + m_lex.inputError());
                if (insideBraces)
                    return expected("'}' to close the PROTO body");
                return true;
            }
            if (insideBraces && t == Lexer::Token::CloseBrace)
                return true;
            if (t != Lexer::Token::Identifier)
                return expected(insideBraces ? "a node, PROTO, ROUTE or '}'" : "a node, PROTO or ROUTE");
            if (!parseStatement(scope, nodes, routes, depth))
                return false;
        }
    }

    bool parseStatement(Scope& scope, std::vector<NodePtr>& nodes, std::vector<Route>& routes, int depth)
    {
        if (m_lex.acceptKeyword("PROTO"))
            return parseProto(scope, depth);
        if (m_lex.acceptKeyword("EXTERNPROTO"))
            return parseExternProto(scope);
        if (m_lex.acceptKeyword("ROUTE"))
            return parseRoute(routes);
        NodePtr node;
        if (!parseNodeStatement(scope, node, depth))
            return false;
        if (node)
            nodes.push_back(std::move(node));
        return true;
    }

    // node.field, as ROUTE names its ends; a bare name is reported where it stands.
    bool readRouteEnd(std::string& node, std::string& field, const char* what)
    {
        const SourcePos pos = m_lex.pos();
        if (!m_lex.readIdentifier(node))
            return expected(what);
        if (!m_lex.accept('.'))
            return error(pos, std::string("expected ") + what + " but found " + quoted(node));
        if (!m_lex.readIdentifier(field))
            return expected(what);
        return true;
    }

    bool parseRoute(std::vector<Route>& routes)
    {
        Route r;
        r.pos = m_lex.pos();
        if (!readRouteEnd(r.fromNode, r.fromField, "'node.eventOut' after ROUTE"))
            return false;
        if (!m_lex.acceptKeyword("TO"))
            return expected("TO in the ROUTE");
        if (!readRouteEnd(r.toNode, r.toField, "'node.eventIn' after TO"))
            return false;
        routes.push_back(std::move(r));
        return true;
    }

    // DEF name node | USE name | node; `out` stays null for a skipped node.
    bool parseNodeStatement(Scope& scope, NodePtr& out, int depth)
    {
        if (m_lex.acceptKeyword("USE")) {
            const SourcePos pos = m_lex.pos();
            std::string name;
            if (!m_lex.readIdentifier(name))
                return expected("a name after USE");
            auto it = scope.defs.find(name);
            if (it == scope.defs.end()) {
                if (std::find(m_defining.begin(), m_defining.end(), name) != m_defining.end())
                    return error(pos, "USE " + quoted(name) + " is inside the node DEF " + name +
                                          " it names; a node cannot contain itself");
                return error(pos, "USE " + quoted(name) + " names no node defined before it with DEF");
            }
            out = it->second;
            return true;
        }
        std::string defName;
        if (m_lex.acceptKeyword("DEF")) {
            if (!m_lex.readIdentifier(defName))
                return expected("a name after DEF");
        }
        const SourcePos pos = m_lex.pos();
        std::string type;
        if (!m_lex.readIdentifier(type))
            return expected(defName.empty() ? "a node type" : "a node type after DEF " + defName);
        if (type == "NULL" || type == "TRUE" || type == "FALSE" || type == "IS" || type == "TO")
            return error(pos, "expected a node type but found " + quoted(type));
        if (!defName.empty())
            m_defining.push_back(defName);
        const bool parsed = parseNode(scope, type, pos, out, depth);
        if (!defName.empty())
            m_defining.pop_back();
        if (!parsed)
            return false;
        if (!defName.empty()) {
            if (out) {
                out->defName = defName;
                // Bound after the node is complete, so a USE inside the node cannot make a cycle.
                scope.defs[defName] = out;
            } else {
                scope.defs.erase(defName);
            }
        }
        return true;
    }

    bool parseNode(Scope& scope, const std::string& type, SourcePos pos, NodePtr& out, int depth)
    {
        if (depth >= m_options.maxNodeDepth)
            return error(pos, "nodes are nested more than " + std::to_string(m_options.maxNodeDepth) +
                                  " levels deep; the file is refused");
        if (!m_lex.accept('{'))
            return expected("'{' after the node type " + quoted(type));
        if (auto proto = scope.findProto(type))
            return parseProtoInstance(scope, *proto, pos, out, depth);
        const NodeSpec* spec = findNodeSpec(type);
        if (!spec) {
            warning(pos, "unknown node type " + quoted(type) + "; skipped");
            out = nullptr;
            return skipped(skipBalanced(m_lex, '{'));
        }
        auto node = std::make_shared<Node>();
        node->type = type;
        node->spec = spec;
        node->pos = pos;
        node->file = m_path;
        const bool script = type == "Script";
        std::vector<Route> innerRoutes;
        for (;;) {
            if (m_lex.accept('}'))
                break;
            if (m_lex.peek() != Lexer::Token::Identifier)
                return expected("a field name or '}' in " + type);
            if (m_lex.acceptKeyword("PROTO")) {
                if (!parseProto(scope, depth + 1))
                    return false;
                continue;
            }
            if (m_lex.acceptKeyword("ROUTE")) {
                if (!parseRoute(innerRoutes))
                    return false;
                continue;
            }
            if (script && isInterfaceKeyword()) {
                if (!parseScriptDeclaration(scope, *node, depth))
                    return false;
                continue;
            }
            const SourcePos fieldPos = m_lex.pos();
            std::string name;
            m_lex.readIdentifier(name);
            const FieldSpec* field = spec->find(name);
            if (!field) {
                if (!skipForeignField(scope, name, type, fieldPos))
                    return false;
                continue;
            }
            if (!parseFieldBody(scope, *node, field->name, field->type, field->kind, fieldPos, depth))
                return false;
        }
        out = std::move(node);
        return true;
    }

    // After a field name: `IS interfaceField` inside a PROTO body, or the value.
    bool parseFieldBody(Scope& scope, Node& node, std::string_view name, FieldType type, FieldKind kind, SourcePos pos,
                        int depth)
    {
        Field f;
        f.name = std::string(name);
        f.pos = pos;
        f.value.type = type;
        if (m_lex.acceptKeyword("IS")) {
            if (!scope.proto)
                return error(pos, "IS is only allowed inside a PROTO body");
            const SourcePos refPos = m_lex.pos();
            if (!m_lex.readIdentifier(f.isRef))
                return expected("an interface field name after IS");
            const InterfaceField* iface = scope.proto->find(f.isRef);
            if (!iface) {
                // white_dune's X3D emulation PROTOs do this (`ccw IS ccw` with no ccw declared); Coin reads
                // them, and leaving the field unset is what such a binding can mean.
                warning(refPos, quoted(f.name + " IS " + f.isRef) + ": PROTO " + scope.proto->name +
                                    " declares no field " + quoted(f.isRef) + ", so " + quoted(f.name) + " of " +
                                    node.type + " keeps its default");
                return true;
            }
            if (iface->type != type)
                return error(refPos, quoted(f.name) + " of " + node.type + " is " + std::string(fieldTypeName(type)) +
                                         " but " + quoted(f.isRef) + " is " + std::string(fieldTypeName(iface->type)));
            if (kind == FieldKind::EventIn || kind == FieldKind::EventOut)
                return true;  // events carry no value to expand
        } else {
            if (kind == FieldKind::EventIn || kind == FieldKind::EventOut)
                return error(pos, quoted(f.name) + " of " + node.type + " is an " +
                                      (kind == FieldKind::EventIn ? "eventIn" : "eventOut") + " and takes no value");
            if (!parseValue(scope, type, f.value, f.name, depth))
                return false;
        }
        if (Field* existing = node.find(f.name))
            *existing = std::move(f);  // the last value given wins
        else
            node.fields.push_back(std::move(f));
        return true;
    }

    bool isInterfaceKeyword()
    {
        return m_lex.acceptKeyword("field")          ? (m_pendingKind = FieldKind::Field, true)
               : m_lex.acceptKeyword("eventIn")      ? (m_pendingKind = FieldKind::EventIn, true)
               : m_lex.acceptKeyword("eventOut")     ? (m_pendingKind = FieldKind::EventOut, true)
               : m_lex.acceptKeyword("exposedField") ? (m_pendingKind = FieldKind::ExposedField, true)
                                                     : false;
    }

    bool readFieldType(FieldType& type)
    {
        const SourcePos pos = m_lex.pos();
        std::string typeName;
        if (!m_lex.readIdentifier(typeName))
            return expected("a field type (SFFloat, MFVec3f, ...)");
        if (!fieldTypeFromName(typeName, type))
            return error(pos, quoted(typeName) + " is not a VRML97 field type");
        return true;
    }

    // Script { field SFFloat x 1  eventIn SFTime t  eventOut SFBool b }
    bool parseScriptDeclaration(Scope& scope, Node& node, int depth)
    {
        const FieldKind kind = m_pendingKind;
        FieldType type;
        if (!readFieldType(type))
            return false;
        const SourcePos pos = m_lex.pos();
        std::string name;
        if (!m_lex.readIdentifier(name))
            return expected("a field name");
        if (kind == FieldKind::EventIn || kind == FieldKind::EventOut) {
            if (m_lex.acceptKeyword("IS") && !m_lex.readIdentifier(name))
                return expected("an interface field name after IS");
            return true;
        }
        return parseFieldBody(scope, node, name, type, FieldKind::Field, pos, depth);
    }

    // ---- PROTO -----------------------------------------------------------------------------------------------
    bool parseInterface(ProtoDecl& proto, Scope& scope, bool external, int depth)
    {
        if (!m_lex.accept('['))
            return expected("'[' to open the interface of " + proto.name);
        for (;;) {
            if (m_lex.accept(']'))
                return true;
            if (!isInterfaceKeyword())
                return expected("field, exposedField, eventIn, eventOut or ']' in the interface of " + proto.name);
            InterfaceField f;
            f.kind = m_pendingKind;
            if (!readFieldType(f.type))
                return false;
            if (!m_lex.readIdentifier(f.name))
                return expected("a field name");
            f.defaultValue.type = f.type;
            if (!external && (f.kind == FieldKind::Field || f.kind == FieldKind::ExposedField)) {
                if (!parseValue(scope, f.type, f.defaultValue, f.name, depth))
                    return false;
            }
            proto.interface.push_back(std::move(f));
        }
    }

    bool parseProto(Scope& scope, int depth)
    {
        auto proto = std::make_shared<ProtoDecl>();
        proto->pos = m_lex.pos();
        if (!m_lex.readIdentifier(proto->name))
            return expected("a name after PROTO");
        if (!parseInterface(*proto, scope, false, depth))
            return false;
        if (!m_lex.accept('{'))
            return expected("'{' to open the body of PROTO " + proto->name);
        Scope body;
        body.parent = &scope;
        body.proto = proto.get();
        std::vector<Route> routes;
        if (!parseStatements(body, proto->body, routes, true, depth + 1))
            return false;
        m_lex.accept('}');
        scope.protos[proto->name] = proto;
        return true;
    }

    bool parseExternProto(Scope& scope)
    {
        auto proto = std::make_shared<ProtoDecl>();
        proto->external = true;
        proto->pos = m_lex.pos();
        if (!m_lex.readIdentifier(proto->name))
            return expected("a name after EXTERNPROTO");
        if (!parseInterface(*proto, scope, true, 0))
            return false;
        FieldValue urls;
        urls.type = FieldType::MFString;
        if (!parseValue(scope, FieldType::MFString, urls, "url", 0))
            return false;
        proto->urls = std::move(urls.strings);
        scope.protos[proto->name] = proto;
        return true;
    }

    bool parseProtoInstance(Scope& scope, const ProtoDecl& proto, SourcePos pos, NodePtr& out, int depth)
    {
        std::vector<Field> given;
        for (;;) {
            if (m_lex.accept('}'))
                break;
            const SourcePos fieldPos = m_lex.pos();
            std::string name;
            if (!m_lex.readIdentifier(name))
                return expected("a field name or '}' in " + proto.name);
            const InterfaceField* iface = proto.find(name);
            if (!iface) {
                if (!skipForeignField(scope, name, "PROTO " + proto.name, fieldPos))
                    return false;
                continue;
            }
            Node holder;
            holder.type = proto.name;
            if (!parseFieldBody(scope, holder, iface->name, iface->type, iface->kind, fieldPos, depth))
                return false;
            for (Field& f : holder.fields)
                given.push_back(std::move(f));
        }
        out = nullptr;
        if (proto.external) {
            if (m_warnedProtos.insert(proto.name).second)
                warning(pos, "instances of EXTERNPROTO " + proto.name +
                                 " are skipped: external prototypes are not "
                                 "loaded");
            return true;
        }
        if (proto.body.empty() || !proto.body.front() || !proto.body.front()->spec) {
            if (m_warnedProtos.insert(proto.name).second)
                warning(pos, "instances of PROTO " + proto.name + " are skipped: its body is not a known node");
            return true;
        }
        // Refused before copying: a nested PROTO bomb must not get to allocate what it asks for.
        if (auto it = m_bodySizes.find(&proto); it == m_bodySizes.end())
            m_bodySizes.emplace(&proto, protoBodySize(proto));
        const ProtoBodySize size = m_bodySizes.at(&proto);
        m_expandedNodes += size.nodes;
        m_expandedValues += size.values;
        if (m_expandedNodes > m_options.maxProtoNodes || m_expandedValues > m_options.maxProtoValues)
            return error(pos, "PROTO instances expand to more than " + std::to_string(m_options.maxProtoNodes) +
                                  " nodes or " + std::to_string(m_options.maxProtoValues) +
                                  " values; the file is refused");
        out = instantiateProto(proto, given);
        out->pos = pos;
        return true;
    }

    // ---- values ----------------------------------------------------------------------------------------------
    bool parseValue(Scope& scope, FieldType type, FieldValue& v, const std::string& name, int depth)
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

    // Large arrays take the scratch buffer itself (no copy of 20 MB of indices); small ones are copied, so the
    // scratch keeps its capacity for the next field.
    template <typename T>
    static void adopt(std::vector<T>& scratch, std::vector<T>& target)
    {
        if (scratch.size() * sizeof(T) >= (std::size_t(1) << 20) && scratch.size() >= scratch.capacity() / 2) {
            target.swap(scratch);
            scratch.clear();
        } else {
            target.assign(scratch.begin(), scratch.end());
        }
    }

    bool failValue(FieldType type, const std::string& name)
    {
        return expected(describeType(type) + " for " + quoted(name));
    }

    // One element when !bracketed, else elements up to ']'.
    bool parseElements(Scope& scope, FieldType type, FieldValue& v, const std::string& name, int depth, bool bracketed)
    {
        const int perElement = floatsPerElement(type);
        if (perElement > 0 && bracketed) {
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
        if (perElement > 0) {
            v.floats.resize(std::size_t(perElement));
            for (int i = 0; i < perElement; ++i)
                if (!m_lex.readFloat(v.floats[std::size_t(i)]))
                    return failValue(type, name);
            return true;
        }
        if ((type == FieldType::MFInt32) && bracketed) {
            std::vector<std::int32_t>& out = m_intScratch;
            out.clear();
            if (!m_lex.readInts(out) || !m_lex.accept(']'))
                return expected("an integer or ']' for " + quoted(name));
            adopt(out, v.ints);
            return true;
        }
        switch (type) {
            case FieldType::SFInt32:
            case FieldType::MFInt32: {
                std::vector<std::int32_t>& out = m_intScratch;
                out.clear();
                for (;;) {
                    if (bracketed && m_lex.accept(']'))
                        break;
                    std::int32_t x;
                    if (!m_lex.readInt(x))
                        return expected(std::string(bracketed ? "an integer or ']'" : "an integer") + " for " +
                                        quoted(name));
                    out.push_back(x);
                    if (!bracketed)
                        break;
                }
                v.ints.assign(out.begin(), out.end());
                return true;
            }
            case FieldType::SFTime:
            case FieldType::MFTime:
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
            case FieldType::SFBool:
                if (!m_lex.readBool(v.boolean))
                    return expected("TRUE or FALSE for " + quoted(name));
                return true;
            case FieldType::SFString:
            case FieldType::MFString:
                for (;;) {
                    if (bracketed && m_lex.accept(']'))
                        return true;
                    std::string s;
                    if (!m_lex.readString(s))
                        return expected(std::string(bracketed ? "a string or ']'" : "a string") + " for " +
                                        quoted(name));
                    v.strings.push_back(std::move(s));
                    if (!bracketed)
                        return true;
                }
            case FieldType::SFImage: return parseImage(v, name);
            case FieldType::SFNode:
                if (m_lex.acceptKeyword("NULL"))
                    return true;
                [[fallthrough]];
            case FieldType::MFNode:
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
            default: return failValue(type, name);
        }
    }

    bool parseImage(FieldValue& v, const std::string& name)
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
            return error(pos, "SFImage " + quoted(name) + " (" + std::to_string(width) + " x " +
                                  std::to_string(height) +
                                  " pixels) is larger than 16 megapixels; the file is refused");
        v.ints = {width, height, components};
        v.ints.reserve(std::size_t(std::min<std::int64_t>(pixels, 1 << 20)) + 3);  // the pixels may not be there
        for (std::int64_t i = 0; i < pixels; ++i) {
            std::int32_t p;
            if (!m_lex.readInt(p))
                return expected("pixel " + std::to_string(i + 1) + " of " + std::to_string(pixels) + " of " +
                                quoted(name));
            v.ints.push_back(p);
        }
        return true;
    }

    // ---- skipping ------------------------------------------------------------------------------------------
    bool skipped(const std::optional<SkipProblem>& problem)
    {
        if (!problem)
            return true;
        return problem->atNextToken ? expected(problem->message) : error(problem->pos, problem->message);
    }

    // A field that `owner` (a node type, or "PROTO name") does not have. X3D's metadata is common in files
    // translated from X3D and says nothing about geometry, so it is counted and reported once per file (see
    // run()); any other name is reported where it stands. The value is skipped either way.
    bool skipForeignField(const Scope& scope, const std::string& name, const std::string& owner, SourcePos pos)
    {
        if (name == "metadata") {
            if (m_metadataCount++ == 0) {
                m_metadataWarning = m_diagnostics.size();
                warning(pos, "X3D field 'metadata' of " + owner + " ignored: VRML97 has no metadata");
            }
        } else {
            warning(pos, quoted(name) + " is not a field of " + owner + "; its value is skipped");
        }
        return skipped(skipFieldValue(m_lex, scope.proto != nullptr));
    }

    std::size_t m_bomLength;  // initialised before m_lex, which starts after it
    Lexer m_lex;
    Input& m_input;
    const std::string& m_path;
    const ParseOptions& m_options;
    Diagnostics& m_diagnostics;
    bool m_failed = false;
    FieldKind m_pendingKind = FieldKind::Field;
    std::vector<float> m_floatScratch;
    std::vector<std::int32_t> m_intScratch;
    std::unordered_set<std::string> m_warnedProtos;
    std::vector<std::string> m_defining;  // DEF names whose nodes are being parsed
    // PROTO expansion copies bodies while parsing; ParseOptions bound what a hostile file can make it copy.
    std::size_t m_expandedNodes = 0;
    std::size_t m_expandedValues = 0;
    std::unordered_map<const ProtoDecl*, ProtoBodySize> m_bodySizes;
    std::size_t m_metadataCount = 0;
    std::size_t m_metadataWarning = 0;  // index in m_diagnostics of the one warning about them
};

}  // namespace

bool parseVrml(Input& input, const std::string& path, const ParseOptions& options, ParsedFile& out,
               Diagnostics& diagnostics)
{
    Parser parser(input, path, options, diagnostics);
    return parser.run(out);
}

}  // namespace fdp::vrml
