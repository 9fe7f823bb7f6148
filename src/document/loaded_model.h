#pragma once

#include "file_stamp.h"
#include "image/texture_image.h"
#include "vrml/loader.h"

#include <memory>
#include <string>
#include <vector>

namespace fdp {

// A model read from disk with its textures decoded: what the document holds and the views draw.
struct LoadedModel {
    std::string path;
    vrml::Scene scene;
    std::vector<image::TextureImage> textures;  // one per surface, empty where it has none
    vrml::Diagnostics diagnostics;              // warnings of the reader and of texture decoding
    // The files it was read from as they were then: the model file first (stamped before it was read, so a write
    // during the read is seen as a change), then its Inline files and textures. Live reload compares against it.
    std::vector<FileStamp> inputs;
};

}  // namespace fdp
