#pragma once

// Re-matching a .fdp against a model that may have been re-modelled since the file was written (thesis
// chapter 6.1). Every point and lip vertex is checked against the model:
//   - index valid and the vertex is at the stored position: Kept;
//   - the stored position is found at another vertex (vertices were added or surfaces reordered): Reindexed;
//   - index valid, the surface's vertex layout unchanged, but the vertex moved: PositionUpdated;
//   - neither: NeedsRepositioning (flagged; the artist must place it again).
// Nothing is changed silently: the report lists every item that is not Kept.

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
    Position oldPosition, newPosition;
};

struct LipMatch {
    bool upper = true;  // UL list, else LL
    int listIndex = 0;  // position in the file's list
    MatchOutcome outcome = MatchOutcome::Kept;
    int oldSurface = -1, oldVertex = -1;
    int newSurface = -1, newVertex = -1;
    Position oldPosition, newPosition;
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
