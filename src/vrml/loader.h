#pragma once

#include "diagnostic.h"
#include "scene.h"

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace fdp::vrml {

// Limits that keep hostile files from taking the machine down. Each one, when exceeded, is a clear error.
struct LoadLimits {
    int maxNodeDepth = 256;                     // nesting of nodes inside nodes
    int maxInlineDepth = 16;                    // Inline inside Inline
    std::size_t maxShapeInstances = 100'000;    // Shapes after DEF/USE and Inline expansion
    std::size_t maxNodeInstances = 10'000'000;  // nodes visited after DEF/USE and Inline expansion
    std::size_t maxProtoNodes = 200'000;        // nodes that PROTO instances copy while parsing
    std::size_t maxWorldVertices = 60'000'000;  // vertices after expansion, all surfaces together
};

struct LoadOptions {
    LoadLimits limits;
    bool resolveInlines = true;
    // Worker threads for flattening; 0 means one per core.
    unsigned threads = 0;
    // Called from the loading thread with the fraction of the main file read (0..1); returning false cancels
    // the load, which then fails with LoadResult::cancelled set.
    std::function<bool(double)> progress;
};

// The outcome of loading a model: a scene when the file could be read, and every warning and error met on the
// way. `scene` is empty exactly when `diagnostics` holds an Error.
struct LoadResult {
    std::optional<Scene> scene;
    Diagnostics diagnostics;

    bool cancelled = false;

    bool ok() const { return scene.has_value(); }
    // The first error, formatted; empty when there is none.
    std::string errorMessage() const;
};

// Reads a VRML97 file (plain or gzip-compressed, whatever its name) and flattens it into surfaces.
// Never throws for bad input and never reads from the network.
LoadResult loadFile(const std::string& path, const LoadOptions& options = {});

// The same for text already in memory. `path` names the text in messages and anchors relative urls.
LoadResult loadText(std::string_view text, const std::string& path, const LoadOptions& options = {});

}  // namespace fdp::vrml
