#pragma once

#include "diagnostic.h"
#include "node.h"
#include "scene.h"

#include <string>

namespace fdp::vrml {

// Material and texture of an Appearance node (null for none). `modelFile` is what texture urls are resolved
// against. A texture that cannot be shown (a remote or missing url, a texture type other than ImageTexture and
// PixelTexture) becomes a warning.
void readAppearance(const Node* appearance, const std::string& modelFile, Material& material, bool& hasMaterial,
                    Texture& texture, bool& hasTexture, Diagnostics& diagnostics);

}  // namespace fdp::vrml
