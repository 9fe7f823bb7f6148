#include "lip_mode_controller.h"

#include "editor_actions.h"

#include "document/document.h"
#include "document/lip_session.h"
#include "views/viewport_widget.h"

#include <QAction>
#include <QDockWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QUndoStack>

namespace fdp {

LipModeController::LipModeController(Document* document, ViewportWidget* view, const EditorActions& actions,
                                     QDockWidget* guideDock, QDockWidget* lipDock, QWidget* window)
    : QObject(window), m_document(document), m_view(view), m_actions(actions), m_guideDock(guideDock),
      m_lipDock(lipDock), m_window(window)
{
    LipSession* lips = document->lips();
    connect(lips, &LipSession::activeChanged, this, &LipModeController::onActiveChanged);
    connect(lips, &LipSession::assignmentChanged, this, &LipModeController::markersChanged);
    connect(lips, &LipSession::selectionChanged, this, &LipModeController::markersChanged);
    // After a live reload in lip mode, only the new lip region is pickable (LipSession has re-classified it).
    connect(document, &Document::pointsReset, this, [this] {
        if (m_document->lips()->isActive())
            updatePickSubset();
    });
    connect(document, &Document::pointChanged, this, &LipModeController::onPointChanged);
    connect(document, &Document::pointsReset, this, [this] { m_allRequiredDefined = allRequiredDefined(); });
    connect(view, &ViewportWidget::clicked, this, &LipModeController::onClicked);
    connect(view, &ViewportWidget::selectionDragged, this, &LipModeController::onSelectionDragged);

    connect(actions.lipMode, &QAction::triggered, this, [this](bool on) {
        if (on)
            enter();
        else
            leave();
    });
    connect(actions.assignUpper, &QAction::triggered, lips, [lips] { lips->assign(lips->selection(), Lip::Upper); });
    connect(actions.assignLower, &QAction::triggered, lips, [lips] { lips->assign(lips->selection(), Lip::Lower); });
    connect(actions.selectUndecided, &QAction::triggered, lips, &LipSession::selectUndecided);
    connect(actions.clearSelection, &QAction::triggered, lips, [lips] { lips->setSelection({}); });
    connect(actions.frameMouth, &QAction::triggered, this, &LipModeController::frameMouth);
    connect(actions.isolateLips, &QAction::triggered, this, &LipModeController::isolateLipSurface);
    connect(actions.hideUpperLip, &QAction::toggled, this, [this](bool on) { openMouth(on ? 1 : 0); });
    connect(actions.hideLowerLip, &QAction::toggled, this, [this](bool on) { openMouth(on ? 2 : 0); });
    connect(actions.openMouthMotion, &QAction::toggled, this, &LipModeController::openMouthWithMotion);
}

bool LipModeController::enter()
{
    LipSession* lips = m_document->lips();
    if (lips->isActive())
        return true;
    QString message;
    if (!lips->enter(&message)) {
        m_actions.lipMode->setChecked(false);
        QMessageBox::information(m_window, tr("Check lips"), message);
        return false;
    }
    return true;
}

void LipModeController::leave() { m_document->lips()->leave(); }

void LipModeController::onActiveChanged(bool active)
{
    m_actions.lipMode->setChecked(active);
    for (QAction* a :
         {m_actions.assignUpper, m_actions.assignLower, m_actions.selectUndecided, m_actions.clearSelection,
          m_actions.frameMouth, m_actions.isolateLips, m_actions.hideUpperLip, m_actions.hideLowerLip})
        a->setEnabled(active);
    updateMotionAction();
    // Point editing does not apply in lip mode.
    for (QAction* a : {m_actions.acceptPoint, m_actions.clearPoint, m_actions.autoAccept})
        a->setEnabled(!active);
    if (active) {
        m_guideWasVisible = m_guideDock->isVisible();
        m_guideDock->hide();
        m_lipDock->show();
        m_lipDock->raise();
        updatePickSubset();
        m_view->setSelectionTool(true);
        frameMouth();
    } else {
        m_actions.hideUpperLip->setChecked(false);
        m_actions.hideLowerLip->setChecked(false);
        m_actions.openMouthMotion->setChecked(false);
        openMouth(0);
        m_view->setPickSubset({});
        m_view->setSelectionTool(false);
        m_lipDock->hide();
        if (m_guideWasVisible)
            m_guideDock->show();
    }
    emit markersChanged();
}

bool LipModeController::isShown(const glm::vec3& p) const
{
    return m_clip.x * p.x + m_clip.y * p.y + m_clip.z * p.z + m_clip.w >= 0.0f;
}

void LipModeController::updatePickSubset()
{
    const LipClassification* c = m_document->lips()->classification();
    const vrml::Scene* scene = m_document->scene();
    if (!c || !scene)
        return;
    std::vector<std::vector<int>> subset(std::size_t(m_document->surfaceCount()));
    for (const LipVertexClass& v : c->vertices)
        if (isShown(scene->surfaces[std::size_t(v.surface)].positions[std::size_t(v.vertex)]))
            subset[std::size_t(v.surface)].push_back(v.vertex);
    m_view->setPickSubset(std::move(subset));
}

void LipModeController::openMouth(int hide)
{
    // One of the two at a time.
    if (hide == 1 && m_actions.hideLowerLip->isChecked())
        m_actions.hideLowerLip->setChecked(false);
    if (hide == 2 && m_actions.hideUpperLip->isChecked())
        m_actions.hideUpperLip->setChecked(false);
    if (hide == 0 && (m_actions.hideUpperLip->isChecked() || m_actions.hideLowerLip->isChecked()))
        return;  // the other one was switched on and is in charge now
    const LipClassification* c = m_document->lips()->classification();
    const vrml::Scene* scene = m_document->scene();
    m_clip = {0.0f, 0.0f, 0.0f, 1.0f};
    if (hide != 0 && c && scene) {
        // The plane through the middle of the mouth opening (between 2.2 and 2.3), across the face frame's up.
        glm::vec3 middle = c->frame.origin;
        const FeaturePoint* top = m_document->point({2, 2});
        const FeaturePoint* bottom = m_document->point({2, 3});
        if (top && bottom)
            middle = 0.5f * (glm::vec3(top->position.x, top->position.y, top->position.z) +
                             glm::vec3(bottom->position.x, bottom->position.y, bottom->position.z));
        const glm::vec3 keep = hide == 1 ? -c->frame.y : c->frame.y;  // the side that stays
        m_clip = {keep.x, keep.y, keep.z, -(keep.x * middle.x + keep.y * middle.y + keep.z * middle.z)};
    }
    m_view->setClipPlane(m_clip);
    if (m_document->lips()->isActive())
        updatePickSubset();
    emit markersChanged();
}

void LipModeController::onClicked(int surface, int vertex, Qt::KeyboardModifiers modifiers)
{
    LipSession* lips = m_document->lips();
    if (!lips->isActive())
        return;
    const std::vector<int> hit = surface >= 0 ? lips->regionIndicesOf({{surface, vertex}}) : std::vector<int>{};
    if (modifiers & Qt::ShiftModifier) {
        if (!hit.empty())
            lips->toggleSelected(hit.front());
    } else {
        lips->setSelection(hit);  // a click on nothing clears the selection
    }
}

void LipModeController::onSelectionDragged(const QPolygonF& polygon, Qt::KeyboardModifiers modifiers)
{
    LipSession* lips = m_document->lips();
    if (!lips->isActive())
        return;
    const std::vector<int> inside = lips->regionIndicesOf(m_view->verticesInside(polygon));
    if (modifiers & Qt::ShiftModifier)
        lips->addToSelection(inside);
    else
        lips->setSelection(inside);
}

void LipModeController::frameMouth()
{
    const LipClassification* c = m_document->lips()->classification();
    const vrml::Scene* scene = m_document->scene();
    if (!c || !scene || c->vertices.empty())
        return;
    vrml::Bounds bounds;
    for (const LipVertexClass& v : c->vertices)
        bounds.extend(scene->surfaces[std::size_t(v.surface)].positions[std::size_t(v.vertex)]);
    // Look at the mouth from the front of the face frame, whatever the model's axes.
    m_view->camera().frame(bounds.min, bounds.max);
    m_view->camera().lookAlong(-c->frame.z, c->frame.y);
    m_view->update();
}

void LipModeController::isolateLipSurface()
{
    const LipClassification* c = m_document->lips()->classification();
    if (!c || c->surfaces.empty())
        return;
    const int surface = c->surfaces.front();
    m_document->setIsolatedSurface(m_document->isolatedSurface() == surface ? -1 : surface);
}

bool LipModeController::allRequiredDefined() const
{
    return m_document->requiredDefinedCount() == m_document->requiredCount();
}

void LipModeController::onPointChanged()
{
    const bool all = allRequiredDefined();
    if (all && !m_allRequiredDefined && !m_document->undoStack()->isClean() && m_document->model())
        offerLipCheck();
    m_allRequiredDefined = all;
}

void LipModeController::offerLipCheck()
{
    if (m_document->lips()->isActive() || !m_document->lips()->admission().admitted())
        return;
    auto* box = new QMessageBox(QMessageBox::Question, tr("All points defined"),
                                tr("Every required point is defined. Check the upper and lower lip vertices now?"),
                                QMessageBox::NoButton, m_window);
    box->setObjectName("offerLipCheck");
    QPushButton* check = box->addButton(tr("Check lips"), QMessageBox::AcceptRole);
    box->addButton(tr("Later"), QMessageBox::RejectRole);
    box->setAttribute(Qt::WA_DeleteOnClose);
    connect(check, &QPushButton::clicked, this, [this] { enter(); });
    box->open();
}

}  // namespace fdp
