#pragma once

// A procedural human head, built in memory the way an artist's export is laid out: separate surfaces for the
// skin (with ears), the eyes, the teeth, the tongue and a short-hair cap, with the upper and lower lips cut apart
// along the mouth line, and all 84 MPEG-4 feature points placed on it. Tests,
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
    // Vertices over all surfaces together; the result lands within a few percent of it (at least about 900: the
    // smallest target, 600, still gives every part and point).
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
    // Lowers the middle of the mouth, both lips and their inner contours, by this much (centimetres of the head at
    // scale 1, whose lips are about 1 cm high; clamped to [0, 1]), fading to nothing at the inner lip corners and
    // a few millimetres above and below the mouth line: the upper lip then dips below the line through the
    // corners, as in thesis figure 2.6, and FMC's lip rule misclassifies it. 0 (the default) is the face as before.
    float upperLipDip = 0.0f;
    // When set, the eyeballs carry an ImageTexture with this url: an iris (irisImage()) centred on the gaze by
    // their planar texture coordinates. Needs texCoords. Written relative to the model, beside it.
    std::string eyeTextureUrl;
};

struct FaceSurface {
    std::string name;  // "Skin", "LeftEye", "RightEye", "UpperTeeth", "LowerTeeth", "Tongue", "Hair"
    // The skin's ears are connected components of their own at the end of its vertex list, their roots buried in
    // the side of the head.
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
    std::string textureUrl;  // an ImageTexture url, empty for none
    bool closed = false;     // every edge shared by two faces (written as solid TRUE)
};

// An MPEG-4 feature point as the generator placed it: all 84 (groups 2 to 11), each on a vertex of its own,
// which the generator moves exactly onto the point (so `vertex` lies on `position` to the file's 6 significant
// digits, at every density, variant, pose and scale). 3.5/3.6 are on the eyeballs, group 6 on the tongue,
// 9.8-9.11 on the teeth, 11.5 on the hair (straight above 11.4), the rest on the skin; the brows are where they
// would be on this browless head, 11.1-11.3 on the skin just in front of the hair's edge.
// 7.1, the top of the spine (the pose pivot, Anatomy::spineTop), lies inside the neck, where no surface is; a .fdp
// point needs a vertex, so 7.1 is the skin vertex straight behind it: the back of the neck on the midline at the
// spine top's height. Its y is the pivot's; its z is the neck's back, not the pivot's.
struct Landmark {
    std::string id;      // MPEG-4 feature point, "8.3"
    glm::vec3 position;  // the point on the construction, world space (after scale and pose)
    int surface = 0;     // index into FaceModel::surfaces
    int vertex = 0;      // the vertex of that surface placed on `position`, used by no other landmark
};

// What a skin vertex belongs to, as the generator built it (FaceModel::skinParts): the face's motion
// (facegen/face_motion.h) moves each lip by it, and tests tell the lips apart by it.
enum class SkinPart : std::uint8_t {
    Upper,      // above the mouth line, the upper lip's copy of the mouth cut included (the whole head above it)
    Lower,      // below it, the lower lip's copy of the cut included
    MouthLine,  // on the mouth line's row outside the cut: the inner lip corners and on out to the cheeks
    LeftEar,    // the ear at +x, a connected component of its own
    RightEar,
};

struct FaceModel {
    FaceOptions options;  // what generateFace was given
    // Skin 0, LeftEye 1, RightEye 2, UpperTeeth 3, LowerTeeth 4, Tongue 5, Hair 6. Positions are already rounded
    // as writeVrml writes them: a reader of the file gets exactly these floats.
    std::vector<FaceSurface> surfaces;
    std::vector<Landmark> landmarks;  // sorted by group, then index ("2.1", "2.2", ..., "2.10", ...)
    std::vector<SkinPart> skinParts;  // one per vertex of the skin (surface 0)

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

// An eye's texture: a hazel iris with radial fibres and a dark limbal ring around a black pupil on white,
// `size` pixels square, RGBA8, rows top to bottom. The iris fills the disc of radius 0.2 around the centre,
// where buildEye's planar coordinates put the cornea. The same pixels every time.
struct IrisImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;
};
IrisImage irisImage(int size = 256);

}  // namespace fdp::facegen
