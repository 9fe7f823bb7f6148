#pragma once

#include "vrml/diagnostic.h"
#include "vrml/scene.h"

#include <string>

struct aiMaterial;
struct aiScene;

namespace fdp::import {

// The VRML97 Material closest to an Assimp material: diffuse (the base colour for glTF), specular, emissive,
// shininess (Phong exponent / 128, as VRML scales it) and transparency (1 - opacity).
vrml::Material materialOf(const aiMaterial& material);

// The diffuse (else base colour) texture of `material`: a file resolved relative to `modelPath`, or an embedded
// image decoded into PixelTexture pixels (PNG or raw texels). Returns false, with a warning when the material
// names a texture that cannot be used, when the surface is to be drawn untextured.
bool textureOf(const aiScene& scene, const aiMaterial& material, const std::string& modelPath, vrml::Texture& texture,
               vrml::Diagnostics& diagnostics);

}  // namespace fdp::import
