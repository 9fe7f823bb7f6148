#pragma once

// One entry point that opens every model format fdpedit reads (docs/model-formats.md): VRML97 through
// src/vrml/, OBJ, PLY, STL, glTF 2.0, FBX and COLLADA through Debian's Assimp. Plain C++20, no Qt.

#include "vrml/loader.h"

#include <string>
#include <string_view>
#include <vector>

namespace fdp::import {

enum class ModelFormat { Unknown, Vrml, Assimp };

// The format `path`'s name says (case-insensitive suffix); Unknown for anything else.
ModelFormat formatOf(std::string_view path);

struct FormatFilter {
    std::string description;            // "Wavefront OBJ"
    std::vector<std::string> suffixes;  // ".obj"
};

// Every readable format with its suffixes, VRML97 first: for open dialogs and usage texts.
const std::vector<FormatFilter>& readableFormats();

// "All models (*.wrl ...);;VRML97 (*.wrl ...);;Wavefront OBJ (*.obj);;...;;All files (*)", the filter string
// a file dialog takes.
std::string openDialogFilter();

// Reads the model at `path` into surfaces, whatever its format. VRML97 goes to vrml::loadFile unchanged; the
// other formats give one surface per triangle mesh in scene-graph order (docs/surface-numbering.md) under the
// same limits (options.limits) and with progress and cancelling through options.progress. Never throws;
// failures are Error diagnostics naming the file, and `scene` is empty exactly when there is one.
vrml::LoadResult loadModel(const std::string& path, const vrml::LoadOptions& options = {});

}  // namespace fdp::import
