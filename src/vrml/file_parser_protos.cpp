#include "file_parser.h"

namespace fdp::vrml::parsing {

bool FileParser::parseInterface(ProtoDecl& proto, Scope& scope, bool external, int depth)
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

bool FileParser::parseProto(Scope& scope, int depth)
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

bool FileParser::parseExternProto(Scope& scope)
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

bool FileParser::parseProtoInstance(Scope& scope, const ProtoDecl& proto, SourcePos pos, NodePtr& out, int depth)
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
                              " nodes or " + std::to_string(m_options.maxProtoValues) + " values; the file is refused");
    out = instantiateProto(proto, given);
    out->pos = pos;
    return true;
}

}  // namespace fdp::vrml::parsing
