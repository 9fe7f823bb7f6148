#include "command_inputs.h"

#include "import/model_import.h"
#include "image/binary_file.h"
#include "image/png_io.h"
#include "image/sgi_image.h"

#include <filesystem>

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

namespace {

// "JPEG" or "BMP" when `bytes` start like one of the formats the editor decodes through Qt, else null.
const char* imageFormatDecodedByTheEditor(const std::vector<std::uint8_t>& bytes)
{
    if (bytes.size() >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF)
        return "JPEG";
    if (bytes.size() >= 14 && bytes[0] == 'B' && bytes[1] == 'M')
        return "BMP";
    return nullptr;
}

}  // namespace

// As the editor finds it: installed beside the executable's share folder, else in the source tree it was built from.
std::string standardGuideFace()
{
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const std::filesystem::path installed =
            exe.parent_path() / ".." / "share" / "fdpedit" / "guide_faces" / "standard.wrl.gz";
        if (std::filesystem::exists(installed, ec))
            return std::filesystem::weakly_canonical(installed, ec).string();
    }
    return FDP_SOURCE_GUIDE_FACES "/standard.wrl.gz";
}

std::string fdpBeside(const std::string& model) { return fdpPathBeside(model); }

// The texture of each surface the CLI can decode without Qt; the others are left empty, with a warning.
std::vector<image::TextureImage> loadTextures(const vrml::Scene& scene, std::string_view command, std::ostream& err)
{
    std::vector<image::TextureImage> textures(scene.surfaces.size());
    for (std::size_t i = 0; i < scene.surfaces.size(); ++i) {
        const vrml::Surface& s = scene.surfaces[i];
        if (!s.hasTexture || s.texture.isPixelTexture())
            continue;
        if (s.texture.path.empty()) {
            err << "fdptool " << command << ": warning: surface " << i << ": texture "
                << (s.texture.urls.empty() ? std::string("(no url)") : s.texture.urls.front())
                << " not found; drawn without it\n";
            continue;
        }
        std::vector<std::uint8_t> bytes;
        std::string error;
        bool ok = image::readBinaryFile(s.texture.path, bytes, &error);
        if (ok && image::looksLikeSgi(bytes))
            ok = image::decodeSgi(bytes, textures[i], &error);
        else if (ok && image::looksLikePng(bytes))
            ok = image::decodePng(bytes, textures[i], &error);
        else if (ok) {
            const char* format = imageFormatDecodedByTheEditor(bytes);
            err << "fdptool " << command << ": warning: surface " << i << ": " << s.texture.path
                << (format ? std::string(": a ") + format +
                                 " image; fdptool decodes SGI and PNG textures only (the editor reads JPEG and BMP too)"
                           : std::string(" is not a valid image (not PNG, JPEG, BMP or SGI data)"))
                << "; drawn without it\n";
            continue;
        }
        if (!ok) {
            textures[i] = {};
            err << "fdptool " << command << ": warning: surface " << i << ": " << s.texture.path << ": " << error
                << "; drawn without it\n";
        }
    }
    return textures;
}

std::optional<GuideInput> loadGuide(const std::string& path, std::string_view command, std::ostream& err)
{
    std::optional<vrml::Scene> scene = loadModel(path, err);
    if (!scene)
        return std::nullopt;
    std::optional<FdpFile> points = readPoints(fdpBeside(path), command, "nothing written", err);
    if (!points)
        return std::nullopt;
    return GuideInput{std::move(*scene), std::move(*points)};
}

}  // namespace fdp::cli
