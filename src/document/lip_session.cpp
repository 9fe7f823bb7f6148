#include "lip_session.h"

#include "commands/lip_commands.h"
#include "document.h"

#include <QUndoStack>

#include <algorithm>

namespace fdp {

namespace {

std::vector<FeaturePointId> requiredIds(const Document& document) { return document.profile().required; }

}  // namespace

LipSession::LipSession(Document* document) : QObject(document), m_document(document)
{
    // A live reload keeps lip mode on: the new lips are classified once its points are re-matched.
    connect(document, &Document::pointsReset, this, [this] {
        if (m_active && m_document->isReloading())
            reclassify();
        else
            clear();
    });
    connect(document, &Document::sceneReplaced, this, [this] {
        if (!(m_active && m_document->isReloading()))
            clear();
    });
    connect(document, &Document::pointChanged, this, [this] {
        if (m_active && !m_document->isReloading())
            reclassify();
    });
}

LipAdmission LipSession::admission() const
{
    if (!m_document->scene()) {
        LipAdmission none;
        none.message = tr("Open a model first.").toStdString();
        return none;
    }
    const std::vector<FeaturePointId> required = requiredIds(*m_document);
    return checkLipAdmission(m_document->points(), geometryOf(*m_document->scene()), required);
}

bool LipSession::enter(QString* message)
{
    const LipAdmission admitted = admission();
    if (!admitted.admitted()) {
        if (message)
            *message = QString::fromStdString(admitted.message);
        return false;
    }
    reclassify();
    if (!m_classification) {
        if (message)
            *message = tr("The lip region could not be classified.");
        return false;
    }
    m_active = true;
    // A file without lists (or with lists from another region) gets the estimate written in, as one edit.
    FdpFile stored = m_document->points();
    storeLipAssignment(*m_classification, m_assignment, geometryOf(*m_document->scene()), stored);
    if (stored.upperLip != m_document->points().upperLip || stored.lowerLip != m_document->points().lowerLip) {
        const State state{m_assignment, m_decided};
        m_document->undoStack()->push(new LipAssignmentCommand(
            this, tr("Classify the lips"), state, state, {m_document->points().upperLip, m_document->points().lowerLip},
            {stored.upperLip, stored.lowerLip}));
    }
    emit activeChanged(true);
    emit assignmentChanged();
    return true;
}

void LipSession::leave()
{
    if (!m_active)
        return;
    m_active = false;
    m_selection.clear();
    emit selectionChanged();
    emit activeChanged(false);
}

void LipSession::clear()
{
    const bool wasActive = m_active;
    m_active = false;
    m_classification.reset();
    m_assignment.clear();
    m_decided.clear();
    m_selection.clear();
    if (wasActive)
        emit activeChanged(false);
    emit selectionChanged();
    emit assignmentChanged();
}

void LipSession::reclassify()
{
    if (!m_document->scene())
        return;
    LipClassificationResult result = classifyLips(m_document->points(), geometryOf(*m_document->scene()));
    if (!result.classification) {
        clear();
        return;
    }
    m_classification = std::move(result.classification);
    const RestoredLipAssignment restored = restoreLipAssignment(*m_classification, m_document->points());
    m_assignment = restored.assignment;
    // A doubtful vertex the lists put away from the estimate was decided by the artist in an earlier session.
    const LipAssignment estimate = estimatedAssignment(*m_classification);
    m_decided.assign(m_assignment.size(), false);
    for (std::size_t i = 0; i < m_assignment.size(); ++i)
        m_decided[i] = m_assignment[i] != estimate[i];
    m_selection.clear();
    emit selectionChanged();
    emit assignmentChanged();
}

bool LipSession::isUndecided(int i) const
{
    return m_classification && i >= 0 && std::size_t(i) < m_classification->vertices.size() &&
           m_classification->vertices[std::size_t(i)].doubtful() && !m_decided[std::size_t(i)];
}

int LipSession::count(Lip lip) const { return int(std::count(m_assignment.begin(), m_assignment.end(), lip)); }

int LipSession::doubtfulCount() const { return m_classification ? m_classification->doubtfulCount() : 0; }

int LipSession::undecidedCount() const
{
    int n = 0;
    for (std::size_t i = 0; i < m_assignment.size(); ++i)
        n += isUndecided(int(i));
    return n;
}

std::vector<int> LipSession::regionIndicesOf(const std::vector<VertexRef>& vertices) const
{
    std::vector<int> indices;
    if (!m_classification)
        return indices;
    for (const auto& [surface, vertex] : vertices)
        if (const int i = m_classification->indexOf(surface, vertex); i >= 0)
            indices.push_back(i);
    std::sort(indices.begin(), indices.end());
    indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
    return indices;
}

void LipSession::setSelection(std::vector<int> regionIndices)
{
    const int size = m_classification ? int(m_classification->vertices.size()) : 0;
    std::erase_if(regionIndices, [size](int i) { return i < 0 || i >= size; });
    std::sort(regionIndices.begin(), regionIndices.end());
    regionIndices.erase(std::unique(regionIndices.begin(), regionIndices.end()), regionIndices.end());
    if (regionIndices == m_selection)
        return;
    m_selection = std::move(regionIndices);
    emit selectionChanged();
}

void LipSession::addToSelection(const std::vector<int>& regionIndices)
{
    std::vector<int> merged = m_selection;
    merged.insert(merged.end(), regionIndices.begin(), regionIndices.end());
    setSelection(std::move(merged));
}

void LipSession::toggleSelected(int regionIndex)
{
    std::vector<int> next = m_selection;
    const auto it = std::lower_bound(next.begin(), next.end(), regionIndex);
    if (it != next.end() && *it == regionIndex)
        next.erase(it);
    else
        next.insert(it, regionIndex);
    setSelection(std::move(next));
}

void LipSession::selectUndecided()
{
    std::vector<int> undecided;
    for (std::size_t i = 0; i < m_assignment.size(); ++i)
        if (isUndecided(int(i)))
            undecided.push_back(int(i));
    setSelection(std::move(undecided));
}

void LipSession::assign(const std::vector<int>& regionIndices, Lip lip)
{
    if (!m_classification || !m_active)
        return;
    State after{m_assignment, m_decided};
    int changed = 0;
    for (int i : regionIndices) {
        if (i < 0 || std::size_t(i) >= after.assignment.size())
            continue;
        if (after.assignment[std::size_t(i)] != lip || !after.decided[std::size_t(i)])
            ++changed;
        after.assignment[std::size_t(i)] = lip;
        after.decided[std::size_t(i)] = true;
    }
    if (changed == 0)
        return;
    FdpFile stored = m_document->points();
    storeLipAssignment(*m_classification, after.assignment, geometryOf(*m_document->scene()), stored);
    const QString where = lip == Lip::Upper ? tr("the upper lip") : tr("the lower lip");
    const QString text =
        changed == 1 ? tr("Assign a vertex to %1").arg(where) : tr("Assign %1 vertices to %2").arg(changed).arg(where);
    m_document->undoStack()->push(new LipAssignmentCommand(
        this, text, State{m_assignment, m_decided}, std::move(after),
        {m_document->points().upperLip, m_document->points().lowerLip}, {stored.upperLip, stored.lowerLip}));
}

void LipSession::apply(const State& state)
{
    // An undo after the region changed (the points moved since) cannot restore a per-vertex state that no
    // longer lines up; the lists, which the document holds, are restored either way.
    if (m_classification && state.assignment.size() == m_classification->vertices.size()) {
        m_assignment = state.assignment;
        m_decided = state.decided;
    } else if (m_classification) {
        m_assignment = restoreLipAssignment(*m_classification, m_document->points()).assignment;
    }
    emit assignmentChanged();
}

}  // namespace fdp
