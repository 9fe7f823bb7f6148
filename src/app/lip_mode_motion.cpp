// Lip mode's "Open the mouth" with the cloned motion (lip_mode_controller.h, openMouthWithMotion).
#include "lip_mode_controller.h"

#include "editor_actions.h"
#include "motion_controller.h"
#include "point_markers.h"

#include "document/document.h"
#include "document/lip_session.h"
#include "fdp/model_geometry.h"
#include "motion/fap_table.h"

#include <QAction>

#include <iterator>

namespace fdp {

void LipModeController::setMotion(MotionController* motion)
{
    m_motion = motion;
    connect(motion, &MotionController::motionChanged, this, &LipModeController::updateMotionAction);
    LipSession* lips = m_document->lips();
    connect(lips, &LipSession::assignmentChanged, this, &LipModeController::refreshPoseMarkers);
    connect(lips, &LipSession::selectionChanged, this, &LipModeController::refreshPoseMarkers);
    updateMotionAction();
}

void LipModeController::updateMotionAction()
{
    QAction* action = m_actions.openMouthMotion;
    const bool available = m_motion && m_motion->motion() && m_document->lips()->isActive();
    action->setEnabled(available);
    action->setToolTip(available || !m_motion || m_motion->motion()
                           ? tr("Pose the jaw open with the cloned motion: a vertex on the wrong lip tears")
                           : tr("Open the mouth needs the cloned motion: %1").arg(m_motion->unavailableReason()));
    if (!available && action->isChecked())
        action->setChecked(false);
}

void LipModeController::openMouthWithMotion(bool on)
{
    if (!m_motion)
        return;
    const motion::FapInfo* jaw = motion::findFap("open_jaw");
    if (!on || !jaw || !m_motion->motion()) {
        m_tears.clear();
        m_motion->setPoseMarkers({});
        m_motion->setNeutral();
        emit markersChanged();
        return;
    }
    m_motion->setPoseMarkers([this](const std::vector<std::vector<glm::vec3>>& posed) { return poseMarkers(posed); });
    motion::Pose pose;
    pose[jaw->number] = kOpenJawFraction * jaw->fullValue;
    m_motion->setPose(pose);
    emit markersChanged();
}

void LipModeController::refreshPoseMarkers()
{
    if (m_motion && m_actions.openMouthMotion->isChecked() && m_motion->motion())
        m_motion->setPoseMarkers(
            [this](const std::vector<std::vector<glm::vec3>>& posed) { return poseMarkers(posed); });
}

std::vector<render::Marker> LipModeController::poseMarkers(const std::vector<std::vector<glm::vec3>>& posed)
{
    // The lip colours under the warnings: marker_pass draws the lip kinds first.
    std::vector<render::Marker> markers = lipMarkers(
        *m_document, [this](const glm::vec3& p) { return isShown(p); }, &posed);
    std::vector<render::Marker> tears = tearMarkers(posed);
    markers.insert(markers.end(), std::make_move_iterator(tears.begin()), std::make_move_iterator(tears.end()));
    return markers;
}

std::vector<render::Marker> LipModeController::tearMarkers(const std::vector<std::vector<glm::vec3>>& posed)
{
    m_tears.clear();
    const vrml::Scene* scene = m_document->scene();
    if (!scene)
        return {};
    const ModelGeometry model = geometryOf(*scene);
    const motion::OpeningMask mask(model, m_document->points());
    const motion::FapInfo* jaw = motion::findFap("open_jaw");
    m_tears = motion::stretchedTriangles(model, posed, kTearStretch, &mask, jaw ? jaw->number : 0);
    std::vector<render::Marker> markers;
    markers.reserve(m_tears.size());
    for (const motion::PoseStretch& tear : m_tears)
        markers.push_back({tear.centroid, render::MarkerKind::Attention, {}, true});
    return markers;
}

}  // namespace fdp
