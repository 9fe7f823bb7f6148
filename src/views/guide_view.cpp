#include "guide_view.h"

#include "document/document.h"
#include "document/model_loader.h"
#include "viewport_widget.h"

#include <QFileInfo>
#include <QLabel>
#include <QStackedWidget>
#include <QVBoxLayout>
#include <QVariantAnimation>

#include <utility>

namespace fdp {

namespace {

QString qs(std::string_view s) { return QString::fromUtf8(s.data(), qsizetype(s.size())); }

vrml::Bounds surfaceBounds(const vrml::Scene& scene, int surface)
{
    vrml::Bounds b;
    if (surface >= 0 && std::size_t(surface) < scene.surfaces.size())
        for (const glm::vec3& p : scene.surfaces[std::size_t(surface)].positions)
            b.extend(p);
    return b;
}

}  // namespace

GuideView::GuideView(QWidget* parent) : QWidget(parent), m_document(new Document(this)), m_loader(new ModelLoader(this))
{
    setObjectName("guideView");
    m_view = new ViewportWidget(m_document, this);
    m_view->setObjectName("guideViewport");
    m_view->setPickingEnabled(false);
    m_view->setLabels(true);
    // Small pale dots for the rest of the group, so the yellow current point is what the eye finds.
    render::MarkerStyle style;
    style.size = 6.0f;
    style.ghost = {0.90f, 0.92f, 0.96f, 0.65f};
    m_view->setMarkerStyle(style);
    m_view->setMinimumSize(160, 120);
    m_view->setToolTip(
        tr("Where the current point lies on a known face. Drag to orbit, right-drag to pan, "
           "wheel to zoom."));

    m_message = new QLabel(this);
    m_message->setObjectName("guideMessage");
    m_message->setAlignment(Qt::AlignCenter);
    m_message->setWordWrap(true);
    m_message->setMargin(12);
    m_message->setStyleSheet("QLabel { background: #1f2023; color: #c9cbd0; }");

    m_stack = new QStackedWidget(this);
    m_stack->addWidget(m_view);
    m_stack->addWidget(m_message);

    m_caption = new QLabel(this);
    m_caption->setObjectName("guideCaption");
    m_caption->setTextFormat(Qt::PlainText);
    m_caption->setStyleSheet("QLabel { background: #2b2c30; color: #d6d7db; padding: 3px 6px; }");
    m_caption->setMinimumWidth(1);  // elided by the dock's width, not widening it

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(m_caption);
    layout->addWidget(m_stack, 1);

    m_animation = new QVariantAnimation(this);
    m_animation->setStartValue(0.0);
    m_animation->setEndValue(1.0);
    m_animation->setDuration(250);
    m_animation->setEasingCurve(QEasingCurve::OutCubic);
    connect(m_animation, &QVariantAnimation::valueChanged, this, [this](const QVariant& value) {
        applyPose(m_view->camera(), interpolate(m_from, m_to, value.toFloat()));
        m_view->update();
    });

    connect(m_loader, &ModelLoader::loaded, this, &GuideView::onLoaded);
    connect(m_loader, &ModelLoader::failed, this, [this](const QString& message, bool cancelled) {
        if (!cancelled)
            fail(message);
    });
    showMessage(tr("No guide face loaded."));
    updateCaption();
}

GuideView::~GuideView() = default;

QString GuideView::guideName() const
{
    QString name = QFileInfo(m_path).fileName();
    for (const char* suffix : {".wrl.gz", ".wrz", ".wrl", ".gz"})
        if (name.endsWith(QLatin1String(suffix), Qt::CaseInsensitive)) {
            name.chop(int(qstrlen(suffix)));
            break;
        }
    return name;
}

bool GuideView::isLoading() const { return m_loader->isRunning() || m_loadWaiting; }

void GuideView::holdLoading() { m_held = true; }

void GuideView::releaseLoading()
{
    m_held = false;
    if (std::exchange(m_loadWaiting, false))
        m_loader->start(m_path);
}

void GuideView::setGuideFace(const QString& wrlPath)
{
    m_path = wrlPath;
    m_ready = false;
    m_loadWaiting = false;
    m_aimed = false;
    m_shot.reset();
    m_animation->stop();
    const QString pointsPath = Document::defaultPointsPath(wrlPath);
    if (!QFileInfo::exists(wrlPath)) {
        m_loader->cancel();
        fail(tr("The guide face %1 does not exist.").arg(QFileInfo(wrlPath).fileName()));
        return;
    }
    // A guide needs its points; say so at once rather than after reading a large model.
    if (!QFileInfo::exists(pointsPath)) {
        m_loader->cancel();
        fail(tr("The guide face needs its feature points: %1 was not found next to %2.")
                 .arg(QFileInfo(pointsPath).fileName(), QFileInfo(wrlPath).fileName()));
        return;
    }
    showMessage(tr("Loading the guide face %1…").arg(guideName()));
    if (m_held)
        m_loadWaiting = true;
    else
        m_loader->start(wrlPath);
    updateCaption();
}

void GuideView::onLoaded(std::shared_ptr<LoadedModel> model)
{
    if (!model || QString::fromStdString(model->path) != m_path)
        return;  // a load that was replaced by a newer one
    m_document->setModel(std::move(model));
    QString error;
    if (!m_document->openPoints(Document::defaultPointsPath(m_path), &error)) {
        fail(tr("The guide's feature points cannot be read: %1").arg(error));
        return;
    }
    const auto& points = m_document->points().points;
    const bool anyOnModel = std::any_of(points.begin(), points.end(), [this](const FeaturePoint& p) {
        return m_document->vertexPosition({p.surface, p.vertex}).has_value();
    });
    if (!anyOnModel) {
        fail(tr("The guide's %1 defines no feature point on this model.")
                 .arg(QFileInfo(Document::defaultPointsPath(m_path)).fileName()));
        return;
    }
    m_ready = true;
    m_stack->setCurrentWidget(m_view);
    m_message->clear();
    m_view->frameAll();
    if (m_point)
        showPoint(*m_point);
    else
        updateCaption();
    emit guideLoaded();
}

void GuideView::fail(const QString& message)
{
    m_ready = false;
    m_shot.reset();
    m_document->setModel(nullptr);
    updateMarkers();
    showMessage(tr("No guide\n\n%1").arg(message));
    updateCaption();
    emit guideFailed(message);
}

void GuideView::showMessage(const QString& message)
{
    m_message->setText(message);
    m_stack->setCurrentWidget(m_message);
}

QString GuideView::message() const { return m_stack->currentWidget() == m_message ? m_message->text() : QString(); }

QString GuideView::caption() const { return m_caption->text(); }

void GuideView::updateCaption()
{
    QString text = m_path.isEmpty() ? tr("Guide: none") : tr("Guide: %1").arg(guideName());
    if (!m_path.isEmpty() && !m_ready && !isLoading())
        text += tr(" (not loaded)");
    if (m_point && !m_path.isEmpty()) {
        const FeaturePointInfo* info = findFeaturePoint(*m_point);
        text +=
            QStringLiteral(" — %1 %2")
                .arg(QString::fromStdString(formatFeaturePointId(*m_point)), info ? qs(info->description) : QString());
        if (m_ready && !m_document->point(*m_point))
            text += tr(" (not on this guide)");
    }
    m_caption->setText(text);
    m_caption->setToolTip(text);
}

void GuideView::showPoint(FeaturePointId id)
{
    m_point = id;
    updateCaption();
    if (!m_ready)
        return;
    aimCamera();
    updateMarkers();
}

void GuideView::updateMarkers()
{
    std::vector<render::Marker> markers;
    if (m_ready && m_point) {
        // The point itself, labelled and pulsing, with the rest of its group dimmed around it for context.
        const int isolated = m_document->isolatedSurface();
        for (const FeaturePoint& p : m_document->points().points) {
            const bool current = p.id() == *m_point;
            if (!current && p.group != m_point->group)
                continue;
            const std::optional<Position> at = m_document->vertexPosition({p.surface, p.vertex});
            if (isolated >= 0 && p.surface != isolated)
                continue;
            const Position pos = at ? *at : p.position;
            markers.push_back({glm::vec3(pos.x, pos.y, pos.z),
                               current ? render::MarkerKind::Current : render::MarkerKind::Ghost,
                               current ? formatFeaturePointId(p.id()) : std::string()});
        }
    }
    m_view->setMarkers(std::move(markers));
}

void GuideView::aimCamera()
{
    const vrml::Scene* scene = m_document->scene();
    const FeaturePoint* point = m_point ? m_document->point(*m_point) : nullptr;
    if (!scene)
        return;
    const CameraPose from = poseOf(m_view->camera());
    const vrml::Bounds model = scene->bounds(true);
    if (!point) {
        // Not on this guide: the whole face, from the front.
        m_shot.reset();
        m_document->setIsolatedSurface(-1);
        m_view->setXray(false);
        m_view->setViewPreset(render::ViewPreset::Front);
        m_view->frameAll();
        return;
    }
    GuideShotInput input;
    input.id = point->id();
    const std::optional<Position> at = m_document->vertexPosition({point->surface, point->vertex});
    const Position pos = at ? *at : point->position;
    input.point = glm::vec3(pos.x, pos.y, pos.z);
    input.surface = at ? point->surface : -1;
    if (!model.empty) {
        input.modelMin = model.min;
        input.modelMax = model.max;
    }
    const vrml::Bounds surface = surfaceBounds(*scene, input.surface);
    if (!surface.empty) {
        input.surfaceMin = surface.min;
        input.surfaceMax = surface.max;
    }
    const GuideShot shot = chooseGuideShot(input);
    m_shot = shot;
    m_document->setIsolatedSurface(shot.isolatedSurface);
    m_view->setXray(shot.xray);
    // The framed box sets the clip planes and the speeds: the surface shown alone, or the whole model.
    const vrml::Bounds& framed = shot.isolatedSurface >= 0 ? surface : model;
    if (!framed.empty)
        m_view->camera().frame(framed.min, framed.max);

    m_animation->stop();
    m_from = from;
    m_to = poseOf(shot);
    // The first shot after loading jumps (there is nothing to come from); so does a hidden view.
    if (m_animation->duration() > 0 && m_aimed && isVisible()) {
        applyPose(m_view->camera(), m_from);
        m_animation->start();
    } else {
        applyPose(m_view->camera(), m_to);
    }
    m_aimed = true;
    m_view->update();
}

void GuideView::setAnimationDuration(int milliseconds)
{
    finishAnimation();
    m_animation->setDuration(std::max(0, milliseconds));
}

bool GuideView::isAnimating() const { return m_animation->state() == QAbstractAnimation::Running; }

void GuideView::finishAnimation()
{
    if (m_animation->state() == QAbstractAnimation::Running) {
        m_animation->stop();
        applyPose(m_view->camera(), m_to);
        m_view->update();
    }
}

}  // namespace fdp
