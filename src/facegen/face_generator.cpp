#include "face_generator.h"

#include "head_placement.h"
#include "number_text.h"
#include "parts.h"
#include "skin_shape.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>

namespace fdp::facegen {

namespace {

using detail::RawLandmark;

// Area-weighted vertex normals (a polygon's Newell vector is its area times its normal).
std::vector<glm::vec3> vertexNormals(const FaceSurface& s)
{
    std::vector<glm::vec3> n(s.positions.size(), glm::vec3(0.0f));
    for (const std::vector<std::uint32_t>& f : s.faces) {
        glm::vec3 newell(0.0f);
        for (std::size_t k = 0; k < f.size(); ++k) {
            const glm::vec3& a = s.positions[f[k]];
            const glm::vec3& b = s.positions[f[(k + 1) % f.size()]];
            newell += glm::vec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
        }
        for (std::uint32_t v : f)
            n[v] += newell;
    }
    for (glm::vec3& v : n) {
        const float len = glm::length(v);
        v = len > 0.0f ? v / len : glm::vec3(0.0f, 0.0f, 1.0f);
    }
    return n;
}

// "2.10" sorts after "2.9": compare group, then index, as numbers.
std::pair<int, int> idKey(const std::string& id)
{
    int group = 0;
    int index = 0;
    const char* end = id.data() + id.size();
    const auto r = std::from_chars(id.data(), end, group);
    if (r.ptr < end && *r.ptr == '.')
        std::from_chars(r.ptr + 1, end, index);
    return {group, index};
}

// The eyes, teeth, tongue and hair into `model`, then the skin (with its ears) with what is left of the budget;
// returns the skin's mesh, its surface moved into `model`.
detail::SkinMesh buildSurfaces(const detail::Anatomy& anatomy, const detail::SkinShape& shape,
                               const FaceOptions& options, std::size_t target, FaceModel& model,
                               std::vector<RawLandmark>& raw)
{
    model.surfaces.resize(detail::kSurfaceCount);
    const auto share = [&](double fraction) { return std::size_t(double(target) * fraction); };
    model.surfaces[detail::kLeftEye] = detail::buildEye(anatomy, true, share(0.035), options.texCoords, raw);
    model.surfaces[detail::kRightEye] = detail::buildEye(anatomy, false, share(0.035), options.texCoords, raw);
    if (options.texCoords)
        for (int eye : {detail::kLeftEye, detail::kRightEye})
            model.surfaces[std::size_t(eye)].textureUrl = options.eyeTextureUrl;
    model.surfaces[detail::kUpperTeeth] = detail::buildTeeth(anatomy, true, share(0.03), options.texCoords, raw);
    model.surfaces[detail::kLowerTeeth] = detail::buildTeeth(anatomy, false, share(0.03), options.texCoords, raw);
    model.surfaces[detail::kTongue] = detail::buildTongue(anatomy, share(0.03), options.texCoords, raw);
    model.surfaces[detail::kHair] = detail::buildHair(shape, share(0.07), options.texCoords, raw);
    std::size_t used = 0;
    for (const FaceSurface& s : model.surfaces)
        used += s.positions.size();
    detail::SkinMesh skin = detail::buildSkin(shape, target > used + 400 ? target - used : 400, options.texCoords, raw);
    model.surfaces[detail::kSkin] = std::move(skin.surface);
    model.skinParts = skin.parts;
    return skin;
}

// Skin inside the eye openings lies under the eyeballs, where nobody can see or pick it: landmarks never take
// those vertices, nor the other lip's copy of the mouth line, nor the ears (but for group 10). The flags of
// each skin vertex.
std::vector<std::uint8_t> skinVertexFlags(const std::vector<glm::vec3>& positions, const detail::Anatomy& anatomy,
                                          const detail::SkinMesh& skin)
{
    std::vector<std::uint8_t> flags(positions.size(), 0);
    const glm::vec3 eyes[2] = {anatomy.leftEye, {-anatomy.leftEye.x, anatomy.leftEye.y, anatomy.leftEye.z}};
    for (std::size_t v = 0; v < positions.size(); ++v)
        if (glm::distance(positions[v], eyes[0]) < anatomy.eyeRadius ||
            glm::distance(positions[v], eyes[1]) < anatomy.eyeRadius)
            flags[v] |= detail::kUnderEyeball;
    for (std::uint32_t v : skin.upperLipCut)
        flags[v] |= detail::kUpperLipCut;
    for (std::uint32_t v : skin.lowerLipCut)
        flags[v] |= detail::kLowerLipCut;
    for (std::uint32_t v : skin.earVertices)
        flags[v] |= detail::kEar;
    return flags;
}

using detail::HeadPlacement;

// Every vertex placed, then rounded as the file will hold it, so that every position here (a landmark's vertex
// included) is what a reader of writeVrml's output gets, bit for bit.
void placeSurfaces(const HeadPlacement& place, bool normals, std::vector<FaceSurface>& surfaces)
{
    const auto asWritten = [](const glm::vec3& p) {
        return glm::vec3(detail::asWritten(p.x), detail::asWritten(p.y), detail::asWritten(p.z));
    };
    for (FaceSurface& s : surfaces) {
        for (glm::vec3& p : s.positions)
            p = asWritten(place(p));
        if (normals)
            s.normals = vertexNormals(s);
    }
}

// The landmarks placed like the vertices (not rounded), on their vertices, in id order.
std::vector<Landmark> placedLandmarks(const HeadPlacement& place, const std::vector<RawLandmark>& raw,
                                      const std::vector<int>& vertexOf)
{
    std::vector<Landmark> landmarks;
    for (std::size_t i = 0; i < raw.size(); ++i) {
        Landmark l;
        l.id = raw[i].id;
        l.position = place(raw[i].position);
        l.surface = raw[i].surface;
        l.vertex = vertexOf[i];
        landmarks.push_back(std::move(l));
    }
    std::stable_sort(landmarks.begin(), landmarks.end(),
                     [](const Landmark& a, const Landmark& b) { return idKey(a.id) < idKey(b.id); });
    return landmarks;
}

}  // namespace

std::size_t FaceModel::vertexCount() const
{
    std::size_t n = 0;
    for (const FaceSurface& s : surfaces)
        n += s.positions.size();
    return n;
}

int FaceModel::surfaceIndex(const std::string& name) const
{
    for (std::size_t i = 0; i < surfaces.size(); ++i)
        if (surfaces[i].name == name)
            return int(i);
    return -1;
}

const Landmark* FaceModel::landmark(const std::string& id) const
{
    for (const Landmark& l : landmarks)
        if (l.id == id)
            return &l;
    return nullptr;
}

FaceModel generateFace(const FaceOptions& options)
{
    detail::Anatomy anatomy = detail::makeAnatomy(options.variant);
    if (options.upperLipDip > 0.0f)
        anatomy.mouthDip = std::min(options.upperLipDip, 1.0f);
    const detail::SkinShape shape(anatomy);
    const std::size_t target = std::clamp<std::size_t>(options.targetVertices, 600, 50'000'000);

    FaceModel model;
    model.options = options;
    std::vector<RawLandmark> raw;
    const detail::SkinMesh skin = buildSurfaces(anatomy, shape, options, target, model, raw);
    const std::vector<std::uint8_t> skinFlags = skinVertexFlags(model.surfaces[detail::kSkin].positions, anatomy, skin);
    const std::vector<int> vertexOf = detail::assignLandmarkVertices(model.surfaces, raw, skinFlags);

    const HeadPlacement place(options, anatomy);
    placeSurfaces(place, options.normals, model.surfaces);
    model.landmarks = placedLandmarks(place, raw, vertexOf);
    return model;
}

}  // namespace fdp::facegen
