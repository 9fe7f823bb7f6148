#include "viewport_widget.h"

#include "document/document.h"
#include "render/renderer.h"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QPainter>
#include <QWheelEvent>

#include <cmath>

namespace fdp {

namespace {

constexpr float kDragThreshold = 4.0f;  // logical pixels a press may move and still be a click

// Draws the selection box or lasso over the 3D view; mouse events pass through it to the view.
class SelectionOverlay : public QWidget {
public:
    SelectionOverlay(const QPolygonF* shape, QWidget* parent) : QWidget(parent), m_shape(shape)
    {
        setAttribute(Qt::WA_TransparentForMouseEvents);
        setAttribute(Qt::WA_NoSystemBackground);
    }

protected:
    void paintEvent(QPaintEvent*) override
    {
        if (m_shape->size() < 2)
            return;
        QPainter painter(this);
        painter.setRenderHint(QPainter::Antialiasing);
        painter.setBrush(QColor(120, 170, 255, 40));
        painter.setPen(QPen(QColor(235, 240, 255, 230), 1.0, Qt::DashLine));
        painter.drawPolygon(*m_shape);
    }

private:
    const QPolygonF* m_shape;
};

glm::vec3 toGlm(const QColor& c) { return {float(c.redF()), float(c.greenF()), float(c.blueF())}; }

}  // namespace

ViewportWidget::ViewportWidget(Document* document, QWidget* parent) : QOpenGLWidget(parent), m_document(document)
{
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setMinimumSize(200, 150);
    connect(m_document, &Document::sceneReplaced, this, &ViewportWidget::onSceneReplaced);
    connect(m_document, &Document::visibilityChanged, this, &ViewportWidget::onVisibilityChanged);
    m_pulseTimer.setInterval(33);
    connect(&m_pulseTimer, &QTimer::timeout, this, qOverload<>(&QWidget::update));
    m_settleTimer.setSingleShot(true);
    m_settleTimer.setInterval(200);
    connect(&m_settleTimer, &QTimer::timeout, this, qOverload<>(&QWidget::update));
    m_clock.start();
    // A heavy scan's full-quality frame when the camera rests is drawn over several frames (paintGL asks for
    // the next while the renderer refines), the coarse one shown meanwhile: the window never stalls on it.
    m_settings.progressive = true;
}

ViewportWidget::~ViewportWidget()
{
    // ~QOpenGLWidget destroys the context after this part of the object is gone: its aboutToBeDestroyed must not
    // reach the lambda below any more (UBSan caught the call into the half-destroyed widget).
    disconnect(m_contextConnection);
    if (m_renderer && context()) {
        makeCurrent();
        releaseGL();
        doneCurrent();
    }
}

void ViewportWidget::releaseGL()
{
    if (m_renderer)
        m_renderer->releaseGL();
    m_renderer.reset();
    m_sceneDirty = true;
}

render::Viewport ViewportWidget::viewport() const
{
    const qreal dpr = devicePixelRatioF();
    return {std::max(1, int(std::lround(width() * dpr))), std::max(1, int(std::lround(height() * dpr))), float(dpr)};
}

glm::vec2 ViewportWidget::devicePoint(const QPointF& logical) const
{
    const float dpr = float(devicePixelRatioF());
    return {float(logical.x()) * dpr, float(logical.y()) * dpr};
}

void ViewportWidget::initializeGL()
{
    std::string error;
    m_renderer = render::Renderer::create(
        reinterpret_cast<render::GetProcAddress>(+[](const char* name) {
            return reinterpret_cast<void (*)()>(QOpenGLContext::currentContext()->getProcAddress(name));
        }),
        &error);
    if (!m_renderer) {
        emit glFailed(QString::fromStdString(error));
        return;
    }
    m_glDescription = QString::fromStdString(m_renderer->glDescription());
    // GL resources die with the context: free them while it is still current.
    // initializeGL runs again when the widget moves to another window; connect to each new context once.
    disconnect(m_contextConnection);
    m_contextConnection = connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
        makeCurrent();
        releaseGL();
        doneCurrent();
    });
    m_sceneDirty = true;
}

void ViewportWidget::resizeGL(int, int) {}

void ViewportWidget::paintGL()
{
    if (!m_renderer)
        return;
    if (m_sceneDirty) {
        const LoadedModel* model = m_document->model();
        m_renderer->setScene(
            model ? &model->scene : nullptr,
            model ? std::span<const image::TextureImage>(model->textures) : std::span<const image::TextureImage>());
        m_sceneDirty = false;
    }
    uploadPose();
    m_settings.pulsePhase = std::fmod(float(m_clock.elapsed()) * 0.001f * m_pulseRate, 1.0f);
    // While the camera moves, heavy scenes are drawn single-sampled; the frame after it rests at full quality.
    m_settings.interactive =
        m_drag == Drag::Orbit || m_drag == Drag::Pan || m_drag == Drag::Zoom || m_settleTimer.isActive();
    m_frameMarkers = isPosed() ? m_poseMarkers : m_markers;
    if (m_hover.surface >= 0)
        m_frameMarkers.push_back({glm::vec3(m_hover.position.x(), m_hover.position.y(), m_hover.position.z()),
                                  render::MarkerKind::Hover,
                                  {}});
    m_renderer->render(m_camera, viewport(), m_settings, m_frameMarkers, defaultFramebufferObject());
    if (m_renderer->refining())
        update();
}

void ViewportWidget::onSceneReplaced()
{
    m_sceneDirty = true;
    m_posed.clear();  // a new scene is uploaded neutral
    m_hover = {};
    m_hasPicked = false;
    m_subsetActive = false;  // its vertex numbers belonged to the old model
    m_subsetIndices.clear();
    m_subsetPositions.clear();
    if (m_document->isReloading()) {
        // The same model read again after an export: the artist's view and hidden surfaces stay.
        m_settings.isolatedSurface = m_document->isolatedSurface();
        m_settings.hiddenSurfaces = m_document->hiddenSurfaces();
        update();
    } else {
        m_settings.isolatedSurface = -1;
        m_settings.hiddenSurfaces.clear();
        frameAll();
    }
    emit hoverChanged(m_hover);
}

void ViewportWidget::onVisibilityChanged()
{
    const int isolated = m_document->isolatedSurface();
    const bool newlyIsolated = isolated >= 0 && isolated != m_settings.isolatedSurface;
    m_settings.isolatedSurface = isolated;
    // Like a local view: an isolated surface (a tongue, an eye) is brought to fill the view.
    if (newlyIsolated) {
        vrml::Bounds b;
        for (const glm::vec3& p : m_document->scene()->surfaces[std::size_t(isolated)].positions)
            b.extend(p);
        if (!b.empty)
            m_camera.frame(b.min, b.max);
    }
    m_settings.hiddenSurfaces = m_document->hiddenSurfaces();
    if (m_hover.surface >= 0 && !m_document->isSurfaceVisible(m_hover.surface))
        setHover({});
    update();
}

void ViewportWidget::frameAll()
{
    const vrml::Scene* scene = m_document->scene();
    const vrml::Bounds b = scene ? scene->bounds(true) : vrml::Bounds{};
    if (b.empty)
        m_camera.frame(glm::vec3(-1.0f), glm::vec3(1.0f));
    else
        m_camera.frame(b.min, b.max);
    update();
}

void ViewportWidget::frameOn(const QVector3D& p)
{
    m_camera.focus({p.x(), p.y(), p.z()}, m_camera.sceneSize() * 0.08f);
    update();
}

void ViewportWidget::frameOnVertex()
{
    if (m_hover.surface >= 0)
        frameOn(m_hover.position);
    else if (m_hasPicked)
        frameOn(m_lastPicked);
}

void ViewportWidget::setViewPreset(render::ViewPreset preset)
{
    m_camera.setPreset(preset);
    update();
}

void ViewportWidget::viewFaceFront(const QVector3D& front, const QVector3D& up)
{
    const glm::vec3 f(front.x(), front.y(), front.z()), u(up.x(), up.y(), up.z());
    const glm::vec3 looking = m_camera.orientation() * glm::vec3(0.0f, 0.0f, -1.0f);
    if (glm::length(f) == 0.0f || glm::dot(glm::normalize(looking), -glm::normalize(f)) > std::cos(0.5236f))
        return;
    m_camera.lookAlong(-f, u);
    frameAll();
}

void ViewportWidget::toggleProjection()
{
    m_camera.setProjection(m_camera.projection() == render::Projection::Perspective ? render::Projection::Orthographic
                                                                                    : render::Projection::Perspective);
    update();
}

void ViewportWidget::setRenderMode(render::RenderMode mode)
{
    m_settings.mode = mode;
    update();
}

void ViewportWidget::setXray(bool on)
{
    m_settings.xray = on;
    update();
}

void ViewportWidget::setLabels(bool on)
{
    m_settings.markers.labels = on;
    update();
}

void ViewportWidget::setMarkerStyle(const render::MarkerStyle& style)
{
    const bool labels = m_settings.markers.labels;
    m_settings.markers = style;
    m_settings.markers.labels = labels;
    update();
}

void ViewportWidget::setBackground(const QColor& top, const QColor& bottom)
{
    m_settings.backgroundTop = toGlm(top);
    m_settings.backgroundBottom = toGlm(bottom);
    update();
}

void ViewportWidget::setClipPlane(const glm::vec4& plane)
{
    m_settings.clipPlane = plane;
    update();
}

void ViewportWidget::clearClipPlane() { setClipPlane({0.0f, 0.0f, 0.0f, 1.0f}); }

void ViewportWidget::setPickingEnabled(bool on)
{
    m_pickingEnabled = on;
    if (!on)
        setHover({});
}

void ViewportWidget::setMarkers(std::vector<render::Marker> markers)
{
    m_markers = std::move(markers);
    bool pulsing = false;
    for (const render::Marker& m : m_markers)
        pulsing |= m.kind == render::MarkerKind::Current;
    if (pulsing && !m_pulseTimer.isActive())
        m_pulseTimer.start();
    else if (!pulsing)
        m_pulseTimer.stop();
    update();
}

bool ViewportWidget::occlusionPicking() const
{
    const render::RenderMode mode = m_settings.mode;
    return !m_settings.xray && (mode == render::RenderMode::Textured || mode == render::RenderMode::Solid ||
                                mode == render::RenderMode::SolidWireframe);
}

render::PickResult ViewportWidget::pickAt(const QPointF& position)
{
    const vrml::Scene* scene = m_document->scene();
    if (!scene || !m_renderer || isPosed())
        return {};
    const std::vector<render::PickSurface> surfaces = pickSurfaces();
    render::PickQuery query;
    query.cursor = devicePoint(position);
    query.radius = m_pickRadius * float(devicePixelRatioF());
    query.occlusion = occlusionPicking();
    makeCurrent();
    const unsigned fbo = defaultFramebufferObject();
    const render::DepthSampler sampler = [this, fbo](int x, int y) { return m_renderer->readDepth(x, y, fbo); };
    render::PickResult result =
        render::pickVertex(m_camera, viewport(), surfaces, query, query.occlusion ? &sampler : nullptr);
    doneCurrent();
    if (result)
        result.vertex = subsetVertex(result.surface, result.vertex);
    return result;
}

std::vector<render::PickSurface> ViewportWidget::pickSurfaces() const
{
    std::vector<render::PickSurface> surfaces;
    const vrml::Scene* scene = m_document->scene();
    if (!scene)
        return surfaces;
    surfaces.reserve(scene->surfaces.size());
    for (std::size_t i = 0; i < scene->surfaces.size(); ++i) {
        const bool visible = m_document->isSurfaceVisible(int(i));
        if (!m_subsetActive)
            surfaces.push_back({scene->surfaces[i].positions, visible});
        else if (i < m_subsetPositions.size())
            surfaces.push_back({m_subsetPositions[i], visible});
        else
            surfaces.push_back({{}, false});
    }
    return surfaces;
}

int ViewportWidget::subsetVertex(int surface, int index) const
{
    if (!m_subsetActive)
        return index;
    return m_subsetIndices[std::size_t(surface)][std::size_t(index)];
}

void ViewportWidget::setPickSubset(std::vector<std::vector<int>> perSurface)
{
    m_subsetActive = !perSurface.empty();
    m_subsetIndices = std::move(perSurface);
    m_subsetPositions.assign(m_subsetIndices.size(), {});
    const vrml::Scene* scene = m_document->scene();
    for (std::size_t s = 0; s < m_subsetIndices.size(); ++s) {
        std::vector<int>& indices = m_subsetIndices[s];
        const std::size_t count = scene && s < scene->surfaces.size() ? scene->surfaces[s].positions.size() : 0;
        // Indices the model lacks are dropped here, so the picker never reads past a surface.
        std::erase_if(indices, [count](int v) { return v < 0 || std::size_t(v) >= count; });
        for (int v : indices)
            m_subsetPositions[s].push_back(scene->surfaces[s].positions[std::size_t(v)]);
    }
    setHover({});
}

void ViewportWidget::setSelectionTool(bool on)
{
    m_selectionTool = on;
    if (!on && (m_drag == Drag::Box || m_drag == Drag::Lasso || m_drag == Drag::PendingSelect)) {
        m_drag = Drag::None;
        m_selectionShape.clear();
        showSelectionShape();
    }
}

std::vector<VertexRef> ViewportWidget::verticesInside(const QPolygonF& polygon)
{
    std::vector<VertexRef> inside;
    const vrml::Scene* scene = m_document->scene();
    if (!scene || !m_renderer || polygon.size() < 3)
        return inside;
    const std::vector<render::PickSurface> surfaces = pickSurfaces();
    const render::Viewport vp = viewport();
    const qreal dpr = devicePixelRatioF();
    const bool occlusion = occlusionPicking();
    const QRectF bounds = polygon.boundingRect();
    makeCurrent();
    const unsigned fbo = defaultFramebufferObject();
    render::PickQuery tolerance;
    for (std::size_t s = 0; s < surfaces.size(); ++s) {
        if (!surfaces[s].pickable)
            continue;
        for (std::size_t i = 0; i < surfaces[s].positions.size(); ++i) {
            bool visible = false;
            const glm::vec3 p = m_camera.worldToScreen(surfaces[s].positions[i], vp, &visible);
            const QPointF logical(p.x / dpr, p.y / dpr);
            if (!visible || !bounds.contains(logical) || !polygon.containsPoint(logical, Qt::OddEvenFill))
                continue;
            if (p.x < 0 || p.y < 0 || p.x >= float(vp.width) || p.y >= float(vp.height))
                continue;
            if (occlusion) {
                // As the picker: visible when not behind the rendered depth at its pixel or one around it.
                bool seen = false;
                for (int dy = -1; dy <= 1 && !seen; ++dy)
                    for (int dx = -1; dx <= 1 && !seen; ++dx) {
                        const int x = std::clamp(int(p.x) + dx, 0, vp.width - 1);
                        const int y = std::clamp(int(p.y) + dy, 0, vp.height - 1);
                        seen = p.z <= m_renderer->readDepth(x, y, fbo) + tolerance.depthTolerance;
                    }
                if (!seen)
                    continue;
            }
            inside.emplace_back(int(s), subsetVertex(int(s), int(i)));
        }
    }
    doneCurrent();
    std::sort(inside.begin(), inside.end());
    return inside;
}

void ViewportWidget::showSelectionShape()
{
    if (!m_selectionOverlay)
        m_selectionOverlay = new SelectionOverlay(&m_selectionShape, this);
    m_selectionOverlay->setGeometry(rect());
    m_selectionOverlay->setVisible(!m_selectionShape.isEmpty());
    m_selectionOverlay->raise();
    m_selectionOverlay->update();
}

QPointF ViewportWidget::screenPosition(int surface, int vertex) const
{
    const vrml::Scene* scene = m_document->scene();
    if (!scene || surface < 0 || std::size_t(surface) >= scene->surfaces.size() || vertex < 0 ||
        std::size_t(vertex) >= scene->surfaces[std::size_t(surface)].positions.size())
        return {-1, -1};
    bool visible = false;
    const glm::vec3 p = m_camera.worldToScreen(scene->surfaces[std::size_t(surface)].positions[std::size_t(vertex)],
                                               viewport(), &visible);
    if (!visible)
        return {-1, -1};
    const qreal dpr = devicePixelRatioF();
    return {p.x / dpr, p.y / dpr};
}

QImage ViewportWidget::screenshot()
{
    // The whole picture, never a frame of it still being refined.
    m_settings.progressive = false;
    QImage image = grabFramebuffer();
    m_settings.progressive = true;
    return image;
}

void ViewportWidget::setHover(const HoverInfo& hover)
{
    if (hover.surface == m_hover.surface && hover.vertex == m_hover.vertex && hover.occluded == m_hover.occluded)
        return;
    m_hover = hover;
    emit hoverChanged(m_hover);
    update();
}

void ViewportWidget::updateHover(const QPointF& position)
{
    if (!m_pickingEnabled)
        return;
    const render::PickResult pick = pickAt(position);
    if (!pick) {
        setHover({});
        return;
    }
    const glm::vec3 p = m_document->scene()->surfaces[std::size_t(pick.surface)].positions[std::size_t(pick.vertex)];
    setHover({pick.surface, pick.vertex, QVector3D(p.x, p.y, p.z), pick.viewDistance, pick.occluded});
}

void ViewportWidget::mousePressEvent(QMouseEvent* event)
{
    m_pressPosition = m_lastPosition = event->position();
    m_pressButton = event->button();
    const bool alt = event->modifiers() & Qt::AltModifier;
    const bool shift = event->modifiers() & Qt::ShiftModifier;
    const bool ctrl = event->modifiers() & Qt::ControlModifier;
    switch (event->button()) {
        case Qt::LeftButton: m_drag = alt ? Drag::Orbit : m_selectionTool ? Drag::PendingSelect : Drag::Pending; break;
        case Qt::MiddleButton: m_drag = shift || alt ? Drag::Pan : ctrl ? Drag::Zoom : Drag::Orbit; break;
        case Qt::RightButton: m_drag = alt ? Drag::Zoom : Drag::Pan; break;
        default: m_drag = Drag::None; break;
    }
    event->accept();
}

void ViewportWidget::mouseMoveEvent(QMouseEvent* event)
{
    const QPointF position = event->position();
    if (m_drag == Drag::None) {
        updateHover(position);
        return;
    }
    if (m_drag == Drag::Pending) {
        if (QLineF(position, m_pressPosition).length() < kDragThreshold)
            return;
        m_drag = Drag::Orbit;
    }
    if (m_drag == Drag::PendingSelect) {
        if (QLineF(position, m_pressPosition).length() < kDragThreshold)
            return;
        m_drag = event->modifiers() & Qt::ControlModifier ? Drag::Lasso : Drag::Box;
        m_selectionShape = {m_pressPosition};
    }
    if (m_drag == Drag::Box || m_drag == Drag::Lasso) {
        if (m_drag == Drag::Box)
            m_selectionShape = QPolygonF(QRectF(m_pressPosition, position).normalized());
        else if (QLineF(position, m_selectionShape.back()).length() >= 2.0)
            m_selectionShape << position;
        m_lastPosition = position;
        showSelectionShape();
        return;
    }
    const render::Viewport vp = viewport();
    const glm::vec2 from = devicePoint(m_lastPosition), to = devicePoint(position);
    switch (m_drag) {
        case Drag::Orbit: m_camera.orbit(from, to, vp); break;
        case Drag::Pan: m_camera.pan(from, to, vp); break;
        case Drag::Zoom:
            m_camera.zoom((from.y - to.y) / (40.0f * vp.devicePixelRatio), devicePoint(m_pressPosition), vp);
            break;
        default: break;
    }
    m_lastPosition = position;
    update();
}

void ViewportWidget::mouseReleaseEvent(QMouseEvent* event)
{
    if (event->button() != m_pressButton)
        return;
    const bool click = (m_drag == Drag::Pending || m_drag == Drag::PendingSelect) && m_pickingEnabled;
    const bool selected = m_drag == Drag::Box || m_drag == Drag::Lasso;
    const bool moved = m_drag == Drag::Orbit || m_drag == Drag::Pan || m_drag == Drag::Zoom;
    m_drag = Drag::None;
    if (moved)
        update();  // the camera rests: full quality
    m_pressButton = Qt::NoButton;
    if (selected) {
        const QPolygonF shape = m_selectionShape;
        m_selectionShape.clear();
        showSelectionShape();
        if (shape.size() >= 3)
            emit selectionDragged(shape, event->modifiers());
    }
    if (click) {
        const render::PickResult pick = pickAt(event->position());
        if (pick) {
            const glm::vec3 p =
                m_document->scene()->surfaces[std::size_t(pick.surface)].positions[std::size_t(pick.vertex)];
            m_lastPicked = QVector3D(p.x, p.y, p.z);
            m_hasPicked = true;
            emit vertexPicked(pick.surface, pick.vertex);
        }
        emit clicked(pick.surface, pick.vertex, event->modifiers());
    }
    updateHover(event->position());
}

void ViewportWidget::wheelEvent(QWheelEvent* event)
{
    const float steps = float(event->angleDelta().y()) / 120.0f;
    if (steps != 0.0f) {
        m_camera.zoom(steps, devicePoint(event->position()), viewport());
        m_settleTimer.start();
        update();
        updateHover(event->position());
    }
    event->accept();
}

void ViewportWidget::leaveEvent(QEvent*) { setHover({}); }

}  // namespace fdp
