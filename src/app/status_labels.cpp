#include "status_labels.h"

#include "document/document.h"
#include "document/model_loader.h"
#include "views/viewport_widget.h"

#include <QFileInfo>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>
#include <QStatusBar>
#include <QToolButton>

namespace fdp {

StatusLabels::StatusLabels(Document* document, ModelLoader* loader, QStatusBar* statusBar)
    : QObject(statusBar), m_document(document)
{
    m_hoverLabel = new QLabel(statusBar);
    m_hoverLabel->setObjectName("hoverLabel");
    m_hoverLabel->setMinimumWidth(380);
    m_pointLabel = new QLabel(statusBar);
    m_pointLabel->setObjectName("pointLabel");
    m_modelLabel = new QLabel(statusBar);
    m_progress = new QProgressBar(statusBar);
    m_progress->setRange(0, 1000);
    m_progress->setMaximumWidth(220);
    m_progress->setTextVisible(false);
    m_progress->hide();
    m_cancel = new QToolButton(statusBar);
    m_cancel->setText(tr("Cancel"));
    m_cancel->setToolTip(tr("Stop loading the model"));
    m_cancel->hide();
    connect(m_cancel, &QToolButton::clicked, loader, &ModelLoader::cancel);
    connect(loader, &ModelLoader::progress, this, [this](double f) { m_progress->setValue(int(f * 1000)); });
    statusBar->addWidget(m_pointLabel);
    statusBar->addWidget(m_hoverLabel);
    statusBar->addPermanentWidget(m_progress);
    statusBar->addPermanentWidget(m_cancel);
    statusBar->addPermanentWidget(m_modelLabel);

    connect(document, &Document::sceneReplaced, this, &StatusLabels::updateModelLabel);
    for (auto signal : {&Document::candidateChanged, &Document::pointsReset})
        connect(document, signal, this, &StatusLabels::updatePointLabel);
    connect(document, &Document::pointChanged, this, &StatusLabels::updatePointLabel);
    connect(document, &Document::currentPointChanged, this, &StatusLabels::updatePointLabel);
}

void StatusLabels::showHover(const HoverInfo& h)
{
    if (h.surface < 0) {
        m_hoverLabel->clear();
        return;
    }
    const vrml::Scene* scene = m_document->scene();
    const QString name = scene ? QString::fromStdString(scene->surfaces[std::size_t(h.surface)].name) : QString();
    m_hoverLabel->setText(
        tr("%1.%2  (%3)   x %4  y %5  z %6%7")
            .arg(h.surface)
            .arg(h.vertex)
            .arg(name)
            .arg(double(h.position.x()), 0, 'g', 6)
            .arg(double(h.position.y()), 0, 'g', 6)
            .arg(double(h.position.z()), 0, 'g', 6)
            .arg(h.occluded ? tr("   behind the surface, %1 from the eye").arg(double(h.viewDistance), 0, 'g', 4)
                            : QString()));
}

QString StatusLabels::pointHint() const
{
    const FeaturePointId id = m_document->currentPoint();
    if (!m_document->model())
        return {};
    if (const std::optional<VertexRef> candidate = m_document->candidate()) {
        const QString suggested = m_describeCandidate ? m_describeCandidate() : QString();
        return suggested.isEmpty() ? tr("candidate %1.%2: Enter accepts").arg(candidate->surface).arg(candidate->vertex)
                                   : tr("suggested %1.%2 (%3): Enter accepts")
                                         .arg(candidate->surface)
                                         .arg(candidate->vertex)
                                         .arg(suggested);
    }
    if (m_document->needsAttention(id))
        return tr("needs re-positioning: click its vertex");
    if (const FeaturePoint* p = m_document->point(id))
        return tr("on %1.%2").arg(p->surface).arg(p->vertex);
    return tr("click its vertex");
}

void StatusLabels::updatePointLabel()
{
    const FeaturePointId id = m_document->currentPoint();
    const FeaturePointInfo* info = findFeaturePoint(id);
    const QString hint = pointHint();
    m_pointLabel->setText(
        QStringLiteral("<b>%1</b> %2%3")
            .arg(QString::fromStdString(formatFeaturePointId(id)),
                 info ? QString::fromUtf8(info->description.data(), int(info->description.size())).toHtmlEscaped()
                      : QString(),
                 hint.isEmpty() ? QString() : QStringLiteral(" &mdash; ") + hint.toHtmlEscaped()));
}

void StatusLabels::updateModelLabel()
{
    const LoadedModel* model = m_document->model();
    if (!model)
        return;
    const vrml::Scene& scene = model->scene;
    m_modelLabel->setText(
        tr("%1: %2 surfaces, %3 vertices, %4 triangles%5")
            .arg(QFileInfo(m_document->path()).fileName())
            .arg(scene.surfaces.size())
            .arg(QLocale().toString(qulonglong(scene.vertexCount())))
            .arg(QLocale().toString(qulonglong(scene.triangleCount())))
            .arg(model->diagnostics.empty() ? QString() : tr(", %n warning(s)", "", int(model->diagnostics.size()))));
}

void StatusLabels::loadStarted(const QString& path)
{
    m_progress->setValue(0);
    m_progress->show();
    m_cancel->show();
    m_modelLabel->setText(tr("Loading %1...").arg(QFileInfo(path).fileName()));
}

void StatusLabels::loadFinished()
{
    m_progress->hide();
    m_cancel->hide();
}

void StatusLabels::loadFailed(bool cancelled)
{
    loadFinished();
    m_modelLabel->setText(cancelled ? tr("Loading cancelled") : tr("Could not open the model"));
}

}  // namespace fdp
