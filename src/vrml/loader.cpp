#include "loader.h"

#include "flatten.h"
#include "input.h"
#include "parser.h"

#include <filesystem>
#include <set>

namespace fdp::vrml {

namespace {

namespace fs = std::filesystem;

fs::path absoluteNormal(const std::string& path)
{
    std::error_code ec;
    const fs::path absolute = fs::absolute(path, ec);
    return (ec ? fs::path(path) : absolute).lexically_normal();
}

// Whether `file` lies outside `folder` and its subfolders, by the path as written (`..` escapes; a symbolic link
// the artist made is theirs).
bool isOutside(const fs::path& file, const fs::path& folder)
{
    auto f = file.begin();
    for (auto d = folder.begin(); d != folder.end(); ++d, ++f)
        if (d->empty())
            break;  // the trailing separator of "dir/"
        else if (f == file.end() || *f != *d)
            return true;
    return false;
}

// Files an Inline or a texture names outside the model's folder are still read (local files only, never the
// network), but the artist should know that the model reaches out of its folder: a model sent from elsewhere
// does not need files from this machine.
std::string outsideMessage(const std::string& what, const fs::path& file, const fs::path& folder)
{
    return what + " '" + file.string() + "' is outside the model's folder '" + folder.string() +
           "'; it is read from this disk all the same";
}

bool hasError(const Diagnostics& diagnostics)
{
    for (const Diagnostic& d : diagnostics)
        if (d.severity == Severity::Error)
            return true;
    return false;
}

std::shared_ptr<ParsedFile> parseFile(const std::string& path, const LoadOptions& options, Diagnostics& diagnostics,
                                      bool* cancelled = nullptr)
{
    std::string openError;
    std::unique_ptr<Input> input = Input::openFile(path, openError);
    if (!input) {
        diagnostics.push_back({Severity::Error, path, {}, "cannot open the file: " + openError});
        return nullptr;
    }
    if (cancelled && options.progress)
        input->setProgress(options.progress);
    auto parsed = std::make_shared<ParsedFile>();
    ParseOptions parseOptions;
    parseOptions.maxNodeDepth = options.limits.maxNodeDepth;
    parseOptions.maxProtoNodes = options.limits.maxProtoNodes;
    const bool ok = parseVrml(*input, path, parseOptions, *parsed, diagnostics);
    if (input->cancelled() && cancelled) {
        *cancelled = true;
        diagnostics.clear();
        diagnostics.push_back({Severity::Error, path, {}, "loading was cancelled"});
    }
    return ok ? parsed : nullptr;
}

LoadResult finish(const std::shared_ptr<ParsedFile>& parsed, const std::string& path, const LoadOptions& options,
                  Diagnostics diagnostics)
{
    LoadResult result;
    if (parsed && !hasError(diagnostics)) {
        Scene scene;
        scene.sourcePath = path;
        const fs::path folder = absoluteNormal(path).parent_path();
        const FileParser parseInline = [&](const std::string& inlinePath, Diagnostics& d) {
            if (const fs::path file = absoluteNormal(inlinePath); isOutside(file, folder))
                d.push_back({Severity::Warning, path, {}, outsideMessage("Inline file", file, folder)});
            scene.inlineFiles.push_back(inlinePath);
            return parseFile(inlinePath, options, d);
        };
        if (flattenSceneConsuming(*parsed, options, parseInline, scene, diagnostics) && !hasError(diagnostics)) {
            std::set<fs::path> reported;
            for (const Surface& surface : scene.surfaces) {
                if (surface.texture.path.empty())
                    continue;
                const fs::path file = absoluteNormal(surface.texture.path);
                if (isOutside(file, folder) && reported.insert(file).second)
                    diagnostics.push_back({Severity::Warning, path, {}, outsideMessage("texture", file, folder)});
            }
            result.scene = std::move(scene);
        }
    }
    result.diagnostics = std::move(diagnostics);
    return result;
}

}  // namespace

std::string LoadResult::errorMessage() const
{
    for (const Diagnostic& d : diagnostics)
        if (d.severity == Severity::Error)
            return d.format();
    return {};
}

LoadResult loadFile(const std::string& path, const LoadOptions& options)
{
    Diagnostics diagnostics;
    bool cancelled = false;
    auto parsed = parseFile(path, options, diagnostics, &cancelled);
    LoadResult result = finish(parsed, path, options, std::move(diagnostics));
    result.cancelled = cancelled;
    return result;
}

LoadResult loadText(std::string_view text, const std::string& path, const LoadOptions& options)
{
    Diagnostics diagnostics;
    std::unique_ptr<Input> input = Input::fromText(text);
    auto parsed = std::make_shared<ParsedFile>();
    ParseOptions parseOptions;
    parseOptions.maxNodeDepth = options.limits.maxNodeDepth;
    parseOptions.maxProtoNodes = options.limits.maxProtoNodes;
    if (!parseVrml(*input, path, parseOptions, *parsed, diagnostics))
        parsed = nullptr;
    return finish(parsed, path, options, std::move(diagnostics));
}

}  // namespace fdp::vrml
