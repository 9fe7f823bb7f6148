#include "command_inputs.h"

#include "import/model_import.h"

namespace fdp::cli {

std::optional<vrml::Scene> loadModel(const std::string& path, std::ostream& err)
{
    vrml::LoadResult loaded = import::loadModel(path);
    if (!loaded.ok()) {
        for (const vrml::Diagnostic& d : loaded.diagnostics)
            err << d.format() << '\n';
        return std::nullopt;
    }
    return std::move(loaded.scene);
}

std::optional<FdpFile> readPoints(const std::string& path, std::string_view command, std::string_view consequence,
                                  std::ostream& err)
{
    ReadResult read = readFdpFile(path);
    for (const FdpDiagnostic& d : read.diagnostics)
        err << d.format() << '\n';
    if (!read.loaded || read.hasErrors()) {
        err << "fdptool " << command << ": " << path << " has errors; " << consequence << '\n';
        return std::nullopt;
    }
    return std::move(read.file);
}

}  // namespace fdp::cli
