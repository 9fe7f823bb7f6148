#pragma once

#include "node.h"

#include <cstddef>
#include <vector>

namespace fdp::vrml {

// What one instance of a PROTO copies: the distinct nodes of its first body node and their field values.
struct ProtoBodySize {
    std::size_t nodes = 0;
    std::size_t values = 0;
};

ProtoBodySize protoBodySize(const ProtoDecl& proto);

// A copy of the PROTO's first body node with every IS field bound to the instance's value in `given` (or the
// interface default). An IS that `given` itself forwards with IS (an instance inside another PROTO's body)
// stays an IS, to be bound when that outer PROTO is instantiated. `proto.body` must not be empty.
NodePtr instantiateProto(const ProtoDecl& proto, const std::vector<Field>& given);

}  // namespace fdp::vrml
