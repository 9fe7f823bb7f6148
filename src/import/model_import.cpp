#include "model_import.h"

#include "assimp_import.h"

#include <algorithm>
#include <cctype>

namespace fdp::import {

namespace {

bool endsWith(std::string_view path, std::string_view suffix)
{
    if (path.size() < suffix.size())
        return false;
    return std::equal(suffix.begin(), suffix.end(), path.end() - std::ptrdiff_t(suffix.size()),
                      [](char s, char p) { return std::tolower(static_cast<unsigned char>(p)) == s; });
}

std::string patterns(const std::vector<std::string>& suffixes)
{
    std::string text;
    for (const std::string& s : suffixes)
        text += (text.empty() ? "*" : " *") + s;
    return text;
}

}  // namespace

const std::vector<FormatFilter>& readableFormats()
{
    static const std::vector<FormatFilter> formats = {
        {"VRML97", {".wrl", ".wrl.gz", ".wrz", ".vrml", ".vrml.gz", ".gz"}},
        {"Wavefront OBJ", {".obj"}},
        {"Stanford PLY", {".ply"}},
        {"STL", {".stl"}},
        {"glTF 2.0", {".gltf", ".glb"}},
        {"FBX", {".fbx"}},
        {"COLLADA", {".dae"}},
    };
    return formats;
}

ModelFormat formatOf(std::string_view path)
{
    const std::vector<FormatFilter>& formats = readableFormats();
    for (std::size_t i = 0; i < formats.size(); ++i)
        for (const std::string& suffix : formats[i].suffixes)
            if (endsWith(path, suffix))
                return i == 0 ? ModelFormat::Vrml : ModelFormat::Assimp;
    return ModelFormat::Unknown;
}

std::string openDialogFilter()
{
    std::vector<std::string> all;
    std::string filter;
    for (const FormatFilter& f : readableFormats()) {
        all.insert(all.end(), f.suffixes.begin(), f.suffixes.end());
        filter += ";;" + f.description + " (" + patterns(f.suffixes) + ")";
    }
    return "All models (" + patterns(all) + ")" + filter + ";;All files (*)";
}

vrml::LoadResult loadModel(const std::string& path, const vrml::LoadOptions& options)
{
    switch (formatOf(path)) {
        case ModelFormat::Assimp: return loadWithAssimp(path, options);
        case ModelFormat::Vrml: return vrml::loadFile(path, options);
        case ModelFormat::Unknown: break;
    }
    // A file without a known suffix is most likely VRML (fdpedit's own format); the VRML reader says clearly
    // when it is not ("the file does not start with #VRML V2.0").
    return vrml::loadFile(path, options);
}

}  // namespace fdp::import
