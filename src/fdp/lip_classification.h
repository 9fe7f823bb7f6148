#pragma once

// Which vertices around the mouth belong to the upper lip and which to the lower (issue 5, thesis chapters 2.8
// and 6.2). FMC moves the two lips in opposite directions and decides by a base line through the inner lip
// corners; a vertex of the upper lip that dips below that line (thesis figure 2.6) would tear the mouth. This
// classifies every vertex of the lip region twice, by FMC's rule and by the editor's own estimate (the inner lip
// contours plus the mesh's connectivity), so the artist sees the doubtful ones and decides; then it turns the
// result into the .fdp file's NUL/UL and NLL/LL lists and back. Method, margins and pictures:
// docs/lip-classification.md. Plain C++20 + GLM; callable from any thread (no shared state).

#include "fdp/fdp_file.h"
#include "fdp/feature_points.h"
#include "fdp/model_geometry.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fdp {

enum class Lip : std::uint8_t { Upper, Lower };

std::string_view lipName(Lip lip);  // "upper", "lower"

// The points the classification itself needs: 2.2-2.10, 8.1-8.8 and 9.15.
std::span<const FeaturePointId> lipModeRequiredPoints();

struct LipAdmission {
    std::vector<FeaturePointId> missing;   // required and not defined, catalogue order
    std::vector<FeaturePointId> offModel;  // defined, but position-only or on a vertex the model lacks
    // Empty when lip mode may open; else one paragraph for the artist naming every point above, or saying why
    // the points cannot carry a face frame (lip corners on one spot, 9.15 on the corner line, 2.10 above it).
    std::string message;

    bool admitted() const { return message.empty(); }
};

// Whether lip mode may open. `alsoRequired`: further points the caller's profile requires (the thesis wants the
// whole required set); they are checked for being defined and on the model like the classification's own.
LipAdmission checkLipAdmission(const FdpFile& file, const ModelGeometry& model,
                               std::span<const FeaturePointId> alsoRequired = {});

// The frame the lips are judged in: x from the right outer lip corner to the left one (8.4 to 8.3), y towards the
// bottom of the nose (9.15) made orthogonal to x, z = x cross y (towards the viewer of the neutral face). The
// origin is the middle of the outer corners. All four are unit; coordinates in model units.
struct LipFrame {
    glm::vec3 origin{0.0f}, x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
    float mouthWidth = 0.0f;  // |8.3 - 8.4|; the margins are fractions of it

    glm::vec2 project(const glm::vec3& p) const;  // (x, y) of p in the frame
    float depth(const glm::vec3& p) const;        // z of p in the frame
};

struct LipOptions {
    // The region's box (corners across, 9.15 to 2.10 down) is widened on every side by this fraction of the
    // mouth width, so the corners' own vertices and the skin just beyond them are judged too.
    float regionMargin = 0.15f;
    // A vertex further behind the deepest lip point (2.2-2.9, 8.1-8.8) than this fraction of the mouth width is
    // not in the region: the back of the head and the depth of the mouth are not lips.
    float depthMargin = 0.3f;
    // Distances over the mesh to the two contours that differ by less than this fraction of the mouth width do
    // not decide: the side of the mouth line does, and between the inner corners (along the base line) the
    // vertex is ambiguous. Beyond the corners such a tie is cheek skin that either lip may take.
    float ambiguityMargin = 0.03f;
    // Within this fraction of the mouth width of an inner corner (2.4, 2.5) the lips meet in every mesh, so
    // distances over the mesh cannot tell them apart: there a vertex takes the side of the mouth line (continued
    // along the base line beyond the corner), and one within ambiguityMargin of that line is ambiguous. The
    // distances are measured around these zones.
    float cornerZone = 0.1f;
};

struct LipVertexClass {
    int surface = 0;
    int vertex = 0;
    Lip byFmcRule = Lip::Upper;  // above (or on) the line through 2.5 and 2.4: upper; below: lower
    // The editor's estimate: the contour nearer over the mesh; at a corner, on a tie or when neither contour is
    // reached, the side of the mouth line (continued along the base line beyond the corners).
    Lip estimate = Lip::Upper;
    bool ambiguous = false;  // the estimate cannot decide (see LipOptions::ambiguityMargin, unreached)
    // Distance over the region's mesh edges to the nearest vertex of the upper (2.6, 2.2, 2.7) and of the lower
    // (2.8, 2.3, 2.9) inner contour; infinity when no path stays in the region without crossing the mouth.
    float upperDistance = 0.0f;
    float lowerDistance = 0.0f;

    bool doubtful() const { return ambiguous || estimate != byFmcRule; }
};

struct LipClassification {
    LipFrame frame;
    LipOptions options;
    std::vector<int> surfaces;  // the surfaces carrying lip points, ascending; the region lies on them
    // True when the mesh joins the lips across the mouth opening (welded by the exporter, or a bridged slit):
    // then an edge crossing the mouth line (the middle between the two inner contours, in the frame's
    // projection) is not walked. False for lips cut apart, where the mesh's own edges already keep them apart.
    bool lipsJoinedAcrossOpening = false;
    // In the frame's projection: the inner contours from corner 2.4 to corner 2.5, and the mouth line between them.
    std::array<glm::vec2, 5> upperContour{}, lowerContour{}, mouthLine{};
    std::array<glm::vec2, 2> baseLine{};  // 2.5, 2.4
    // Every region vertex, ordered by surface then vertex.
    std::vector<LipVertexClass> vertices;

    int indexOf(int surface, int vertex) const;  // into `vertices`, or -1 when the vertex is not in the region
    int doubtfulCount() const;
};

struct LipClassificationResult {
    LipAdmission admission;
    std::optional<LipClassification> classification;  // present exactly when admission.admitted()
};

// Classifies the lip region of `model` from the points of `file` (their model positions; the file's own
// coordinates are not used). Never throws; without admission the result says why and has no classification.
// About 10 ms for a region of 10k vertices.
LipClassificationResult classifyLips(const FdpFile& file, const ModelGeometry& model, const LipOptions& options = {});

// The artist's decision per region vertex, parallel to LipClassification::vertices.
using LipAssignment = std::vector<Lip>;

// Every vertex at its estimate: what lip mode starts with.
LipAssignment estimatedAssignment(const LipClassification& classification);

struct RestoredLipAssignment {
    LipAssignment assignment;  // the lists' class where they name a region vertex, else the estimate
    int fromFile = 0;          // region vertices the lists gave a class
    int inBothLists = 0;       // region vertices in UL and in LL: left at the estimate
    // List entries naming no region vertex (another tolerance, a hand-made list): kept as they are by
    // storeLipAssignment.
    std::vector<LipVertex> outsideUpper, outsideLower;
};

// Reopening a file: the assignment its NUL/UL and NLL/LL lists describe. Entries are matched by surface.vertex
// (re-match the file first when the model may have changed).
RestoredLipAssignment restoreLipAssignment(const LipClassification& classification, const FdpFile& file);

// Replaces file.upperLip and file.lowerLip with every region vertex under its assigned lip (ordered by surface,
// then vertex; each with its model position and its own surface.vertex), followed by the entries the file's lists
// already had for vertices outside the region, in their order. `assignment` must be parallel to the
// classification's vertices (a shorter one fills in the estimates). Why the whole region and not only the
// doubtful vertices: docs/lip-classification.md, "What the file stores".
void storeLipAssignment(const LipClassification& classification, const LipAssignment& assignment,
                        const ModelGeometry& model, FdpFile& file);

}  // namespace fdp
