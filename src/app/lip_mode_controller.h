#pragma once

#include "motion/pose_stretch.h"
#include "render/render_settings.h"

#include <QObject>
#include <QPolygonF>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <vector>

class QDockWidget;
class QWidget;

namespace fdp {

class Document;
class MotionController;
class ViewportWidget;
struct EditorActions;

// Lip mode in the window (thesis 5.3): entering closes the guide view and opens the lip panel, the main view
// shows and picks only the lip region's vertices and selects with click, Shift+click, box and lasso; U and L
// assign. Leaving puts the view back as it was. When an edit defines the last required point, it offers the lip
// check once (not after opening a file that has them all).
class LipModeController : public QObject {
    Q_OBJECT
public:
    LipModeController(Document* document, ViewportWidget* view, const EditorActions& actions, QDockWidget* guideDock,
                      QDockWidget* lipDock, QWidget* window);

    // Opens lip mode, or says in a message box what is missing. True when lip mode is on afterwards.
    bool enter();
    void leave();
    // Whether a point is drawn and pickable with the mouth opened (true for everything when it is not).
    bool isShown(const glm::vec3& p) const;

    // "Open the mouth" with the cloned motion (actions.openMouthMotion, lip mode only, lip_mode_motion.cpp): poses
    // the jaw open at 60% of open_jaw's full value, so a vertex on the wrong lip tears, and marks the triangles
    // stretched more than 3x (not across the mouth opening) at their posed centres, with warning triangles drawn on
    // top (the torn skin folds into the lip around its own centre), and keeps the lip region's colours on the
    // vertices where the pose took them (poseMarkers). Re-marked whenever the motion is cloned again (the lip lists
    // changed) and when the selection or an assignment changes. Off: the face goes back to neutral.
    void setMotion(MotionController* motion);
    void openMouthWithMotion(bool on);
    // The torn triangles of the pose shown; empty when the mouth is not opened with the motion.
    const std::vector<motion::PoseStretch>& tears() const { return m_tears; }
    static constexpr float kOpenJawFraction = 0.6f;
    static constexpr float kTearStretch = 3.0f;

signals:
    void markersChanged();

private:
    // After the last required point is accepted: asks (without blocking) whether to check the lips now.
    void offerLipCheck();
    void onPointChanged();
    bool allRequiredDefined() const;
    void onActiveChanged(bool active);
    void onClicked(int surface, int vertex, Qt::KeyboardModifiers modifiers);
    void onSelectionDragged(const QPolygonF& polygon, Qt::KeyboardModifiers modifiers);
    void frameMouth();
    void isolateLipSurface();
    // Cuts away the other lip's half (above or below the mouth line in the face frame), or nothing.
    void openMouth(int hide);  // 0 nothing, 1 the upper lip, 2 the lower lip
    void updatePickSubset();
    void updateMotionAction();
    // What the posed view draws: the lip markers at the posed positions, then tearMarkers.
    std::vector<render::Marker> poseMarkers(const std::vector<std::vector<glm::vec3>>& posed);
    // One Attention marker on top per stretched triangle, at its posed centre; sets m_tears.
    std::vector<render::Marker> tearMarkers(const std::vector<std::vector<glm::vec3>>& posed);
    // The lip colours and tears again, after the selection or an assignment changed while the mouth is open.
    void refreshPoseMarkers();

    Document* m_document;
    ViewportWidget* m_view;
    const EditorActions& m_actions;
    QDockWidget* m_guideDock;
    QDockWidget* m_lipDock;
    QWidget* m_window;
    bool m_guideWasVisible = true;
    bool m_allRequiredDefined = false;  // to offer the lip check once, when the last required point is accepted
    glm::vec4 m_clip{0.0f, 0.0f, 0.0f, 1.0f};
    MotionController* m_motion = nullptr;
    std::vector<motion::PoseStretch> m_tears;
};

}  // namespace fdp
