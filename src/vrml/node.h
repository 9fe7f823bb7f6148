#pragma once

#include "diagnostic.h"
#include "node_spec.h"

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace fdp::vrml {

struct Node;
using NodePtr = std::shared_ptr<Node>;

// The value of one field as the file gives it. Float-based types keep their components in `floats`
// (an MFVec3f of n points holds 3n floats), SFInt32/MFInt32 and SFImage use `ints`, SFTime/MFTime `times`,
// SFBool `boolean`; SFNode holds zero (NULL) or one node in `nodes`.
struct FieldValue {
    FieldType type = FieldType::SFBool;
    bool boolean = false;
    std::vector<float> floats;
    std::vector<std::int32_t> ints;
    std::vector<double> times;
    std::vector<std::string> strings;
    std::vector<NodePtr> nodes;
};

struct Field {
    std::string name;
    FieldValue value;
    SourcePos pos;
    // Inside a PROTO body: the interface field this field is bound to with IS (empty otherwise).
    std::string isRef;
};

// A node of the parsed scene graph. Nodes are shared: USE makes a second reference to the same node.
struct Node {
    std::string type;
    std::string defName;
    const NodeSpec* spec = nullptr;  // null for Script's own fields and for nodes of unknown type
    std::vector<Field> fields;
    SourcePos pos;
    std::string file;  // the file the node was read from (an Inline's own file for its nodes)

    const Field* find(std::string_view name) const;
    Field* find(std::string_view name);

    // Typed getters with the caller's default when the field is absent or of another type.
    bool getBool(std::string_view name, bool fallback) const;
    float getFloat(std::string_view name, float fallback) const;
    std::int32_t getInt(std::string_view name, std::int32_t fallback) const;
    // Components of an SF vector type (2, 3 or 4 floats); `fallback` when absent.
    const std::vector<float>* getFloats(std::string_view name) const;
    const std::vector<std::int32_t>* getInts(std::string_view name) const;
    const std::vector<std::string>* getStrings(std::string_view name) const;
    // The node of an SFNode field; null when absent or NULL.
    NodePtr getNode(std::string_view name) const;
    // The nodes of an MFNode field (or of an SFNode as a list); empty when absent.
    const std::vector<NodePtr>& getNodes(std::string_view name) const;
};

struct InterfaceField {
    FieldKind kind = FieldKind::Field;
    FieldType type = FieldType::SFBool;
    std::string name;
    FieldValue defaultValue;  // fields and exposedFields only
};

struct ProtoDecl {
    std::string name;
    std::vector<InterfaceField> interface;
    std::vector<NodePtr> body;  // empty for EXTERNPROTO
    bool external = false;
    std::vector<std::string> urls;  // EXTERNPROTO
    SourcePos pos;

    const InterfaceField* find(std::string_view fieldName) const;
};

struct Route {
    std::string fromNode, fromField, toNode, toField;
    SourcePos pos;
};

// Everything read from one file, before flattening.
struct ParsedFile {
    std::string path;
    std::vector<NodePtr> roots;
    std::vector<Route> routes;
    std::vector<std::shared_ptr<ProtoDecl>> protos;
};

}  // namespace fdp::vrml
