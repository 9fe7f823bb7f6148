#pragma once

#include "fdp/fdp_file.h"
#include "fdp/profile.h"
#include "fdp/rematch.h"
#include "fdp/vertex_ref.h"
#include "loaded_model.h"

#include <QObject>
#include <QString>
#include <QStringList>

#include <memory>
#include <optional>
#include <vector>

class QUndoStack;

namespace fdp {

class LipSession;

// One point of a batch to define: `id` on `vertex`.
struct PointDefinition {
    FeaturePointId id;
    VertexRef vertex;
};

// How a feature point stands, most urgent first.
enum class PointState {
    NeedsAttention,  // flagged by re-matching (or placed on a vertex the model no longer has)
    Changed,         // differs from the file as last saved or opened
    Defined,
    Undefined,
};

// The one place where the work lives: the model being edited with its textures and which surfaces are shown,
// the feature points with the lip sets, the current point, the candidate vertex, what changed since the last
// save, and the undo stack. Views ask it and listen to it; they never keep their own copy.
//
// Every edit of the points is a command on undoStack(). The current point, the candidate, the step order and
// the profile are not edits: not undoable, not saved in the .fdp.
class Document : public QObject {
    Q_OBJECT
public:
    explicit Document(QObject* parent = nullptr);
    ~Document() override;

    // --- the model ---------------------------------------------------------------------------------------
    // Replaces the model (null: no model) and starts a new, empty point set with no file. Emits sceneReplaced
    // then pointsReset.
    void setModel(std::shared_ptr<const LoadedModel> model);
    // Live reload: replaces the model by `model`, a new read of the same files, keeping the points file, the
    // saved state, the current point (unless a point is flagged: the first flagged one becomes current), and
    // which surfaces are hidden or isolated (matched by name); views keep
    // their camera (isReloading()). The points and lip lists are
    // re-matched against the new model (thesis 6.1) in one undo command ("Re-match points to the reloaded
    // model") whose undo gives back the points as they were; the commands before it are dropped, since their
    // vertex numbers (and lip mode's region) belong to the model read before. Returns the re-match report, also
    // kept as lastRematch(). Without a model, does nothing and returns an empty report.
    RematchReport reloadModel(std::shared_ptr<const LoadedModel> model);
    // True while reloadModel, or the undo or redo of its re-match, emits its signals: views keep their camera, and
    // lip mode stays on and classifies the new lips once, at pointsReset, instead of once per point.
    bool isReloading() const { return m_reloading; }
    const LoadedModel* model() const { return m_model.get(); }
    std::shared_ptr<const LoadedModel> sharedModel() const { return m_model; }
    const vrml::Scene* scene() const { return m_model ? &m_model->scene : nullptr; }
    QString path() const;
    int surfaceCount() const;
    // The world position of a vertex; nullopt when the model has no such vertex.
    std::optional<Position> vertexPosition(VertexRef vertex) const;

    // Which surfaces are drawn and pickable. Isolating one shows only it (the tongue behind the lips);
    // isolating -1 returns to the hidden set. Not an edit: not undoable, not saved.
    int isolatedSurface() const { return m_isolated; }
    void setIsolatedSurface(int surface);
    bool isSurfaceHidden(int surface) const;
    void setSurfaceHidden(int surface, bool hidden);
    void showAllSurfaces();
    const std::vector<bool>& hiddenSurfaces() const { return m_hidden; }
    bool isSurfaceVisible(int surface) const;

    // --- the points file ---------------------------------------------------------------------------------
    // `face.wrl`, `face.wrl.gz`, `face.wrz` -> `face.fdp` in the same folder.
    static QString defaultPointsPath(const QString& modelPath);
    // The reverse, for `fdpedit face.fdp`: the model the header names (its file name, looked for beside the
    // .fdp, as written or with a model suffix), else a model with the .fdp's own base name and a model suffix.
    // Empty when there is none.
    static QString modelForPoints(const QString& pointsPath);

    // Reads `path` and re-matches it against the model (thesis 6.1). On success the points are replaced, the
    // undo stack is cleared, `pointsPath()` becomes `path` and what re-matching changed shows as Changed (the
    // document is then modified); flagged points show as NeedsAttention and the first of them becomes current.
    // The reader's diagnostics and the re-match report stay available until the next open. Returns false and
    // sets `error` (and changes nothing) when the file cannot be read at all.
    bool openPoints(const QString& path, QString* error);
    const std::vector<FdpDiagnostic>& lastReadDiagnostics() const { return m_readDiagnostics; }
    const RematchReport& lastRematch() const { return m_rematch; }

    // Writes the points atomically (a failed save leaves the old file as it was) and makes this the saved
    // state: nothing is Changed, the undo stack is clean. Flagged points are written position-only, so any
    // reader knows they need re-indexing. Returns false and sets `error` on failure; the document is unchanged.
    bool savePoints(const QString& path, QString* error);
    // Puts recovered points in (an autosave after a crash, autosave.h): `points` become the set, `pointsPath`
    // the points path, and the saved state is what that file holds on disk now (nothing when it does not exist
    // or cannot be read), so the recovered edits show as Changed and the document is modified. Clears the undo
    // stack. Returns false and changes nothing when there is no model.
    bool restorePoints(FdpFile points, const QString& pointsPath);
    // Where the points were read from or last saved to; empty for a new set.
    QString pointsPath() const { return m_pointsPath; }
    // Whether the points differ from the last save or open (re-matching changes count as differences).
    bool isModified() const;

    // --- the points --------------------------------------------------------------------------------------
    // The point set as it would be saved now.
    const FdpFile& points() const { return m_points; }
    const FeaturePoint* point(FeaturePointId id) const { return m_points.find(id); }
    PointState pointState(FeaturePointId id) const;
    bool isChangedSinceSave(FeaturePointId id) const;
    // Defined but on no vertex of the model: flagged by re-matching (written position-only) or out of range.
    bool needsAttention(FeaturePointId id) const;
    // Ids of points changed since the save or open, catalogue order.
    std::vector<FeaturePointId> changedPoints() const;
    // The point defined on `vertex`, if any (the first in catalogue order).
    std::optional<FeaturePointId> pointAt(VertexRef vertex) const;

    // Undoable edits. definePoint puts `id` on `vertex` (ignored when the model has no such vertex or the
    // point is already there); clearPoint undefines it (ignored when undefined).
    void definePoint(FeaturePointId id, VertexRef vertex);
    void clearPoint(FeaturePointId id);
    // Defines a batch of points as ONE undo command named `text` (accept all suggestions, mirror a side): each
    // definition is ignored as definePoint would ignore it, a later one for the same id wins. Undo restores
    // every point as it was, redo defines them again; each makes its point current in turn, so the last point
    // defined is current afterwards. Pushes nothing and returns false when no definition changes a point.
    bool definePoints(const std::vector<PointDefinition>& batch, const QString& text);
    QUndoStack* undoStack() const { return m_undo; }

    // Lip mode: the classification of the lip region and the artist's assignment (lip_session.h).
    LipSession* lips() const { return m_lips; }

    // --- the workflow ------------------------------------------------------------------------------------
    // The point being placed. Always a catalogue id; starts at the first point of the step order.
    FeaturePointId currentPoint() const { return m_current; }
    void setCurrentPoint(FeaturePointId id);

    // The vertex picked for the current point but not yet accepted. Changing the current point drops it.
    std::optional<VertexRef> candidate() const { return m_candidate; }
    void setCandidate(VertexRef vertex);
    void clearCandidate();
    // Defines the current point on the candidate (one undo command) and moves to the next undefined required
    // point in step order (or stays when every required point is defined). False when there is no candidate.
    bool acceptCandidate();

    // The order Next/Previous walk: standard catalogue order of the 84 points, or the artist's own (chapter
    // 8.3; ids not in the catalogue are dropped, missing standard points are appended in catalogue order).
    const std::vector<FeaturePointId>& stepOrder() const { return m_order; }
    void setStepOrder(std::vector<FeaturePointId> order);
    static std::vector<FeaturePointId> standardOrder();
    // Steps along the order, wrapping around.
    void goToNext();
    void goToPrevious();
    // The next point after the current one in step order that is required and undefined or needs attention;
    // nullopt when there is none.
    std::optional<FeaturePointId> nextOpenPoint() const;

    // The required set: validation, progress and lip-mode admission use it.
    const PointProfile& profile() const { return m_profile; }
    void setProfile(PointProfile profile);
    int requiredCount() const { return int(m_profile.required.size()); }
    int requiredDefinedCount() const;

signals:
    void sceneReplaced();
    void visibilityChanged();
    // Everything about the points may have changed (new model, file opened).
    void pointsReset();
    // One point was defined, redefined or cleared (by an edit, undo or redo).
    void pointChanged(fdp::FeaturePointId id);
    void currentPointChanged(fdp::FeaturePointId id);
    void candidateChanged();
    void modifiedChanged(bool modified);
    void pointsPathChanged(const QString& path);
    void profileChanged();
    void stepOrderChanged();
    void lipListsChanged();

private:
    friend class SetPointsCommand;
    friend class LipAssignmentCommand;
    friend class ReplacePointsCommand;
    // Replaces the points and lip lists at once without touching the undo stack; emits pointChanged for each point
    // that differs, lipListsChanged when the lists do, then pointsReset, all while isReloading().
    void applyPointSet(const FdpFile& points);
    void keepVisibilityByName(const vrml::Scene& before, const vrml::Scene& after);
    // Replaces the NUL/UL and NLL/LL lists without touching the undo stack. Emits lipListsChanged.
    void applyLipLists(std::vector<LipVertex> upper, std::vector<LipVertex> lower);
    // Applies a point's new value (nullopt: undefined) without touching the undo stack.
    void applyPoint(FeaturePointId id, const std::optional<FeaturePoint>& value);
    // The point `id` would be on `vertex`; nullopt when the model has no such vertex or the catalogue no such id.
    std::optional<FeaturePoint> pointOn(FeaturePointId id, VertexRef vertex) const;
    void resetPoints(FdpFile points, FdpFile saved);
    void updateModified();

    std::shared_ptr<const LoadedModel> m_model;
    std::vector<bool> m_hidden;
    int m_isolated = -1;
    bool m_reloading = false;

    FdpFile m_points;  // now
    FdpFile m_saved;   // as last saved or opened (before re-matching)
    QString m_pointsPath;
    std::vector<FdpDiagnostic> m_readDiagnostics;
    RematchReport m_rematch;
    bool m_modified = false;
    bool m_openDroppedLines = false;  // the file as opened had lines the reader could not use
    QUndoStack* m_undo;
    LipSession* m_lips;

    FeaturePointId m_current;
    std::optional<VertexRef> m_candidate;
    std::vector<FeaturePointId> m_order;
    PointProfile m_profile;
};

}  // namespace fdp
