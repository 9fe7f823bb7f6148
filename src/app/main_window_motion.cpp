// MainWindow's motion wiring (issue 18): the MotionController, the Motion panel's dock, lip mode's Open the mouth,
// validation's motion check and File > Export animated face. Wiring only; the work is in those.
#include "main_window.h"

#include "editor_actions.h"
#include "lip_mode_controller.h"
#include "motion_controller.h"

#include "document/document.h"
#include "document/lip_session.h"
#include "motion/animated_vrml.h"
#include "motion/fap_table.h"
#include "motion/gltf_export.h"
#include "views/messages_panel.h"
#include "views/motion_panel.h"
#include "views/viewport_widget.h"

#include <QAction>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QStatusBar>

#include <algorithm>

namespace fdp {

namespace {

constexpr int kSurfaceRole = Qt::UserRole + 40;
constexpr int kVertexRole = Qt::UserRole + 41;
constexpr std::size_t kMostTearsListed = 50;

// The corner of a torn triangle that its FAP moves most: the vertex the artist should look at.
std::uint32_t tornCorner(const vrml::Surface& surface, const motion::MorphTarget* target, std::uint32_t triangle,
                         int surfaceIndex)
{
    const vrml::Triangle& t = surface.triangles[triangle];
    std::uint32_t best = t.v[0];
    float most = -1.0f;
    if (!target)
        return best;
    for (const motion::SurfaceDisplacement& d : target->surfaces) {
        if (d.surface != surfaceIndex)
            continue;
        for (std::uint32_t corner : t.v) {
            const auto it = std::lower_bound(d.vertices.begin(), d.vertices.end(), corner);
            if (it == d.vertices.end() || *it != corner)
                continue;
            const glm::vec3 offset = d.offsets[std::size_t(it - d.vertices.begin())];
            const float length = offset.x * offset.x + offset.y * offset.y + offset.z * offset.z;
            if (length > most) {
                most = length;
                best = corner;
            }
        }
    }
    return best;
}

// File > Export animated face's writer: VRML97 with the morph targets as CoordinateInterpolators and the test
// sequence playing (motion/animated_vrml.h), or glTF 2.0 with one morph target per FAP and the sequence as an
// animation (motion/gltf_export.h), by the file's suffix. False with `error` when nothing was written.
bool writeAnimatedFace(const vrml::Scene& scene, const motion::MotionSet& motion, const std::string& path,
                       std::string* error, std::vector<std::string>* warnings)
{
    const QString suffix = QString::fromStdString(path).toLower();
    motion::ExportResult result;
    if (suffix.endsWith(".glb") || suffix.endsWith(".gltf")) {
        motion::GltfOptions options;
        options.sequence = motion::standardSequence();
        options.binary = !suffix.endsWith(".gltf");
        result = motion::writeAnimatedGltf(scene, motion, path, options);
    } else {
        motion::AnimatedVrmlOptions options;
        options.sequence = motion::standardSequence();
        result = motion::writeAnimatedVrml(scene, motion, path, options);
    }
    *error = result.error;
    *warnings = result.warnings;
    return result.ok;
}

}  // namespace

void MainWindow::createMotion()
{
    const EditorActions& a = *m_actions;
    m_motion = new MotionController(m_document, m_viewport, m_messages, statusBar(), this);
    m_motionPanel = new MotionPanel(this);
    m_motionDock = new QDockWidget(tr("Motion"), this);
    m_motionDock->setObjectName("motionDock");
    m_motionDock->setWidget(m_motionPanel);
    // Beside the surfaces, as a tab: the 3D view keeps its width, the panel is one click away.
    auto* surfaceDock = findChild<QDockWidget*>("surfacesDock");
    addDockWidget(Qt::LeftDockWidgetArea, m_motionDock);
    if (surfaceDock) {
        tabifyDockWidget(surfaceDock, m_motionDock);
        surfaceDock->raise();
    }
    connect(m_motionPanel, &MotionPanel::poseEdited, m_motion, &MotionController::setPose);
    connect(m_motion, &MotionController::poseChanged, this, [this] { m_motionPanel->setPose(m_motion->pose()); });
    connect(m_motion, &MotionController::motionChanged, this, &MainWindow::updateMotionPanel);
    m_lipMode->setMotion(m_motion);
    connect(a.exportAnimated, &QAction::triggered, this, &MainWindow::exportAnimatedFace);
    connect(m_messages, &QListWidget::itemActivated, this, [this](QListWidgetItem* item) {
        if (!item->data(kSurfaceRole).isValid())
            return;
        const VertexRef vertex{item->data(kSurfaceRole).toInt(), item->data(kVertexRole).toInt()};
        const std::optional<Position> p = m_document->vertexPosition(vertex);
        if (!p)
            return;
        m_motion->setNeutral();  // the vertex is picked on the neutral face
        if (!m_document->lips()->isActive())
            m_document->setCandidate(vertex);
        m_viewport->frameOn(QVector3D(p->x, p->y, p->z));
    });
    updateMotionPanel();
}

void MainWindow::updateMotionPanel()
{
    const bool available = m_motion->motion() != nullptr;
    m_motionPanel->setAvailable(available, m_motion->unavailableReason());
    m_actions->exportAnimated->setEnabled(available);
}

void MainWindow::addMotionCheck()
{
    const motion::MotionSet* motion = m_motion->motion();
    const vrml::Scene* scene = m_document->scene();
    if (!motion || !scene) {
        m_messages->addMessage(tr("Motion check skipped: %1").arg(m_motion->unavailableReason()),
                               MessagesPanel::Kind::Note);
        return;
    }
    const motion::MotionCheckResult check = m_motion->checkMotion();
    for (const std::string& line : check.messages)
        m_messages->addMessage(tr("Motion check: %1").arg(QString::fromStdString(line)), MessagesPanel::Kind::Warning);
    std::size_t listed = 0;
    for (const motion::StretchedTriangle& tear : check.stretched) {
        if (listed++ == kMostTearsListed)
            break;
        if (tear.surface < 0 || std::size_t(tear.surface) >= scene->surfaces.size() ||
            tear.triangle >= scene->surfaces[std::size_t(tear.surface)].triangles.size())
            continue;
        const motion::FapInfo* fap = motion::findFap(tear.fap);
        const std::uint32_t vertex =
            tornCorner(scene->surfaces[std::size_t(tear.surface)], motion->find(tear.fap), tear.triangle, tear.surface);
        m_messages->addMessage(tr("Motion check: FAP %1 %2 tears at vertex %3.%4 (a triangle stretched %5x)")
                                   .arg(tear.fap)
                                   .arg(fap ? QString::fromUtf8(fap->name.data(), qsizetype(fap->name.size())) : "")
                                   .arg(tear.surface)
                                   .arg(vertex)
                                   .arg(double(tear.stretch), 0, 'f', 1),
                               MessagesPanel::Kind::Warning);
        QListWidgetItem* item = m_messages->item(m_messages->count() - 1);
        item->setData(kSurfaceRole, tear.surface);
        item->setData(kVertexRole, int(vertex));
        item->setToolTip(tr("Activate to select the vertex on the neutral face"));
    }
    if (check.stretched.size() > kMostTearsListed)
        m_messages->addMessage(
            tr("Motion check: %1 more torn triangles not listed.").arg(check.stretched.size() - kMostTearsListed),
            MessagesPanel::Kind::Warning);
    if (check.ok())
        m_messages->addMessage(tr("Motion check passed: no FAP at its full value tears the face."),
                               MessagesPanel::Kind::Note);
    else
        showMessages();
}

void MainWindow::exportAnimatedFace()
{
    const motion::MotionSet* motion = m_motion->motion();
    const vrml::Scene* scene = m_document->scene();
    if (!motion || !scene)
        return;
    const QString suggested = QFileInfo(m_document->path()).completeBaseName().section('.', 0, 0) + "-animated.wrl";
    const QString path = QFileDialog::getSaveFileName(this, tr("Export animated face"), suggested,
                                                      tr("VRML97 (*.wrl *.wrl.gz);;glTF 2.0 binary (*.glb)"));
    if (!path.isEmpty())
        exportAnimatedFaceTo(path);
}

bool MainWindow::exportAnimatedFaceTo(const QString& path)
{
    const motion::MotionSet* motion = m_motion->motion();
    const vrml::Scene* scene = m_document->scene();
    if (!motion || !scene)
        return false;
    std::string error;
    std::vector<std::string> warnings;
    const bool written = writeAnimatedFace(*scene, *motion, path.toStdString(), &error, &warnings);
    for (const std::string& warning : warnings)
        m_messages->addMessage(tr("Export animated face: %1").arg(QString::fromStdString(warning)),
                               MessagesPanel::Kind::Warning);
    if (!written) {
        m_messages->addError(tr("Export animated face: %1").arg(QString::fromStdString(error)));
        showMessages();
        statusBar()->showMessage(tr("The animated face was not written."), 8000);
        return false;
    }
    statusBar()->showMessage(tr("Wrote %1").arg(path), 8000);
    return true;
}

}  // namespace fdp
