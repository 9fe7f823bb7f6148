#pragma once

#include "render/renderer.h"
#include "vrml/loader.h"

#include <memory>
#include <string>
#include <vector>

namespace fdp {

// A model read from disk with its textures decoded: what the document holds and the views draw.
struct LoadedModel {
    std::string path;
    vrml::Scene scene;
    std::vector<render::TextureImage> textures;  // one per surface, empty where it has none
    vrml::Diagnostics diagnostics;               // warnings of the reader and of texture decoding
};

}  // namespace fdp
