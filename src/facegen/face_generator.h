#pragma once

// A procedural human head, built in memory the way an artist's export is laid out: separate surfaces for the
// skin, the eyes, the teeth and the tongue, with the upper and lower lips cut apart along the mouth line. Tests,
// benchmarks and demos use it instead of shipping large models. Plain C++20 + GLM, no Qt.
//
// Axes follow the MPEG-4 neutral face: y up, gaze along +z, and the face's own left at +x.

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace fdp::facegen {

struct FaceOptions {
    // Vertices over all surfaces together; the result lands within a few percent of it (at least ~600).
    std::size_t targetVertices = 12000;
    // 0 is the reference face. Any other value changes face width and height, nose length, mouth width, eye
    // spacing and jaw width by up to about 15%, the same way every time for the same value.
    int variant = 0;
    // The head (chin to crown) is about 0.25 * scale model units tall.
    float scale = 1.0f;
    // Head pose in degrees, applied to every surface and landmark as a rotation about x, then y, then z (fixed
    // axes), around the top of the spine (MPEG-4 point 7.1).
    glm::vec3 rotationDegrees{0.0f};
    bool normals = true;    // false: FaceSurface::normals stays empty
    bool texCoords = true;  // false: FaceSurface::texCoords and texCoordFaces stay empty
};

struct FaceSurface {
    std::string name;  // "Skin", "LeftEye", "RightEye", "UpperTeeth", "LowerTeeth", "Tongue"
    // On the skin, the mouth line between the inner lip corners has two vertices per point, one for each lip
    // (about 1 mm apart at the middle, where the lips part slightly), so no face joins the lips.
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;  // one per position, unit length
    std::vector<glm::vec2> texCoords;
    // Polygons over `positions` (quads where natural, triangles at poles, convex caps), counter-clockwise seen
    // from outside.
    std::vector<std::vector<std::uint32_t>> faces;
    // Texture coordinate indices, corner for corner like `faces`. Empty means `texCoords` is indexed by
    // `faces` (one texture coordinate per position). The skin uses it for its cylindrical unwrap, whose seam
    // at the back of the head shares positions but not texture coordinates.
    std::vector<std::vector<std::uint32_t>> texCoordFaces;
    glm::vec3 diffuseColor{0.8f};
    bool closed = false;  // every edge shared by two faces (written as solid TRUE)
};

// An MPEG-4 feature point as the generator placed it. generateFace places 2.1-2.14, 3.1-3.14, 4.1-4.6,
// 5.1-5.4, 6.1-6.4 (tongue), 8.1-8.10, 9.1-9.15 (9.8-9.11 on the teeth), 11.1-11.4 and 11.6; not group 10 (the
// head has no ears), 7.1 (inside the neck, on no surface) or 11.5 (no hair). Brows and hair line are where they
// would be on this bald head.
struct Landmark {
    std::string id;      // MPEG-4 feature point, "8.3"
    glm::vec3 position;  // the exact point on the construction, world space (after scale and pose)
    int surface = 0;     // index into FaceModel::surfaces
    int vertex = 0;      // the vertex of that surface nearest to `position`
};

struct FaceModel {
    FaceOptions options;  // what generateFace was given
    std::vector<FaceSurface> surfaces;
    std::vector<Landmark> landmarks;  // sorted by group, then index ("2.1", "2.2", ..., "2.10", ...)

    std::size_t vertexCount() const;
    // The surface with that name, or -1.
    int surfaceIndex(const std::string& name) const;
    // The landmark with that id, or nullptr.
    const Landmark* landmark(const std::string& id) const;
};

// Builds the face. Deterministic: equal options give bit-identical models (whatever the core count). Never fails;
// options out of range are clamped (a tiny target still gives a coarse but complete head; a scale that is not
// positive counts as 1). Safe to call from several threads at once; big models use a few threads internally.
// About 0.3 s for 12k vertices, 4 s for 1M.
FaceModel generateFace(const FaceOptions& options);

// Writes the model as VRML97 text in the style of a 3ds Max / Maya export: a DEF'd Transform per surface holding
// a Shape with Material and an IndexedFaceSet (coord, coordIndex, normal + normalIndex, texCoord +
// texCoordIndex, creaseAngle), numbers with 6 significant digits as printf("%g") writes them. The second line is
// generatorStamp(model.options). About a second for a million vertices (245 MB); errors show in the stream's
// state.
void writeVrml(const FaceModel& model, std::ostream& out);

// writeVrml into a file, through a temporary name renamed into place, so an interrupted write never leaves a
// truncated file at `path`. Returns false and sets *error (when given) if the file cannot be written.
bool writeVrmlFile(const FaceModel& model, const std::string& path, std::string* error = nullptr);

// A one-line comment ("# fdp facegen ...") naming the generator version and the options; writeVrml writes it as
// the file's second line, so a cache of generated files can tell whether a file on disk is current.
std::string generatorStamp(const FaceOptions& options);

}  // namespace fdp::facegen
