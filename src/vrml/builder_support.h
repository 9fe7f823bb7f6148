#pragma once

// What the surface and decoration builders share: warnings per geometry node and reading fields of nodes.
// Internal to src/vrml.

#include "diagnostic.h"
#include "node.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace fdp::vrml {

struct ShapeInstance;

// Past this many warnings of one kind in one surface, the rest are counted in a single line.
constexpr int kWarningsPerKind = 5;

// Collects the warnings of one geometry node, at most kWarningsPerKind of them, then one line counting the rest.
class WarningSink {
public:
    WarningSink(Diagnostics& out, const Node& node) : m_out(out), m_node(node) {}
    ~WarningSink()
    {
        if (m_dropped > 0)
            m_out.push_back({Severity::Warning, m_node.file, m_node.pos,
                             std::to_string(m_dropped) + " more problems like these in this " + m_node.type});
    }
    void add(SourcePos pos, std::string message)
    {
        if (m_count++ < kWarningsPerKind)
            m_out.push_back({Severity::Warning, m_node.file, pos.line ? pos : m_node.pos, std::move(message)});
        else
            ++m_dropped;
    }

private:
    Diagnostics& m_out;
    const Node& m_node;
    int m_count = 0;
    int m_dropped = 0;
};

inline SourcePos fieldPos(const Node& node, std::string_view name)
{
    const Field* f = node.find(name);
    return f ? f->pos : node.pos;
}

// The node of an SFNode field when it has the type the field takes; a warning and null otherwise.
inline NodePtr typedNode(const Node& owner, std::string_view field, std::string_view type, Diagnostics& diagnostics)
{
    NodePtr n = owner.getNode(field);
    if (!n || n->type == type)
        return n;
    diagnostics.push_back({Severity::Warning, owner.file, n->pos,
                           "'" + std::string(field) + "' of " + owner.type + " takes a " + std::string(type) +
                               " node but found " + n->type});
    return nullptr;
}

// Element i of a flat array of 3-component values, as a vector (a colour with alpha 1 for colorAt).
inline glm::vec3 vec3At(const std::vector<float>& f, std::size_t i) { return {f[3 * i], f[3 * i + 1], f[3 * i + 2]}; }
inline glm::vec4 colorAt(const std::vector<float>& f, std::size_t i)
{
    return {f[3 * i], f[3 * i + 1], f[3 * i + 2], 1.0f};
}

// Empties the numbers of `field` of `node` when the instance may release them (ShapeInstance::releasable);
// defined in surface_builder.cpp.
void releaseParsedNumbers(const ShapeInstance& instance, const Node* node, std::string_view field);

}  // namespace fdp::vrml
