#include "loader.h"

#include "flatten.h"
#include "input.h"
#include "parser.h"

namespace fdp::vrml {

namespace {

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
        const FileParser parseInline = [&options](const std::string& inlinePath, Diagnostics& d) {
            return parseFile(inlinePath, options, d);
        };
        if (flattenScene(*parsed, options, parseInline, scene, diagnostics) && !hasError(diagnostics))
            result.scene = std::move(scene);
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
