#pragma once

// Re-matching a .fdp against a model that may have been re-modelled since the file was written (thesis
// chapter 6.1). Every point and lip vertex is checked against the model:
//   - index valid and the vertex is at the stored position: Kept;
//   - the stored position is found at another vertex (vertices were added or surfaces reordered): Reindexed;
//   - index valid, the surface's vertex layout unchanged, but the vertex moved: PositionUpdated;
//   - neither: NeedsRepositioning (flagged; the artist must place it again).
// Nothing is changed silently: the report lists every item that is not Kept.
//
// How each case is told apart:
//   - Positions are looked up in a uniform grid over the model (vertex_grid.h), so 100k vertices and a few
//     hundred items take milliseconds, not a scan per item.
//   - Among several vertices at the stored position (an exporter's duplicated seam), the one chosen is on the
//     recorded surface (same name in the file's surface records; without records, same index), then one no
//     other item of its kind has taken (points, upper lip and lower lip each), then the one nearest the old
//     index plus the surface's index shift (the median shift of the unambiguous matches on that surface),
//     then the lowest surface.vertex. An item still at its vertex among such twins follows that shift too.
//   - "Layout unchanged" with surface records (FdpFile::surfaces): the record of the item's surface has the
//     current vertex count and name of the surface at that index. Without records (visage's files, the
//     thesis's): no item on that surface was re-indexed, at least one item with a position on it was kept,
//     and the vertex moved by less than 5% of the model's bounding-box diagonal. Both err towards flagging:
//     vertices appended at the end of a surface keep every index valid, yet with records the count differs,
//     so a moved point there is flagged rather than trusted.
//   - Position-only points (old format) are re-indexed when their position is found, else flagged. Lip
//     vertices without a position (old "UL s.v" form) are kept, their position filled in, when the index is
//     valid, else flagged. A vertex whose model position is not finite is never a match.

#include "fdp/fdp_file.h"
#include "fdp/model_geometry.h"

#include <string>
#include <vector>

namespace fdp {

enum class MatchOutcome { Kept, Reindexed, PositionUpdated, NeedsRepositioning };

std::string_view outcomeName(MatchOutcome outcome);  // "kept", "re-indexed", "position updated", "flagged"

struct PointMatch {
    FeaturePointId id;
    MatchOutcome outcome = MatchOutcome::Kept;
    int oldSurface = -1, oldVertex = -1;  // as in the file (-1 for a position-only point)
    int newSurface = -1, newVertex = -1;  // -1 when flagged
    Position oldPosition{}, newPosition{};
};

struct LipMatch {
    bool upper = true;  // UL list, else LL
    int listIndex = 0;  // position in the file's list
    MatchOutcome outcome = MatchOutcome::Kept;
    int oldSurface = -1, oldVertex = -1;
    int newSurface = -1, newVertex = -1;
    Position oldPosition{}, newPosition{};
};

struct RematchReport {
    std::vector<PointMatch> points;  // one per point of the file, catalogue order
    std::vector<LipMatch> lips;      // one per lip vertex of the file, upper then lower, list order

    int count(MatchOutcome outcome) const;  // points and lip vertices together
    bool anyChanged() const;                // anything not Kept
    bool anyFlagged() const;
    // "12 points kept, 3 re-indexed, 1 position updated, 2 need re-positioning (8.3, 2.2); lips: ..."
    std::string summary() const;
};

struct RematchOptions {
    // Two positions are "the same" within this distance. 0: automatic, 1e-5 of the model's bounding-box
    // diagonal (float noise of an exporter writing 6 significant digits stays inside it).
    float tolerance = 0.0f;
};

struct RematchResult {
    // The file with every Reindexed/PositionUpdated item changed. A flagged point keeps its old position and
    // becomes position-only (vertex -1, the old format's "needs re-indexing"); a flagged lip vertex is removed
    // from its list. Everything else (header, comments, unknown ids) as read.
    FdpFile file;
    RematchReport report;
};

RematchResult rematch(const FdpFile& file, const ModelGeometry& model, const RematchOptions& options = {});

}  // namespace fdp
