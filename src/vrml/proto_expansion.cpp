#include "proto_expansion.h"

#include <unordered_map>
#include <unordered_set>

namespace fdp::vrml {

namespace {

NodePtr copyBound(const NodePtr& source, const ProtoDecl& proto, const std::vector<Field>& given,
                  std::unordered_map<const Node*, NodePtr>& copies)
{
    // Nodes shared inside the body (USE) stay shared in the copy.
    if (auto it = copies.find(source.get()); it != copies.end())
        return it->second;
    auto copy = std::make_shared<Node>(*source);
    copies.emplace(source.get(), copy);
    for (Field& f : copy->fields) {
        if (!f.isRef.empty()) {
            const std::string ref = f.isRef;
            f.isRef.clear();
            const Field* value = nullptr;
            for (const Field& g : given)
                if (g.name == ref)
                    value = &g;
            const InterfaceField* iface = proto.find(ref);
            if (value && !value->isRef.empty()) {
                f.isRef = value->isRef;
                f.value = FieldValue{};
                f.value.type = iface->type;
                continue;
            }
            f.value = value ? value->value : iface->defaultValue;
            f.value.type = iface->type;
            continue;
        }
        for (NodePtr& child : f.value.nodes)
            if (child)
                child = copyBound(child, proto, given, copies);
    }
    return copy;
}

}  // namespace

ProtoBodySize protoBodySize(const ProtoDecl& proto)
{
    ProtoBodySize size;
    std::unordered_set<const Node*> seen;
    std::vector<const Node*> stack{proto.body.front().get()};
    while (!stack.empty()) {
        const Node* n = stack.back();
        stack.pop_back();
        if (!seen.insert(n).second)
            continue;
        ++size.nodes;
        for (const Field& f : n->fields) {
            size.values += f.value.floats.size() + f.value.ints.size() + f.value.strings.size();
            if (f.isRef.empty())
                for (const NodePtr& child : f.value.nodes)
                    if (child)
                        stack.push_back(child.get());
        }
    }
    return size;
}

NodePtr instantiateProto(const ProtoDecl& proto, const std::vector<Field>& given)
{
    std::unordered_map<const Node*, NodePtr> copies;
    return copyBound(proto.body.front(), proto, given, copies);
}

}  // namespace fdp::vrml
