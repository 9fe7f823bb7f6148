#include "fdp_file.h"
#include "fdp_tokens.h"

#include "sys/atomic_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace fdp {
namespace {

using namespace tokens;

void appendPosition(std::string& out, const Position& p)
{
    out += formatFloat(p.x);
    out += ' ';
    out += formatFloat(p.y);
    out += ' ';
    out += formatFloat(p.z);
}

void appendLipList(std::string& out, const char* countKeyword, const char* entryKeyword,
                   const std::vector<LipVertex>& list)
{
    std::vector<const LipVertex*> written;
    for (const LipVertex& lip : list)
        if (lip.surface >= 0 && lip.vertex >= 0)
            written.push_back(&lip);
    if (written.empty())
        return;
    out += countKeyword;
    out += "  " + std::to_string(written.size()) + '\n';
    for (const LipVertex* lip : written) {
        out += entryKeyword;
        out += "  ";
        if (lip->hasPosition) {
            appendPosition(out, lip->position);
            out += ' ';
        }
        out += std::to_string(lip->surface) + '.' + std::to_string(lip->vertex) + '\n';
    }
}

bool finite(const Position& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

std::string withoutLineBreaks(std::string text)
{
    std::replace(text.begin(), text.end(), '\n', ' ');
    std::replace(text.begin(), text.end(), '\r', ' ');
    return text;
}

void appendSurfaceRecords(std::string& out, const std::vector<FdpFile::SurfaceRecord>& surfaces)
{
    for (const FdpFile::SurfaceRecord& record : surfaces) {
        const std::string name = withoutLineBreaks(record.name);
        out +=
            std::string(kSurfaceRecordPrefix) + std::to_string(record.index) + ' ' + std::to_string(record.vertexCount);
        const std::string_view trimmed = trimRight(name);
        if (!trimmed.empty()) {
            out += ' ';
            out += trimmed;
        }
        out += '\n';
    }
}

void appendComments(std::string& out, const std::vector<std::string>& comments)
{
    for (const std::string& comment : comments) {
        std::string line = withoutLineBreaks(comment);
        if (line.find_first_not_of(" \t") == std::string::npos || line[line.find_first_not_of(" \t")] != '#')
            line = "# " + line;
        if (line.compare(line.find('#'), 10, "# FDP file") == 0)
            continue;
        // Records come from `surfaces` alone; a stale copy among the comments would contradict them.
        if (parseSurfaceRecord(trimRight(std::string_view(line).substr(line.find('#')))))
            continue;
        out += line + '\n';
    }
}

void appendHeader(std::string& out, const FdpFile& file, std::string_view defaultName)
{
    out += file.version.empty() ? std::string("1.0") : file.version;
    out += ' ';
    if (file.headerRest.empty()) {
        out += defaultName.empty() ? std::string_view("untitled") : defaultName;
        out += " 0 0 0 0 0 0";
    } else {
        out += file.headerRest;
    }
    out += '\n';
}

void appendPoints(std::string& out, const std::vector<FeaturePoint>& defined)
{
    std::vector<const FeaturePoint*> points;
    for (const FeaturePoint& p : defined)
        points.push_back(&p);
    // Catalogue order; ids outside the catalogue (only possible in a model built by code) go last.
    std::stable_sort(points.begin(), points.end(), [](const FeaturePoint* a, const FeaturePoint* b) {
        const unsigned ia = static_cast<unsigned>(catalogueIndex(a->id()));
        const unsigned ib = static_cast<unsigned>(catalogueIndex(b->id()));
        return ia != ib ? ia < ib : a->id() < b->id();
    });
    for (const FeaturePoint* p : points) {
        out += "    " + formatFeaturePointId(p->id()) + ' ';
        appendPosition(out, p->position);
        if (p->surface >= 0 && p->vertex >= 0)
            out += ' ' + std::to_string(p->surface) + '.' + std::to_string(p->vertex);
        out += '\n';
    }
}

}  // namespace

std::string writeFdp(const FdpFile& file, std::string_view defaultName)
{
    std::string out = "# FDP file, created by fdpedit.\n";
    appendSurfaceRecords(out, file.surfaces);
    appendComments(out, file.comments);
    appendHeader(out, file, defaultName);
    appendPoints(out, file.points);
    appendLipList(out, "NUL", "UL", file.upperLip);
    appendLipList(out, "NLL", "LL", file.lowerLip);
    return out;
}

bool writeFdpFile(const FdpFile& file, const std::string& path, std::string* error)
{
    const auto setError = [&](std::string message) {
        if (error)
            *error = std::move(message);
        return false;
    };
    for (const FeaturePoint& p : file.points)
        if (!finite(p.position))
            return setError("feature point " + formatFeaturePointId(p.id()) + " has a coordinate that is not a number");
    for (const auto* list : {&file.upperLip, &file.lowerLip})
        for (const LipVertex& lip : *list)
            if (lip.hasPosition && !finite(lip.position))
                return setError("a lip vertex has a coordinate that is not a number");

    // An empty stem (a path naming no file) gives "untitled"; the writer then refuses the path.
    const std::string name = std::filesystem::path(path).stem().string();
    std::string failure;
    if (!sys::writeFileAtomically(path, writeFdp(file, name), &failure))
        return setError("cannot save '" + path + "': " + failure);
    return true;
}

std::string fdpPathBeside(const std::string& modelPath)
{
    std::filesystem::path p(modelPath);
    if (p.extension() == ".gz")
        p.replace_extension();
    p.replace_extension(".fdp");
    return p.string();
}

}  // namespace fdp
