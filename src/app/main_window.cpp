#include "main_window.h"

#include "editor_actions.h"

#include "document/document.h"
#include "document/model_loader.h"
#include "views/messages_panel.h"
#include "views/preferences_dialog.h"
#include "views/shortcut_sheet.h"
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
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>
#include <QToolButton>

// The icons are compiled into the fdp_app static library; a static library's resources must be registered.
static void initResources() { Q_INIT_RESOURCE(fdpedit); }

namespace fdp {

namespace {
constexpr int kMaxRecent = 10;
const char* const kModelFilter = "VRML97 models (*.wrl *.wrl.gz *.wrz *.gz);;All files (*)";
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
    createMenus();
    createToolBar();
    createStatusBar();
    connectActions();
    m_preferences = Preferences::load();
    applyPreferences();

    connect(m_loader, &ModelLoader::progress, this, [this](double f) { m_progress->setValue(int(f * 1000)); });
    connect(m_loader, &ModelLoader::loaded, this, &MainWindow::onLoaded);
    connect(m_loader, &ModelLoader::failed, this, &MainWindow::onLoadFailed);
    connect(m_viewport, &ViewportWidget::hoverChanged, this, &MainWindow::onHover);
    connect(m_viewport, &ViewportWidget::glFailed, this, [this](const QString& message) {
        QMessageBox::critical(this, tr("OpenGL"), tr("The 3D view cannot start: %1").arg(message));
    });

    QSettings settings;
    restoreGeometry(settings.value("window/geometry").toByteArray());
    restoreState(settings.value("window/state").toByteArray());
    if (!settings.contains("window/geometry"))
        resize(1440, 900);
}

MainWindow::~MainWindow() = default;

void MainWindow::createDocks()
{
    m_surfaces = new SurfacePanel(m_document, this);
    auto* surfaceDock = new QDockWidget(tr("Surfaces"), this);
    surfaceDock->setObjectName("surfacesDock");
    surfaceDock->setWidget(m_surfaces);
    addDockWidget(Qt::RightDockWidgetArea, surfaceDock);

    m_messages = new MessagesPanel(this);
    auto* messageDock = new QDockWidget(tr("Messages"), this);
    messageDock->setObjectName("messagesDock");
    messageDock->setWidget(m_messages);
    addDockWidget(Qt::BottomDockWidgetArea, messageDock);
    messageDock->hide();
}

void MainWindow::createMenus()
{
    const EditorActions& a = *m_actions;
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(a.open);
    m_recentMenu = file->addMenu(tr("Open &recent"));
    rebuildRecentMenu();
    file->addSeparator();
    file->addAction(a.screenshot);
    file->addSeparator();
    file->addAction(a.quit);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    edit->addAction(a.preferences);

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
    bar->addAction(a.screenshot);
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
}

void MainWindow::createStatusBar()
{
    m_hoverLabel = new QLabel(this);
    m_hoverLabel->setObjectName("hoverLabel");
    m_hoverLabel->setMinimumWidth(380);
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
    m_viewport->setBackground(m_preferences.backgroundTop, m_preferences.backgroundBottom);
    m_viewport->setPickRadius(float(m_preferences.pickRadius));
    m_viewport->setPulseRate(float(m_preferences.pulseRate));
    m_viewport->setNavigationStyle(m_preferences.trackball ? render::NavigationStyle::Trackball
                                                           : render::NavigationStyle::Turntable);
}

void MainWindow::openModel(const QString& path)
{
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
        m_messages->parentWidget()->show();
    const vrml::Scene& scene = model->scene;
    m_modelLabel->setText(
        tr("%1: %2 surfaces, %3 vertices, %4 triangles%5")
            .arg(QFileInfo(path).fileName())
            .arg(scene.surfaces.size())
            .arg(QLocale().toString(qulonglong(scene.vertexCount())))
            .arg(QLocale().toString(qulonglong(scene.triangleCount())))
            .arg(model->diagnostics.empty() ? QString() : tr(", %n warning(s)", "", int(model->diagnostics.size()))));
    m_document->setModel(std::move(model));
    setWindowTitle(QStringLiteral("%1 - fdpedit").arg(QFileInfo(path).fileName()));
    addRecentFile(path);
    emit modelOpened(path);
}

void MainWindow::onLoadFailed(const QString& message, bool cancelled)
{
    m_progress->hide();
    m_cancel->hide();
    m_modelLabel->setText(cancelled ? tr("Loading cancelled") : tr("Could not open the model"));
    if (!cancelled) {
        m_messages->addError(message);
        m_messages->parentWidget()->show();
        QMessageBox::warning(this, tr("Open model"), message);
    }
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
    const QString path = QFileDialog::getOpenFileName(this, tr("Open model"), dir, tr(kModelFilter));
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
    if (!m_viewport->screenshot().save(path, "PNG"))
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
    m_loader->cancel();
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
    if (!urls.isEmpty() && urls.front().isLocalFile()) {
        openModel(urls.front().toLocalFile());
        event->acceptProposedAction();
    }
}

}  // namespace fdp
