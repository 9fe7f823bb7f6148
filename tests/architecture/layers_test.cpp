// The layers of src/ as README.md's "Layers" table states them: every #include "folder/..." of a folder names
// itself or a folder of its row, Qt and OpenGL headers appear only where the table allows them, and the table
// itself names every folder and has no cycle. Reads the sources; builds nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path kSourceDir = FDP_SOURCE_DIR;
const fs::path kReadme = kSourceDir / "README.md";
const fs::path kSrc = kSourceDir / "src";

struct Layer {
    std::set<std::string> mayInclude;
    bool qt = false;
    bool gl = false;
};

std::string trimmed(std::string text)
{
    const auto isSpace = [](char c) { return c == ' ' || c == '\t' || c == '`'; };
    while (!text.empty() && isSpace(text.back()))
        text.pop_back();
    const auto first = std::find_if_not(text.begin(), text.end(), isSpace);
    return std::string(first, text.end());
}

std::vector<std::string> split(const std::string& text, char separator)
{
    std::vector<std::string> parts;
    std::stringstream in(text);
    for (std::string part; std::getline(in, part, separator);)
        parts.push_back(trimmed(part));
    return parts;
}

// The rows of the table whose header is "| folder | may include | Qt | GL |"; empty when there is none.
std::map<std::string, Layer> readLayerTable()
{
    std::ifstream in(kReadme);
    std::map<std::string, Layer> layers;
    bool inTable = false;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("| folder | may include | Qt | GL |", 0) == 0) {
            inTable = true;
            continue;
        }
        if (!inTable || line.rfind("| ---", 0) == 0)
            continue;
        if (line.rfind("|", 0) != 0)
            break;
        const std::vector<std::string> cells = split(line.substr(1), '|');
        if (cells.size() < 4)
            continue;
        Layer& layer = layers[cells[0]];
        for (const std::string& folder : split(cells[1], ','))
            if (!folder.empty())
                layer.mayInclude.insert(folder);
        layer.qt = cells[2] == "yes";
        layer.gl = cells[3] == "yes";
    }
    return layers;
}

struct Include {
    fs::path file;
    int line = 0;
    std::string target;  // between the quotes or the angle brackets
    bool quoted = false;
};

std::vector<Include> includesOf(const fs::path& file)
{
    std::vector<Include> found;
    std::ifstream in(file);
    int number = 0;
    for (std::string line; std::getline(in, line);) {
        ++number;
        const std::string text = trimmed(line);
        if (text.rfind("#", 0) != 0 || trimmed(text.substr(1)).rfind("include", 0) != 0)
            continue;
        const std::size_t open = text.find_first_of("\"<");
        if (open == std::string::npos)
            continue;
        const std::size_t close = text.find(text[open] == '"' ? '"' : '>', open + 1);
        if (close == std::string::npos)
            continue;
        found.push_back({file, number, text.substr(open + 1, close - open - 1), text[open] == '"'});
    }
    return found;
}

// Every include of every .h and .cpp under src/, with the folder (first level under src/) it is in.
std::vector<std::pair<std::string, Include>> includesOfSrc()
{
    std::vector<std::pair<std::string, Include>> all;
    for (const fs::directory_entry& entry : fs::recursive_directory_iterator(kSrc)) {
        const std::string extension = entry.path().extension().string();
        if (!entry.is_regular_file() || (extension != ".h" && extension != ".cpp"))
            continue;
        const std::string folder = fs::relative(entry.path(), kSrc).begin()->string();
        for (Include& include : includesOf(entry.path()))
            all.emplace_back(folder, std::move(include));
    }
    return all;
}

std::string where(const Include& include)
{
    return fs::relative(include.file, kSourceDir).string() + ":" + std::to_string(include.line);
}

std::string joined(const std::vector<std::string>& lines)
{
    std::string text;
    for (const std::string& line : lines)
        text += "\n  " + line;
    return text;
}

std::set<std::string> foldersOfSrc()
{
    std::set<std::string> folders;
    for (const fs::directory_entry& entry : fs::directory_iterator(kSrc))
        if (entry.is_directory())
            folders.insert(entry.path().filename().string());
    return folders;
}

TEST(Layers, TheTableNamesEveryFolderOfSrcAndNothingElse)
{
    const std::map<std::string, Layer> layers = readLayerTable();
    ASSERT_FALSE(layers.empty()) << "no \"| folder | may include | Qt | GL |\" table in " << kReadme;
    std::vector<std::string> problems;
    const std::set<std::string> folders = foldersOfSrc();
    for (const std::string& folder : folders)
        if (!layers.count(folder))
            problems.push_back("src/" + folder + "/ has no row");
    for (const auto& [folder, layer] : layers) {
        if (!folders.count(folder))
            problems.push_back("row " + folder + ": there is no src/" + folder + "/");
        for (const std::string& other : layer.mayInclude)
            if (!layers.count(other))
                problems.push_back("row " + folder + " names " + other + ", which has no row");
    }
    EXPECT_TRUE(problems.empty()) << "README.md's layer table:" << joined(problems);
}

// A layer that may include itself through others would be no layer at all.
TEST(Layers, TheTableHasNoCycle)
{
    const std::map<std::string, Layer> layers = readLayerTable();
    std::vector<std::string> problems;
    for (const auto& [start, layer] : layers) {
        std::set<std::string> reached;
        std::vector<std::string> pending(layer.mayInclude.begin(), layer.mayInclude.end());
        while (!pending.empty()) {
            const std::string folder = pending.back();
            pending.pop_back();
            if (!reached.insert(folder).second || !layers.count(folder))
                continue;
            for (const std::string& next : layers.at(folder).mayInclude)
                pending.push_back(next);
        }
        if (reached.count(start))
            problems.push_back(start + " reaches itself");
    }
    EXPECT_TRUE(problems.empty()) << joined(problems);
}

// "file.h" and "sub/file.h" next to the including file are its own folder's; anything else names a folder.
TEST(Layers, EveryQuotedIncludeNamesItsOwnFolderOrOneOfItsRow)
{
    const std::map<std::string, Layer> layers = readLayerTable();
    ASSERT_FALSE(layers.empty());
    std::vector<std::string> problems;
    for (const auto& [folder, include] : includesOfSrc()) {
        if (!include.quoted || fs::exists(include.file.parent_path() / include.target))
            continue;
        const std::string target = fs::path(include.target).begin()->string();
        if (target == folder)
            continue;
        const auto layer = layers.find(folder);
        if (layer == layers.end() || !layer->second.mayInclude.count(target))
            problems.push_back(where(include) + ": " + folder + " includes \"" + include.target + "\"");
    }
    EXPECT_TRUE(problems.empty()) << "includes against README.md's layer table:" << joined(problems);
}

TEST(Layers, QtHeadersOnlyWhereTheTableAllowsThem)
{
    const std::map<std::string, Layer> layers = readLayerTable();
    ASSERT_FALSE(layers.empty());
    std::vector<std::string> problems;
    for (const auto& [folder, include] : includesOfSrc()) {
        if (include.quoted || include.target.empty() || include.target[0] != 'Q')
            continue;
        const auto layer = layers.find(folder);
        if (layer == layers.end() || !layer->second.qt)
            problems.push_back(where(include) + ": " + folder + " includes <" + include.target + ">");
    }
    EXPECT_TRUE(problems.empty()) << "Qt below the document:" << joined(problems);
}

TEST(Layers, OpenGlHeadersOnlyWhereTheTableAllowsThem)
{
    const std::map<std::string, Layer> layers = readLayerTable();
    ASSERT_FALSE(layers.empty());
    const auto isGl = [](const std::string& target) {
        for (const char* prefix : {"glad/", "GL/", "GLES", "EGL/", "osmesa"})
            if (target.rfind(prefix, 0) == 0)
                return true;
        return false;
    };
    std::vector<std::string> problems;
    for (const auto& [folder, include] : includesOfSrc()) {
        if (!isGl(include.target))
            continue;
        const auto layer = layers.find(folder);
        if (layer == layers.end() || !layer->second.gl)
            problems.push_back(where(include) + ": " + folder + " includes " + include.target);
    }
    EXPECT_TRUE(problems.empty()) << "OpenGL outside src/render:" << joined(problems);
}

}  // namespace
