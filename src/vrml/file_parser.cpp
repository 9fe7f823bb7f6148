#include "file_parser.h"

#include <algorithm>

namespace fdp::vrml::parsing {

bool FileParser::run(ParsedFile& out)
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

void FileParser::noteMetadataCount()
{
    if (m_metadataCount > 1)
        m_diagnostics[m_metadataWarning].message +=
            " (" + std::to_string(m_metadataCount) + " in this file, the others not reported one by one)";
}

bool FileParser::error(SourcePos pos, std::string message)
{
    if (!m_failed)
        m_diagnostics.push_back({Severity::Error, m_path, pos, std::move(message)});
    m_failed = true;
    return false;
}

bool FileParser::expected(const std::string& what)
{
    if (!m_lex.lastProblem().empty())
        return error(m_lex.pos(), m_lex.lastProblem());
    if (!m_lex.lastFound().empty())
        return error(m_lex.pos(), "expected " + what + " but found " + m_lex.lastFound());
    return error(m_lex.pos(), "expected " + what + " but found " + m_lex.describeNext());
}

void FileParser::warning(SourcePos pos, std::string message)
{
    m_diagnostics.push_back({Severity::Warning, m_path, pos, std::move(message)});
}

std::size_t FileParser::prime(Input& input)
{
    if (input.end() - input.begin() < 256)
        input.refill(input.begin(), 256);
    const std::string_view head(input.begin(), std::size_t(input.end() - input.begin()));
    return head.starts_with("\xEF\xBB\xBF") ? 3 : 0;
}

bool FileParser::checkHeader()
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

bool FileParser::parseStatements(Scope& scope, std::vector<NodePtr>& nodes, std::vector<Route>& routes,
                                 bool insideBraces, int depth)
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

bool FileParser::parseStatement(Scope& scope, std::vector<NodePtr>& nodes, std::vector<Route>& routes, int depth)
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

bool FileParser::readRouteEnd(std::string& node, std::string& field, const char* what)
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

bool FileParser::parseRoute(std::vector<Route>& routes)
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

bool FileParser::parseNodeStatement(Scope& scope, NodePtr& out, int depth)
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

bool FileParser::parseNode(Scope& scope, const std::string& type, SourcePos pos, NodePtr& out, int depth)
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

bool FileParser::parseFieldBody(Scope& scope, Node& node, std::string_view name, FieldType type, FieldKind kind,
                                SourcePos pos, int depth)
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
            warning(refPos, quoted(f.name + " IS " + f.isRef) + ": PROTO " + scope.proto->name + " declares no field " +
                                quoted(f.isRef) + ", so " + quoted(f.name) + " of " + node.type + " keeps its default");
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

bool FileParser::isInterfaceKeyword()
{
    return m_lex.acceptKeyword("field")          ? (m_pendingKind = FieldKind::Field, true)
           : m_lex.acceptKeyword("eventIn")      ? (m_pendingKind = FieldKind::EventIn, true)
           : m_lex.acceptKeyword("eventOut")     ? (m_pendingKind = FieldKind::EventOut, true)
           : m_lex.acceptKeyword("exposedField") ? (m_pendingKind = FieldKind::ExposedField, true)
                                                 : false;
}

bool FileParser::readFieldType(FieldType& type)
{
    const SourcePos pos = m_lex.pos();
    std::string typeName;
    if (!m_lex.readIdentifier(typeName))
        return expected("a field type (SFFloat, MFVec3f, ...)");
    if (!fieldTypeFromName(typeName, type))
        return error(pos, quoted(typeName) + " is not a VRML97 field type");
    return true;
}

bool FileParser::parseScriptDeclaration(Scope& scope, Node& node, int depth)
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

bool FileParser::skipped(const std::optional<SkipProblem>& problem)
{
    if (!problem)
        return true;
    return problem->atNextToken ? expected(problem->message) : error(problem->pos, problem->message);
}

bool FileParser::skipForeignField(const Scope& scope, const std::string& name, const std::string& owner, SourcePos pos)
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

}  // namespace fdp::vrml::parsing
