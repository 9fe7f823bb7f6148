#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace fdp::vrml {

enum class FieldType : std::uint8_t {
    SFBool,
    SFColor,
    SFFloat,
    SFImage,
    SFInt32,
    SFNode,
    SFRotation,
    SFString,
    SFTime,
    SFVec2f,
    SFVec3f,
    MFColor,
    MFFloat,
    MFInt32,
    MFNode,
    MFRotation,
    MFString,
    MFTime,
    MFVec2f,
    MFVec3f,
};

enum class FieldKind : std::uint8_t { Field, ExposedField, EventIn, EventOut };

struct FieldSpec {
    std::string_view name;
    FieldType type;
    FieldKind kind;
};

// The interface of one built-in VRML97 node type (ISO/IEC 14772-1, clause 6).
struct NodeSpec {
    std::string_view name;
    std::span<const FieldSpec> fields;

    // The field, exposedField or event called `name` (for an exposedField also "set_name" and "name_changed");
    // null when the node has none.
    const FieldSpec* find(std::string_view name) const;
};

// The built-in node type called `name`; null for anything else.
const NodeSpec* findNodeSpec(std::string_view name);

// "SFVec3f", "MFNode", ...; and the reverse, false for an unknown name.
std::string_view fieldTypeName(FieldType type);
bool fieldTypeFromName(std::string_view name, FieldType& out);

bool isMultiple(FieldType type);
// Floats per element for float-based types (SFVec3f: 3, SFRotation: 4, SFFloat: 1), 0 for the others.
int floatsPerElement(FieldType type);

}  // namespace fdp::vrml
