#include "main_window.h"

#include "editor_actions.h"
#include "lip_mode_controller.h"
#include "live_reload_controller.h"
#include "suggestion_controller.h"
#include "detection_controller.h"
#include "point_markers.h"
#include "model_export_controller.h"
#include "points_file_controller.h"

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
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QLockFile>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QSaveFile>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>

// The icons are compiled into the fdp_app static library; a static library's resources must be registered.
static void initResources() { Q_INIT_RESOURCE(fdpedit); }

namespace fdp {

namespace {
constexpr int kMaxRecent = 10;
}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), m_document(new Document(this)), m_loader(new ModelLoader(this)),
      m_actions(std::make_unique<EditorActions>(this))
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
    createMenus();
    createToolBar();
    createStatusBar();
    m_liveReload = new LiveReloadController(m_document, m_messages, statusBar(), this);
    connect(m_liveReload, &LiveReloadController::showMessages, this, &MainWindow::showMessages);
    connect(m_document, &Document::sceneReplaced, this, &MainWindow::updateModelLabel);
    connectActions();
    connectPointActions();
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
    updatePointLabel();

    connect(m_loader, &ModelLoader::progress, this, [this](double f) { m_progress->setValue(int(f * 1000)); });
    connect(m_loader, &ModelLoader::loaded, this, &MainWindow::onLoaded);
    connect(m_loader, &ModelLoader::failed, this, &MainWindow::onLoadFailed);
    connect(m_viewport, &ViewportWidget::hoverChanged, this, &MainWindow::onHover);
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
    QTimer::singleShot(0, this, &MainWindow::offerRecovery);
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

void MainWindow::createMenus()
{
    const EditorActions& a = *m_actions;
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(a.open);
    m_recentMenu = file->addMenu(tr("Open &recent"));
    rebuildRecentMenu();
    file->addAction(a.openPoints);
    file->addSeparator();
    file->addAction(a.save);
    file->addAction(a.saveAs);
    file->addAction(a.exportVrml);
    file->addSeparator();
    file->addAction(a.screenshot);
    file->addSeparator();
    file->addAction(a.quit);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    edit->addAction(a.undo);
    edit->addAction(a.redo);
    edit->addSeparator();
    edit->addAction(a.preferences);

    QMenu* points = menuBar()->addMenu(tr("&Points"));
    points->addAction(a.acceptPoint);
    points->addAction(a.clearPoint);
    points->addSeparator();
    points->addAction(a.previousPoint);
    points->addAction(a.nextPoint);
    points->addAction(a.nextOpenPoint);
    points->addAction(a.jumpToPoint);
    points->addSeparator();
    points->addAction(a.autoAccept);
    points->addAction(a.stepOrder);
    points->addSeparator();
    for (QAction* action :
         {a.suggest, a.detect, a.acceptAllSuggestions, a.acceptGroupSuggestions, a.mirrorPoint, a.mirrorSide})
        points->addAction(action);
    points->addSeparator();
    points->addAction(a.validate);
    points->addSeparator();
    points->addAction(a.lipMode);
    QMenu* lips = points->addMenu(tr("&Lips"));
    for (QAction* action : {a.assignUpper, a.assignLower, a.selectUndecided, a.clearSelection, a.frameMouth,
                            a.isolateLips, a.hideUpperLip, a.hideLowerLip})
        lips->addAction(action);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    for (QAction* mode : a.modes->actions())
        view->addAction(mode);
    view->addSeparator();
    view->addAction(a.xray);
    view->addAction(a.labels);
    view->addSeparator();
    view->addAction(a.frameAll);
    view->addAction(a.frameVertex);
    QMenu* cameras = view->addMenu(tr("&Camera"));
    for (QAction* c : {a.viewFront, a.viewBack, a.viewLeft, a.viewRight, a.viewTop, a.viewBottom})
        cameras->addAction(c);
    cameras->addSeparator();
    cameras->addAction(a.projection);
    view->addSeparator();
    for (QDockWidget* dock : findChildren<QDockWidget*>())
        view->addAction(dock->toggleViewAction());

    QMenu* surfaces = menuBar()->addMenu(tr("&Surfaces"));
    surfaces->addAction(a.isolate);
    surfaces->addAction(a.hideSurface);
    surfaces->addAction(a.showAll);

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(a.shortcuts);
    help->addAction(a.about);

    // Shortcuts work wherever the focus is in the window, also for actions not on a toolbar.
    addActions(a.all());
}

void MainWindow::createToolBar()
{
    const EditorActions& a = *m_actions;
    QToolBar* bar = addToolBar(tr("Tools"));
    bar->setObjectName("mainToolBar");
    bar->setIconSize(QSize(22, 22));
    bar->addAction(a.open);
    bar->addAction(a.save);
    bar->addAction(a.undo);
    bar->addAction(a.redo);
    bar->addSeparator();
    for (QAction* mode : a.modes->actions())
        bar->addAction(mode);
    bar->addSeparator();
    bar->addAction(a.xray);
    bar->addAction(a.labels);
    bar->addSeparator();
    bar->addAction(a.frameAll);
    bar->addAction(a.viewFront);
    bar->addAction(a.viewLeft);
    bar->addAction(a.viewTop);
    bar->addAction(a.projection);
    bar->addSeparator();
    bar->addAction(a.isolate);
    bar->addAction(a.showAll);
    bar->addSeparator();
    bar->addAction(a.suggest);
    bar->addAction(a.mirrorPoint);
    bar->addAction(a.validate);
    bar->addAction(a.lipMode);
    bar->addAction(a.screenshot);
}

void MainWindow::createStatusBar()
{
    m_hoverLabel = new QLabel(this);
    m_hoverLabel->setObjectName("hoverLabel");
    m_hoverLabel->setMinimumWidth(380);
    m_pointLabel = new QLabel(this);
    m_pointLabel->setObjectName("pointLabel");
    m_modelLabel = new QLabel(this);
    m_progress = new QProgressBar(this);
    m_progress->setRange(0, 1000);
    m_progress->setMaximumWidth(220);
    m_progress->setTextVisible(false);
    m_progress->hide();
    m_cancel = new QToolButton(this);
    m_cancel->setText(tr("Cancel"));
    m_cancel->setToolTip(tr("Stop loading the model"));
    m_cancel->hide();
    connect(m_cancel, &QToolButton::clicked, m_loader, &ModelLoader::cancel);
    statusBar()->addWidget(m_pointLabel);
    statusBar()->addWidget(m_hoverLabel);
    statusBar()->addPermanentWidget(m_progress);
    statusBar()->addPermanentWidget(m_cancel);
    statusBar()->addPermanentWidget(m_modelLabel);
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
    QUndoStack* undo = m_document->undoStack();
    connect(a.undo, &QAction::triggered, undo, &QUndoStack::undo);
    connect(a.redo, &QAction::triggered, undo, &QUndoStack::redo);
    connect(undo, &QUndoStack::canUndoChanged, a.undo, &QAction::setEnabled);
    connect(undo, &QUndoStack::canRedoChanged, a.redo, &QAction::setEnabled);
    QAction* undoAction = a.undo;
    QAction* redoAction = a.redo;
    connect(undo, &QUndoStack::undoTextChanged, undoAction, [undoAction](const QString& text) {
        undoAction->setText(text.isEmpty() ? tr("&Undo") : tr("&Undo %1").arg(text));
    });
    connect(undo, &QUndoStack::redoTextChanged, redoAction, [redoAction](const QString& text) {
        redoAction->setText(text.isEmpty() ? tr("&Redo") : tr("&Redo %1").arg(text));
    });
    a.undo->setEnabled(false);
    a.redo->setEnabled(false);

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

    m_suggestions = new SuggestionController(m_document, m_guide, a, this);
    connect(m_suggestions, &SuggestionController::suggestionsChanged, this, &MainWindow::updateMarkers);
    connect(m_suggestions, &SuggestionController::message, this,
            [this](const QString& text) { statusBar()->showMessage(text, 8000); });
    connect(m_suggestions, &SuggestionController::suggestionsChanged, this, &MainWindow::updatePointLabel);
    m_detection = new DetectionController(m_document, m_guide, m_suggestions, m_messages, statusBar(), a.detect, this);
    connect(m_detection, &DetectionController::faceFound, m_viewport, &ViewportWidget::viewFaceFront);
    connect(m_detection, &DetectionController::showMessages, this, &MainWindow::showMessages);

    m_lipMode = new LipModeController(m_document, m_viewport, a, m_guideDock, m_lipDock, this);
    m_lipPanel->setActions({a.assignUpper, a.assignLower, a.selectUndecided, a.clearSelection, a.frameMouth,
                            a.isolateLips, a.hideUpperLip, a.hideLowerLip, a.lipMode});
    connect(m_lipMode, &LipModeController::markersChanged, this, &MainWindow::updateMarkers);
    connect(m_document, &Document::pointChanged, this, [this] {
        const bool all = m_document->requiredDefinedCount() == m_document->requiredCount();
        if (all && !m_allRequiredDefined && !m_document->undoStack()->isClean() && m_document->model())
            m_lipMode->offerLipCheck();
        m_allRequiredDefined = all;
    });
    connect(m_document, &Document::pointsReset, this,
            [this] { m_allRequiredDefined = m_document->requiredDefinedCount() == m_document->requiredCount(); });

    for (auto signal : {&Document::pointsReset, &Document::candidateChanged})
        connect(m_document, signal, this, &MainWindow::updateMarkers);
    connect(m_document, &Document::pointChanged, this, &MainWindow::updateMarkers);
    connect(m_document, &Document::candidateChanged, this, &MainWindow::updatePointLabel);
    connect(m_document, &Document::pointChanged, this, &MainWindow::updatePointLabel);
    connect(m_document, &Document::pointsReset, this, &MainWindow::updatePointLabel);
    connect(m_document, &Document::currentPointChanged, this, [this](FeaturePointId id) {
        updateMarkers();
        updatePointLabel();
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
}

void MainWindow::updatePointLabel()
{
    const FeaturePointId id = m_document->currentPoint();
    const FeaturePointInfo* info = findFeaturePoint(id);
    QString hint;
    if (!m_document->model())
        hint = QString();
    else if (const std::optional<VertexRef> candidate = m_document->candidate()) {
        const QString suggested = m_suggestions ? m_suggestions->describeCandidate() : QString();
        hint = suggested.isEmpty() ? tr("candidate %1.%2: Enter accepts").arg(candidate->surface).arg(candidate->vertex)
                                   : tr("suggested %1.%2 (%3): Enter accepts")
                                         .arg(candidate->surface)
                                         .arg(candidate->vertex)
                                         .arg(suggested);
    } else if (m_document->needsAttention(id))
        hint = tr("needs re-positioning: click its vertex");
    else if (const FeaturePoint* p = m_document->point(id))
        hint = tr("on %1.%2").arg(p->surface).arg(p->vertex);
    else
        hint = tr("click its vertex");
    m_pointLabel->setText(
        QStringLiteral("<b>%1</b> %2%3")
            .arg(QString::fromStdString(formatFeaturePointId(id)),
                 info ? QString::fromUtf8(info->description.data(), int(info->description.size())).toHtmlEscaped()
                      : QString(),
                 hint.isEmpty() ? QString() : QStringLiteral(" &mdash; ") + hint.toHtmlEscaped()));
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
    m_progress->setValue(0);
    m_progress->show();
    m_cancel->show();
    m_modelLabel->setText(tr("Loading %1...").arg(QFileInfo(path).fileName()));
    m_loader->start(path);
}

void MainWindow::onLoaded(std::shared_ptr<LoadedModel> model)
{
    m_progress->hide();
    m_cancel->hide();
    const QString path = QString::fromStdString(model->path);
    m_messages->setDiagnostics(model->diagnostics);
    if (!model->diagnostics.empty())
        showMessages();
    m_document->setModel(std::move(model));
    addRecentFile(path);
    const QString pending = std::exchange(m_pendingPoints, QString());
    if (m_recovery && QFileInfo(path).absoluteFilePath() == m_recovery->modelPath)
        restoreRecovery();
    else if (!pending.isEmpty())
        m_pointsFile->openPoints(pending);
    else
        m_pointsFile->openBesideModel();
    updateTitle();
    updateMarkers();
    emit modelOpened(path);
}

void MainWindow::updateModelLabel()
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

void MainWindow::releaseGuide()
{
    disconnect(m_guideRelease);
    m_guide->releaseLoading();
}

void MainWindow::onLoadFailed(const QString& message, bool cancelled)
{
    releaseGuide();
    m_progress->hide();
    m_cancel->hide();
    m_modelLabel->setText(cancelled ? tr("Loading cancelled") : tr("Could not open the model"));
    if (m_recovery) {
        m_messages->addMessage(tr("The recovered points are kept and offered again at the next start."),
                               MessagesPanel::Kind::Warning);
        m_recovery.reset();
        m_recoveryClaim.reset();
    }
    if (!cancelled) {
        m_messages->addError(message);
        showMessages();
        QMessageBox::warning(this, tr("Open model"), message);
    }
    // Discard at the question before the open removed the recovery file, but the points are still here, unsaved.
    m_autosave->schedule();
    emit modelFailed(message);
}

void MainWindow::onHover(const HoverInfo& h)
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

void MainWindow::addRecentFile(const QString& path)
{
    QSettings settings;
    QStringList recent = settings.value("files/recent").toStringList();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    recent.removeAll(absolute);
    recent.prepend(absolute);
    while (recent.size() > kMaxRecent)
        recent.removeLast();
    settings.setValue("files/recent", recent);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu()
{
    m_recentMenu->clear();
    const QStringList recent = QSettings().value("files/recent").toStringList();
    for (const QString& path : recent) {
        QAction* a = m_recentMenu->addAction(QFileInfo(path).fileName(), this, [this, path] { openModel(path); });
        a->setToolTip(path);
        a->setStatusTip(path);
    }
    m_recentMenu->setEnabled(!recent.isEmpty());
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

void MainWindow::offerRecovery()
{
    for (const QString& file : findOrphanedRecoveries(m_autosave->directory())) {
        std::unique_ptr<QLockFile> claim = claimRecovery(file);
        QString error;
        std::optional<Recovery> recovery = claim ? readRecovery(file, &error) : std::nullopt;
        if (!recovery) {
            if (!error.isEmpty())
                m_messages->addMessage(tr("Recovery: %1").arg(error), MessagesPanel::Kind::Warning);
            continue;
        }
        m_recoveryClaim = std::move(claim);
        m_recovery = std::make_unique<Recovery>(std::move(*recovery));
        break;
    }
    if (!m_recovery)
        return;
    const Recovery& r = *m_recovery;
    // Window-modal but not blocking: the window is usable behind it, and nothing waits on it.
    auto* box = new QMessageBox(QMessageBox::Question, tr("Recover unsaved points"),
                                tr("fdpedit did not close properly last time. Its unsaved feature points were kept."),
                                QMessageBox::NoButton, this);
    box->setObjectName("recoveryOffer");
    box->setInformativeText(
        tr("Model: %1\nPoints file: %2\nAutosaved: %3\n\nRestore opens the model with these points; you then save "
           "them. Later asks again at the next start.")
            .arg(r.modelPath, r.pointsPath.isEmpty() ? tr("(new points, not saved yet)") : r.pointsPath,
                 QLocale().toString(r.time.toLocalTime(), QLocale::LongFormat)));
    QPushButton* restore = box->addButton(tr("Restore"), QMessageBox::AcceptRole);
    QPushButton* discard = box->addButton(tr("Discard"), QMessageBox::DestructiveRole);
    box->addButton(tr("Later"), QMessageBox::RejectRole);
    box->setDefaultButton(restore);
    box->setAttribute(Qt::WA_DeleteOnClose);
    connect(box, &QMessageBox::finished, this, [this, box, restore, discard] {
        if (box->clickedButton() == restore && m_recovery) {
            openModel(m_recovery->modelPath);
            return;
        }
        if (box->clickedButton() == discard && m_recovery)
            removeRecovery(m_recovery->file);
        m_recovery.reset();
        m_recoveryClaim.reset();
    });
    box->open();
}

void MainWindow::restoreRecovery()
{
    const std::unique_ptr<Recovery> r = std::move(m_recovery);
    m_document->restorePoints(r->points, r->pointsPath);
    m_document->setCurrentPoint(r->current);
    // Ours now: written to this editor's recovery file before the old one goes.
    if (m_autosave->saveNow())
        removeRecovery(r->file);
    m_recoveryClaim.reset();
    m_messages->addMessage(tr("Restored the unsaved points autosaved %1; save them to keep them.")
                               .arg(QLocale().toString(r->time.toLocalTime(), QLocale::ShortFormat)),
                           MessagesPanel::Kind::Note);
    statusBar()->showMessage(tr("Recovered points restored: save to keep them."), 8000);
}

}  // namespace fdp
