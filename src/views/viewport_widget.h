#pragma once

#include "render/camera.h"
#include "render/picking.h"
#include "render/render_settings.h"
#include "render/renderer.h"

#include "fdp/vertex_ref.h"

#include <QElapsedTimer>
#include <QOpenGLWidget>
#include <QPolygonF>
#include <QTimer>
#include <QVector3D>

#include <memory>
#include <vector>

namespace fdp {

class Document;
namespace render {
class Renderer;
}

// What the cursor is over: a vertex of a visible surface, or nothing (surface -1).
struct HoverInfo {
    int surface = -1;
    int vertex = -1;
    QVector3D position;
    float viewDistance = 0.0f;
    bool occluded = false;  // behind geometry, pickable because of wireframe or x-ray
};

// A 3D view of the document's model. An adapter: initializeGL/resizeGL/paintGL only forward to the portable
// renderer, mouse input goes to the camera and to the picker. Navigation, as in the artist's own tools:
// left drag or Alt+left (Maya) or middle (Blender) orbits; right drag, Shift+middle or Alt+middle pans;
// the wheel, Ctrl+middle or Alt+right zooms towards the cursor; a left click without dragging picks.
class ViewportWidget : public QOpenGLWidget {
    Q_OBJECT
public:
    explicit ViewportWidget(Document* document, QWidget* parent = nullptr);
    ~ViewportWidget() override;

    render::Camera& camera() { return m_camera; }
    // How the renderer made the frames so far (drawn, reused, interactive); null before GL is up.
    const render::Renderer::FrameStats* frameStats() const { return m_renderer ? &m_renderer->frameStats() : nullptr; }
    const render::RenderSettings& settings() const { return m_settings; }
    render::Viewport viewport() const;

    void setRenderMode(render::RenderMode mode);
    render::RenderMode renderMode() const { return m_settings.mode; }
    void setXray(bool on);
    bool xray() const { return m_settings.xray; }
    void setLabels(bool on);
    // Cuts away what lies on the negative side of a world-space plane (render::RenderSettings::clipPlane);
    // clearClipPlane draws everything again.
    void setClipPlane(const glm::vec4& plane);
    void clearClipPlane();
    void setMarkerStyle(const render::MarkerStyle& style);
    void setBackground(const QColor& top, const QColor& bottom);
    void setPickRadius(float deviceIndependentPixels) { m_pickRadius = deviceIndependentPixels; }
    void setPulseRate(float hertz) { m_pulseRate = hertz; }
    void setNavigationStyle(render::NavigationStyle style) { m_camera.setNavigationStyle(style); }
    // Off: a click picks nothing and no hover ring follows the cursor (the guide view); orbit, pan and zoom keep
    // working. On by default.
    void setPickingEnabled(bool on);
    bool pickingEnabled() const { return m_pickingEnabled; }
    // Lip mode: only these vertices (per surface, ascending) can be picked, hovered or selected. Empty
    // `perSurface` lifts the restriction.
    void setPickSubset(std::vector<std::vector<int>> perSurface);
    bool hasPickSubset() const { return m_subsetActive; }
    // The selection tool: a left drag draws a box (Ctrl+left drag: a lasso) and emits selectionDragged instead
    // of orbiting; Alt+left, the middle and the right button still navigate.
    void setSelectionTool(bool on);
    bool selectionTool() const { return m_selectionTool; }
    // The pickable vertices whose projection lies inside `polygon` (logical pixels): in solid and textured
    // modes only those not hidden behind the surface, as for picking. Ordered by surface, then vertex.
    std::vector<VertexRef> verticesInside(const QPolygonF& polygon);
    // Markers to draw over the model (feature points); the hover marker is added by the view itself.
    void setMarkers(std::vector<render::Marker> markers);
    // The markers the last frame drew: the point (or lip) markers, or while posed the pose markers, and the hover
    // ring. Empty before the first frame.
    const std::vector<render::Marker>& frameMarkers() const { return m_frameMarkers; }

    // Posing (the Motion panel): draws the model at `positions` (per surface, one per vertex, as the scene's
    // surfaces) until the next call or another model; empty goes back to the neutral model. A surface whose count
    // differs stays neutral. While posed, the view picks nothing and hovers nothing (the points and the picker
    // work on the neutral positions, which a posed face no longer shows) and draws `poseMarkers` instead of the
    // point markers: the honest rule is that points are placed on the neutral face. Viewport_pose.cpp.
    void setPosedPositions(std::vector<std::vector<glm::vec3>> positions, std::vector<render::Marker> poseMarkers = {});
    bool isPosed() const { return !m_posed.empty(); }
    const std::vector<std::vector<glm::vec3>>& posedPositions() const { return m_posed; }
    // Whether the renderer shows a pose now (false before the frame after setPosedPositions is drawn).
    bool rendererPosed() const { return m_renderer && m_renderer->posed(); }

    void frameAll();
    void frameOn(const QVector3D& point);
    // Zooms in on the hovered vertex, else on the last one picked; does nothing when there is neither.
    void frameOnVertex();
    void setViewPreset(render::ViewPreset preset);
    // Looks at the model's face from its front (a face frame found by detection: `front` is the way the face looks),
    // framing the whole model, unless the view already looks at it within 30 degrees.
    void viewFaceFront(const QVector3D& front, const QVector3D& up);
    void toggleProjection();

    // Whether a click now would test vertices against the rendered depth (solid and textured, no x-ray).
    bool occlusionPicking() const;
    // The pick a click at `position` (logical pixels, the widget's coordinates) would make.
    render::PickResult pickAt(const QPointF& position);
    // Where a vertex appears, in logical pixels; (-1, -1) when it is not in view. For tests and tools.
    QPointF screenPosition(int surface, int vertex) const;
    const HoverInfo& hover() const { return m_hover; }

    // The view as it is on screen now.
    QImage screenshot();
    QString glDescription() const { return m_glDescription; }

signals:
    void vertexPicked(int surface, int vertex);
    // Every click, with the keys held: on a vertex (surface -1 when the click hit nothing pickable).
    void clicked(int surface, int vertex, Qt::KeyboardModifiers modifiers);
    // The selection tool's box or lasso, closed, in logical pixels, when the drag ends.
    void selectionDragged(const QPolygonF& polygon, Qt::KeyboardModifiers modifiers);
    void hoverChanged(const fdp::HoverInfo& hover);
    void glFailed(const QString& message);

protected:
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void leaveEvent(QEvent* event) override;

private:
    enum class Drag { None, Pending, Orbit, Pan, Zoom, PendingSelect, Box, Lasso };

    void onSceneReplaced();
    void onVisibilityChanged();
    void releaseGL();
    void updateHover(const QPointF& position);
    void setHover(const HoverInfo& hover);
    glm::vec2 devicePoint(const QPointF& logical) const;
    // The surfaces as the picker sees them (the pick subset when active) and the map back to vertex numbers.
    std::vector<render::PickSurface> pickSurfaces() const;
    int subsetVertex(int surface, int index) const;
    void showSelectionShape();
    // The pose into the renderer before a frame (viewport_pose.cpp).
    void uploadPose();

    Document* m_document;
    std::unique_ptr<render::Renderer> m_renderer;
    render::Camera m_camera;
    render::RenderSettings m_settings;
    std::vector<render::Marker> m_markers;
    std::vector<render::Marker> m_frameMarkers;
    std::vector<std::vector<glm::vec3>> m_posed;
    std::vector<render::Marker> m_poseMarkers;
    bool m_poseDirty = false;
    HoverInfo m_hover;
    QVector3D m_lastPicked;
    bool m_hasPicked = false;
    bool m_pickingEnabled = true;
    bool m_sceneDirty = true;
    bool m_framePending = true;
    QString m_glDescription;
    QMetaObject::Connection m_contextConnection;

    bool m_subsetActive = false;
    std::vector<std::vector<int>> m_subsetIndices;
    std::vector<std::vector<glm::vec3>> m_subsetPositions;
    bool m_selectionTool = false;
    QPolygonF m_selectionShape;
    QWidget* m_selectionOverlay = nullptr;

    Drag m_drag = Drag::None;
    QPointF m_pressPosition;
    QPointF m_lastPosition;
    Qt::MouseButton m_pressButton = Qt::NoButton;
    float m_pickRadius = 10.0f;
    float m_pulseRate = 1.2f;
    QTimer m_pulseTimer;
    QTimer m_settleTimer;  // after the last wheel step: the camera rests, draw at full quality
    QElapsedTimer m_clock;
};

}  // namespace fdp
