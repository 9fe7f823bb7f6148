#include "main_window.h"

#include "detection_controller.h"
#include "editor_actions.h"
#include "editor_menus.h"
#include "lip_mode_controller.h"
#include "live_reload_controller.h"
#include "model_export_controller.h"
#include "motion_controller.h"
#include "point_markers.h"
#include "points_file_controller.h"
#include "recent_files_menu.h"
#include "recovery_controller.h"
#include "status_labels.h"
#include "suggestion_controller.h"

#include "document/autosave.h"
#include "document/document.h"
#include "document/model_loader.h"
#include "fdp/validate.h"
#include "views/feature_point_panel.h"
#include "views/guide_view.h"
#include "views/lip_panel.h"
#include "document/lip_session.h"
#include "views/messages_panel.h"
#include "views/preferences_dialog.h"
#include "views/shortcut_sheet.h"
#include "views/step_order_dialog.h"
#include "views/surface_panel.h"
#include "views/viewport_widget.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLineEdit>
#include <QMessageBox>
#include <QMimeData>
#include <QSaveFile>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>

// The icons are compiled into the fdp_app static library; a static library's resources must be registered.
static void initResources() { Q_INIT_RESOURCE(fdpedit); }

namespace fdp {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), m_document(new Document(this)), m_loader(new ModelLoader(this)),
      m_actions(std::make_unique<EditorActions>(this, m_document->undoStack()))
{
    initResources();
    setWindowTitle("fdpedit");
    setWindowIcon(QIcon(":/icons/app.svg"));
    setAcceptDrops(true);
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);
    m_viewport = new ViewportWidget(m_document, this);
    m_viewport->setObjectName("mainViewport");
    setCentralWidget(m_viewport);
    createDocks();
    m_pointsFile = new PointsFileController(m_document, m_messages, this);
    m_modelExport = new ModelExportController(m_document, m_messages, this);
    m_autosave = new Autosave(m_document);
    connect(m_autosave, &Autosave::failed, this,
            [this](const QString& message) { statusBar()->showMessage(tr("Autosave failed: %1").arg(message), 8000); });
    m_recentFiles = new RecentFilesMenu(this);
    connect(m_recentFiles, &RecentFilesMenu::openRequested, this, [this](const QString& path) { openModel(path); });
    addEditorMenus(*this, *m_actions, m_recentFiles);
    addEditorToolBar(*this, *m_actions);
    m_status = new StatusLabels(m_document, m_loader, statusBar());
    m_liveReload = new LiveReloadController(m_document, m_messages, statusBar(), this);
    connect(m_liveReload, &LiveReloadController::showMessages, this, &MainWindow::showMessages);
    m_recovery = new RecoveryController(m_document, m_autosave, m_messages, statusBar(), this);
    connect(m_recovery, &RecoveryController::openModelRequested, this,
            [this](const QString& path) { openModel(path); });
    connectActions();
    connectPointActions();
    createAssistControllers();
    createMotion();
    connectDocument();
    // The model's first frame before the guide's (GuideView::holdLoading): the guide loads once the main view has
    // shown a frame with no model loading, or the load failed.
    m_guide->holdLoading();
    m_guideRelease = connect(m_viewport, &QOpenGLWidget::frameSwapped, this, [this] {
        if (!m_loader->isRunning())
            releaseGuide();
    });
    m_preferences = Preferences::load();
    applyPreferences();
    applyWorkflowPreferences();
    updateTitle();
    m_status->updatePointLabel();

    connect(m_loader, &ModelLoader::loaded, this, &MainWindow::onLoaded);
    connect(m_loader, &ModelLoader::failed, this, &MainWindow::onLoadFailed);
    connect(m_viewport, &ViewportWidget::hoverChanged, m_status, &StatusLabels::showHover);
    connect(m_viewport, &ViewportWidget::vertexPicked, this, &MainWindow::onVertexPicked);
    connect(m_viewport, &ViewportWidget::glFailed, this, [this](const QString& message) {
        releaseGuide();
        QMessageBox::critical(this, tr("OpenGL"), tr("The 3D view cannot start: %1").arg(message));
    });

    QSettings settings;
    restoreGeometry(settings.value("window/geometry").toByteArray());
    m_layoutRestored = restoreState(settings.value("window/state").toByteArray());
    if (!settings.contains("window/geometry"))
        resize(1440, 900);
    if (!m_layoutRestored) {
        // The first layout: the guide face as tall as the point list, the right column wide enough for both.
        auto* pointDock = findChild<QDockWidget*>("pointsDock");
        resizeDocks({m_guideDock, pointDock}, {400, 480}, Qt::Vertical);
        resizeDocks({m_guideDock}, {440}, Qt::Horizontal);
    }
    // Once the window is up: a recovery file that no running editor owns is the work of one that crashed.
    QTimer::singleShot(0, m_recovery, &RecoveryController::offer);
}

MainWindow::~MainWindow() = default;

QString MainWindow::standardGuideFace()
{
    // Installed beside the executable's share folder, else the source tree this build came from.
    const QString installed =
        QCoreApplication::applicationDirPath() + QStringLiteral("/../share/fdpedit/guide_faces/standard.wrl.gz");
    if (QFileInfo::exists(installed))
        return QFileInfo(installed).canonicalFilePath();
    return QStringLiteral(FDP_SOURCE_GUIDE_FACES "/standard.wrl.gz");
}

void MainWindow::createDocks()
{
    // As in the thesis: the guide face top right, the point controls under it; the surfaces on the left.
    m_guide = new GuideView(this);
    m_guideDock = new QDockWidget(tr("Guide face"), this);
    m_guideDock->setObjectName("guideDock");
    m_guideDock->setWidget(m_guide);
    addDockWidget(Qt::RightDockWidgetArea, m_guideDock);

    // Lip mode takes the guide's place (thesis 5.3: in this mode there is no use for a guide face).
    m_lipPanel = new LipPanel(m_document->lips(), this);
    m_lipDock = new QDockWidget(tr("Lips"), this);
    m_lipDock->setObjectName("lipsDock");
    m_lipDock->setWidget(m_lipPanel);
    addDockWidget(Qt::RightDockWidgetArea, m_lipDock);
    m_lipDock->hide();

    m_pointPanel = new FeaturePointPanel(m_document, this);
    auto* pointDock = new QDockWidget(tr("Feature points"), this);
    pointDock->setObjectName("pointsDock");
    pointDock->setWidget(m_pointPanel);
    addDockWidget(Qt::RightDockWidgetArea, pointDock);

    m_surfaces = new SurfacePanel(m_document, this);
    auto* surfaceDock = new QDockWidget(tr("Surfaces"), this);
    surfaceDock->setObjectName("surfacesDock");
    surfaceDock->setWidget(m_surfaces);
    addDockWidget(Qt::LeftDockWidgetArea, surfaceDock);

    m_messages = new MessagesPanel(this);
    auto* messageDock = new QDockWidget(tr("Messages"), this);
    messageDock->setObjectName("messagesDock");
    messageDock->setWidget(m_messages);
    addDockWidget(Qt::BottomDockWidgetArea, messageDock);
    messageDock->hide();
}

void MainWindow::showMessages()
{
    auto* dock = static_cast<QDockWidget*>(m_messages->parentWidget());
    if (dock->isVisible())
        return;
    dock->show();
    // A few lines high the first time, so the 3D view keeps the space; later the artist's own size.
    if (!m_layoutRestored && !m_messagesShownBefore)
        resizeDocks({dock}, {130}, Qt::Vertical);
    m_messagesShownBefore = true;
}

void MainWindow::connectActions()
{
    const EditorActions& a = *m_actions;
    connect(a.open, &QAction::triggered, this, &MainWindow::chooseModel);
    connect(a.screenshot, &QAction::triggered, this, &MainWindow::saveScreenshot);
    connect(a.quit, &QAction::triggered, this, &QWidget::close);
    connect(a.preferences, &QAction::triggered, this, &MainWindow::editPreferences);
    const std::pair<QAction*, render::RenderMode> modes[] = {{a.textured, render::RenderMode::Textured},
                                                             {a.solid, render::RenderMode::Solid},
                                                             {a.solidWireframe, render::RenderMode::SolidWireframe},
                                                             {a.wireframe, render::RenderMode::Wireframe},
                                                             {a.points, render::RenderMode::Points}};
    for (const auto& [action, mode] : modes)
        connect(action, &QAction::triggered, m_viewport, [this, mode = mode] { m_viewport->setRenderMode(mode); });
    connect(a.xray, &QAction::toggled, m_viewport, &ViewportWidget::setXray);
    connect(a.labels, &QAction::toggled, m_viewport, &ViewportWidget::setLabels);
    connect(a.frameAll, &QAction::triggered, m_viewport, &ViewportWidget::frameAll);
    connect(a.frameVertex, &QAction::triggered, m_viewport, &ViewportWidget::frameOnVertex);
    const std::pair<QAction*, render::ViewPreset> presets[] = {
        {a.viewFront, render::ViewPreset::Front}, {a.viewBack, render::ViewPreset::Back},
        {a.viewLeft, render::ViewPreset::Left},   {a.viewRight, render::ViewPreset::Right},
        {a.viewTop, render::ViewPreset::Top},     {a.viewBottom, render::ViewPreset::Bottom}};
    for (const auto& [action, preset] : presets)
        connect(action, &QAction::triggered, m_viewport,
                [this, preset = preset] { m_viewport->setViewPreset(preset); });
    connect(a.projection, &QAction::toggled, m_viewport, [this](bool ortho) {
        m_viewport->camera().setProjection(ortho ? render::Projection::Orthographic : render::Projection::Perspective);
        m_viewport->update();
    });
    connect(a.isolate, &QAction::triggered, this, [this] {
        const int surface = surfaceForCommand();
        m_document->setIsolatedSurface(surface >= 0 && m_document->isolatedSurface() != surface ? surface : -1);
    });
    connect(a.hideSurface, &QAction::triggered, this, [this] {
        const int surface = surfaceForCommand();
        if (surface >= 0)
            m_document->setSurfaceHidden(surface, true);
    });
    connect(a.showAll, &QAction::triggered, m_document, &Document::showAllSurfaces);
    connect(a.shortcuts, &QAction::triggered, this, [this] { ShortcutSheet(m_actions->all(), this).exec(); });
    connect(a.about, &QAction::triggered, this, &MainWindow::showAbout);
}

// The surface a surface command means: the one under the cursor, else the one selected in the list.
int MainWindow::surfaceForCommand() const
{
    const int hovered = m_viewport->hover().surface;
    return hovered >= 0 ? hovered : m_surfaces->selectedSurface();
}

void MainWindow::applyPreferences()
{
    m_viewport->setMarkerStyle(m_preferences.markerStyle());
    m_lipPanel->setColors(m_preferences.lipUpperColor, m_preferences.lipLowerColor, m_preferences.lipDoubtfulColor);
    m_viewport->setBackground(m_preferences.backgroundTop, m_preferences.backgroundBottom);
    m_viewport->setPickRadius(float(m_preferences.pickRadius));
    m_viewport->setPulseRate(float(m_preferences.pulseRate));
    m_viewport->setNavigationStyle(m_preferences.trackball ? render::NavigationStyle::Trackball
                                                           : render::NavigationStyle::Turntable);
    m_liveReload->setEnabled(m_preferences.liveReload);
    m_detection->setPredictorPath(m_preferences.predictor);
}

void MainWindow::connectPointActions()
{
    const EditorActions& a = *m_actions;
    connect(a.openPoints, &QAction::triggered, m_pointsFile, &PointsFileController::choosePointsFile);
    connect(a.save, &QAction::triggered, m_pointsFile, &PointsFileController::save);
    connect(a.saveAs, &QAction::triggered, m_pointsFile, &PointsFileController::saveAs);
    connect(m_pointsFile, &PointsFileController::pointsSaved, this, [this](const QString& path) {
        const FdpFile& saved = m_document->points();
        statusBar()->showMessage(tr("Saved %1 (%2 of 84 feature points, %3 lip vertices).")
                                     .arg(QFileInfo(path).fileName())
                                     .arg(saved.points.size())
                                     .arg(saved.upperLip.size() + saved.lowerLip.size()),
                                 8000);
    });
    connect(a.exportVrml, &QAction::triggered, m_modelExport, &ModelExportController::chooseAndExport);
    connect(a.acceptPoint, &QAction::triggered, m_document, &Document::acceptCandidate);
    connect(a.clearPoint, &QAction::triggered, this, [this] {
        if (m_document->candidate())
            m_document->clearCandidate();
        else
            m_document->clearPoint(m_document->currentPoint());
    });
    connect(a.nextPoint, &QAction::triggered, m_document, &Document::goToNext);
    connect(a.previousPoint, &QAction::triggered, m_document, &Document::goToPrevious);
    connect(a.nextOpenPoint, &QAction::triggered, this, [this] {
        if (const std::optional<FeaturePointId> next = m_document->nextOpenPoint())
            m_document->setCurrentPoint(*next);
        else
            statusBar()->showMessage(tr("Every required point is defined."), 4000);
    });
    connect(a.jumpToPoint, &QAction::triggered, this, [this] {
        m_pointPanel->parentWidget()->show();
        m_pointPanel->jumpField()->setFocus(Qt::ShortcutFocusReason);
        m_pointPanel->jumpField()->selectAll();
    });
    connect(a.autoAccept, &QAction::toggled, this, [this](bool on) {
        m_preferences.autoAccept = on;
        m_preferences.save();
    });
    connect(a.validate, &QAction::triggered, this, &MainWindow::runValidation);
    connect(a.stepOrder, &QAction::triggered, this, &MainWindow::editStepOrder);
    m_pointPanel->setActions(a.previousPoint, a.nextPoint, a.acceptPoint, a.clearPoint);
}

void MainWindow::createAssistControllers()
{
    const EditorActions& a = *m_actions;
    m_suggestions = new SuggestionController(m_document, m_guide, a, this);
    connect(m_suggestions, &SuggestionController::suggestionsChanged, this, &MainWindow::updateMarkers);
    connect(m_suggestions, &SuggestionController::message, this,
            [this](const QString& text) { statusBar()->showMessage(text, 8000); });
    connect(m_suggestions, &SuggestionController::suggestionsChanged, m_status, &StatusLabels::updatePointLabel);
    m_status->setCandidateDescription([this] { return m_suggestions->describeCandidate(); });
    m_detection = new DetectionController(m_document, m_guide, m_suggestions, m_messages, statusBar(), a.detect, this);
    connect(m_detection, &DetectionController::faceFound, m_viewport, &ViewportWidget::viewFaceFront);
    connect(m_detection, &DetectionController::showMessages, this, &MainWindow::showMessages);

    m_lipMode = new LipModeController(m_document, m_viewport, a, m_guideDock, m_lipDock, this);
    m_lipPanel->setActions({a.assignUpper, a.assignLower, a.selectUndecided, a.clearSelection, a.frameMouth,
                            a.isolateLips, a.hideUpperLip, a.hideLowerLip, a.openMouthMotion, a.lipMode});
    connect(m_lipMode, &LipModeController::markersChanged, this, &MainWindow::updateMarkers);
}

void MainWindow::connectDocument()
{
    for (auto signal : {&Document::pointsReset, &Document::candidateChanged})
        connect(m_document, signal, this, &MainWindow::updateMarkers);
    connect(m_document, &Document::pointChanged, this, &MainWindow::updateMarkers);
    connect(m_document, &Document::currentPointChanged, this, [this](FeaturePointId id) {
        updateMarkers();
        m_guide->showPoint(id);
    });
    connect(m_document, &Document::modifiedChanged, this, &MainWindow::updateTitle);
    connect(m_document, &Document::pointsPathChanged, this, &MainWindow::updateTitle);
    connect(m_guide, &GuideView::guideLoaded, this, [this] { m_guide->showPoint(m_document->currentPoint()); });
    connect(m_guide, &GuideView::guideFailed, this, [this](const QString& message) {
        m_messages->addMessage(tr("Guide face: %1").arg(message), MessagesPanel::Kind::Warning);
        showMessages();
    });
}

void MainWindow::applyWorkflowPreferences()
{
    m_actions->autoAccept->setChecked(m_preferences.autoAccept);
    std::vector<FeaturePointId> order;
    for (const QString& id : m_preferences.stepOrder)
        if (const std::optional<FeaturePointId> parsed = parseFeaturePointId(id.toStdString()))
            order.push_back(*parsed);
    m_document->setStepOrder(std::move(order));

    PointProfile profile = PointProfile::allStandard();
    if (!m_preferences.profile.isEmpty()) {
        ProfileReadResult read = readProfileFile(m_preferences.profile.toStdString());
        for (const FdpDiagnostic& d : read.diagnostics)
            m_messages->addMessage(QString::fromStdString(d.format()), MessagesPanel::Kind::Warning);
        if (read.ok)
            profile = std::move(read.profile);
        else
            m_messages->addError(
                tr("The point profile %1 cannot be used; all 84 points are required.").arg(m_preferences.profile));
    }
    m_document->setProfile(std::move(profile));

    const QString guide = m_preferences.guideFace.isEmpty() ? standardGuideFace() : m_preferences.guideFace;
    if (guide != m_guide->guidePath())
        m_guide->setGuideFace(guide);
    m_motion->setGuideFace(guide);
}

void MainWindow::updateMarkers()
{
    if (m_document->lips()->isActive()) {
        m_viewport->setMarkers(lipMarkers(*m_document, [this](const glm::vec3& p) { return m_lipMode->isShown(p); }));
        return;
    }
    // Suggestions first: ghosts sit under the points.
    std::vector<render::Marker> markers = m_suggestions ? m_suggestions->markers() : std::vector<render::Marker>{};
    const std::vector<render::Marker> points = pointMarkers(*m_document);
    markers.insert(markers.end(), points.begin(), points.end());
    m_viewport->setMarkers(std::move(markers));
}

void MainWindow::updateTitle()
{
    QString title = QStringLiteral("fdpedit");
    if (m_document->model()) {
        const QString points =
            m_document->pointsPath().isEmpty() ? tr("new points") : QFileInfo(m_document->pointsPath()).fileName();
        title = QStringLiteral("%1[*] - %2 - fdpedit").arg(QFileInfo(m_document->path()).fileName(), points);
    }
    setWindowTitle(title);
    setWindowModified(m_document->isModified());
}

void MainWindow::onVertexPicked(int surface, int vertex)
{
    m_document->setCandidate({surface, vertex});
    const FeaturePointId current = m_document->currentPoint();
    if (const std::optional<FeaturePointId> owner = m_document->pointAt({surface, vertex}); owner && *owner != current)
        statusBar()->showMessage(tr("%1.%2 is already %3: one vertex for two points fails validation")
                                     .arg(surface)
                                     .arg(vertex)
                                     .arg(QString::fromStdString(formatFeaturePointId(*owner))),
                                 6000);
    if (m_actions->autoAccept->isChecked())
        m_document->acceptCandidate();
}

void MainWindow::runValidation()
{
    if (!m_document->scene())
        return;
    const ValidationReport report =
        validate(m_document->points(), geometryOf(*m_document->scene()), m_document->profile());
    m_pointPanel->setValidation(report);
    for (const ValidationIssue& issue : report.issues)
        m_messages->addMessage(QString::fromStdString(issue.message), issue.severity == ValidationIssue::Severity::Error
                                                                          ? MessagesPanel::Kind::Error
                                                                          : MessagesPanel::Kind::Warning);
    addMotionCheck();
    if (!report.issues.empty())
        showMessages();
    statusBar()->showMessage(report.passed() ? tr("Validation passed (%n warning(s)).", "", report.warningCount())
                                             : tr("Validation failed: %n error(s).", "", report.errorCount()),
                             8000);
}

void MainWindow::editStepOrder()
{
    const std::optional<std::vector<FeaturePointId>> order = StepOrderDialog::edit(m_document->stepOrder(), this);
    if (!order)
        return;
    m_document->setStepOrder(*order);
    m_preferences.stepOrder.clear();
    if (m_document->stepOrder() != Document::standardOrder())
        for (FeaturePointId id : m_document->stepOrder())
            m_preferences.stepOrder << QString::fromStdString(formatFeaturePointId(id));
    m_preferences.save();
}

void MainWindow::openModel(const QString& path, const QString& pointsPath)
{
    if (!m_pointsFile->maybeSave())
        return;
    m_pendingPoints = pointsPath;
    m_detection->cancel();
    m_status->loadStarted(path);
    m_loader->start(path);
}

void MainWindow::onLoaded(std::shared_ptr<LoadedModel> model)
{
    m_status->loadFinished();
    const QString path = QString::fromStdString(model->path);
    m_messages->setDiagnostics(model->diagnostics);
    if (!model->diagnostics.empty())
        showMessages();
    m_document->setModel(std::move(model));
    m_recentFiles->add(path);
    const QString pending = std::exchange(m_pendingPoints, QString());
    if (!m_recovery->restoreFor(path)) {
        if (!pending.isEmpty())
            m_pointsFile->openPoints(pending);
        else
            m_pointsFile->openBesideModel();
    }
    updateTitle();
    updateMarkers();
    emit modelOpened(path);
}

void MainWindow::releaseGuide()
{
    disconnect(m_guideRelease);
    m_guide->releaseLoading();
}

void MainWindow::onLoadFailed(const QString& message, bool cancelled)
{
    releaseGuide();
    m_status->loadFailed(cancelled);
    m_recovery->loadFailed();
    if (!cancelled) {
        m_messages->addError(message);
        showMessages();
        QMessageBox::warning(this, tr("Open model"), message);
    }
    // Discard at the question before the open removed the recovery file, but the points are still here, unsaved.
    m_autosave->schedule();
    emit modelFailed(message);
}

void MainWindow::chooseModel()
{
    const QString dir = QSettings().value("files/lastDirectory").toString();
    const QString path = QFileDialog::getOpenFileName(this, tr("Open model"), dir, EditorActions::modelFileFilter());
    if (path.isEmpty())
        return;
    QSettings().setValue("files/lastDirectory", QFileInfo(path).absolutePath());
    openModel(path);
}

void MainWindow::saveScreenshot()
{
    const QString suggested = m_document->path().isEmpty() ? QStringLiteral("fdpedit.png")
                                                           : QFileInfo(m_document->path()).completeBaseName() + ".png";
    const QString path = QFileDialog::getSaveFileName(this, tr("Save screenshot"), suggested, tr("PNG images (*.png)"));
    if (path.isEmpty())
        return;
    QSaveFile file(path);  // atomic: a failed save leaves an existing image as it was
    if (!file.open(QIODevice::WriteOnly) || !m_viewport->screenshot().save(&file, "PNG") || !file.commit())
        QMessageBox::warning(this, tr("Save screenshot"), tr("Could not write %1").arg(path));
    else
        statusBar()->showMessage(tr("Saved %1").arg(path), 4000);
}

void MainWindow::editPreferences()
{
    PreferencesDialog dialog(m_preferences, this);
    if (dialog.exec() != QDialog::Accepted)
        return;
    m_preferences = dialog.preferences();
    m_preferences.save();
    applyPreferences();
    applyWorkflowPreferences();
}

void MainWindow::showAbout()
{
    QMessageBox::about(this, tr("About fdpedit"),
                       tr("<b>fdpedit</b> %1<br>Marks MPEG-4 facial feature points on VRML97 face models for "
                          "Facial Motion Cloning.<br><br>%2")
                           .arg(QApplication::applicationVersion(), m_viewport->glDescription().toHtmlEscaped()));
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (!m_pointsFile->maybeSave()) {
        event->ignore();
        return;
    }
    m_loader->cancel();
    m_detection->cancel();
    QSettings settings;
    settings.setValue("window/geometry", saveGeometry());
    settings.setValue("window/state", saveState());
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
    if (event->mimeData()->hasUrls() && !event->mimeData()->urls().isEmpty() &&
        event->mimeData()->urls().front().isLocalFile())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event)
{
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.isEmpty() || !urls.front().isLocalFile())
        return;
    const QString path = urls.front().toLocalFile();
    if (path.endsWith(QLatin1String(".fdp"), Qt::CaseInsensitive)) {
        if (m_document->model() && m_pointsFile->maybeSave())
            m_pointsFile->openPoints(path);
    } else {
        openModel(path);
    }
    event->acceptProposedAction();
}

}  // namespace fdp
