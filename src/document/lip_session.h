#pragma once

#include "fdp/lip_classification.h"
#include "fdp/vertex_ref.h"

#include <QObject>
#include <QString>

#include <optional>
#include <utility>
#include <vector>

namespace fdp {

class Document;

// Lip mode's state, owned by the Document (thesis 4.3.2: "when in lip editing mode the document contains the
// list of upper, lower and ambiguous vertices"): the classification of the lip region, the artist's assignment,
// which doubtful vertices the artist has decided, and the selection. Assignments are undo commands on the
// document's stack and are written into the points' NUL/UL and NLL/LL lists at once, so saving saves them.
class LipSession : public QObject {
    Q_OBJECT
public:
    explicit LipSession(Document* document);

    // Whether lip mode may open now, with the message naming what is missing (the active profile's required
    // points count too, as the thesis says).
    LipAdmission admission() const;
    // Classifies the region and starts from the lists the points already have (a reopened file), else from the
    // editor's estimate; when that changes the lists, one undo command writes them. False with `message` when
    // not admitted.
    bool enter(QString* message);
    void leave();
    bool isActive() const { return m_active; }

    const LipClassification* classification() const { return m_classification ? &*m_classification : nullptr; }
    const LipAssignment& assignment() const { return m_assignment; }
    // A doubtful vertex the artist has not assigned yet in this session (drawn as doubtful).
    bool isUndecided(int regionIndex) const;
    int count(Lip lip) const;
    int doubtfulCount() const;
    int undecidedCount() const;
    // Region indices (into classification()->vertices) of model vertices; vertices outside the region are skipped.
    std::vector<int> regionIndicesOf(const std::vector<VertexRef>& vertices) const;

    // The selection (region indices, ascending). Not an edit.
    const std::vector<int>& selection() const { return m_selection; }
    void setSelection(std::vector<int> regionIndices);
    void addToSelection(const std::vector<int>& regionIndices);
    void toggleSelected(int regionIndex);
    void selectUndecided();

    // Puts the region vertices on `lip` and marks them decided: one undo command ("Assign 12 vertices to the
    // upper lip"); nothing when none would change.
    void assign(const std::vector<int>& regionIndices, Lip lip);

signals:
    void activeChanged(bool active);
    // The assignment or the classification changed (an edit, undo, redo, entering).
    void assignmentChanged();
    void selectionChanged();

private:
    friend class LipAssignmentCommand;
    struct State {
        LipAssignment assignment;
        std::vector<bool> decided;
    };
    void apply(const State& state);
    void reclassify();
    void clear();

    Document* m_document;
    bool m_active = false;
    std::optional<LipClassification> m_classification;
    LipAssignment m_assignment;
    std::vector<bool> m_decided;  // parallel to the region
    std::vector<int> m_selection;
};

}  // namespace fdp
