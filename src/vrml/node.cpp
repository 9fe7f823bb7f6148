#include "node.h"

namespace fdp::vrml {

const Field* Node::find(std::string_view name) const
{
    for (const Field& f : fields)
        if (f.name == name)
            return &f;
    return nullptr;
}

Field* Node::find(std::string_view name)
{
    for (Field& f : fields)
        if (f.name == name)
            return &f;
    return nullptr;
}

bool Node::getBool(std::string_view name, bool fallback) const
{
    const Field* f = find(name);
    return f && f->value.type == FieldType::SFBool ? f->value.boolean : fallback;
}

float Node::getFloat(std::string_view name, float fallback) const
{
    const Field* f = find(name);
    return f && f->value.type == FieldType::SFFloat && !f->value.floats.empty() ? f->value.floats[0] : fallback;
}

std::int32_t Node::getInt(std::string_view name, std::int32_t fallback) const
{
    const Field* f = find(name);
    return f && f->value.type == FieldType::SFInt32 && !f->value.ints.empty() ? f->value.ints[0] : fallback;
}

const std::vector<float>* Node::getFloats(std::string_view name) const
{
    const Field* f = find(name);
    return f && floatsPerElement(f->value.type) > 0 ? &f->value.floats : nullptr;
}

const std::vector<std::int32_t>* Node::getInts(std::string_view name) const
{
    const Field* f = find(name);
    return f && !f->value.ints.empty() ? &f->value.ints : nullptr;
}

const std::vector<std::string>* Node::getStrings(std::string_view name) const
{
    const Field* f = find(name);
    return f && (f->value.type == FieldType::MFString || f->value.type == FieldType::SFString) ? &f->value.strings
                                                                                               : nullptr;
}

NodePtr Node::getNode(std::string_view name) const
{
    const Field* f = find(name);
    return f && !f->value.nodes.empty() ? f->value.nodes.front() : nullptr;
}

const std::vector<NodePtr>& Node::getNodes(std::string_view name) const
{
    static const std::vector<NodePtr> kNone;
    const Field* f = find(name);
    return f ? f->value.nodes : kNone;
}

const InterfaceField* ProtoDecl::find(std::string_view fieldName) const
{
    for (const InterfaceField& f : interface)
        if (f.name == fieldName)
            return &f;
    return nullptr;
}

}  // namespace fdp::vrml
