#include "editor_menus.h"

#include "editor_actions.h"

#include <QAction>
#include <QActionGroup>
#include <QCoreApplication>
#include <QDockWidget>
#include <QMainWindow>
#include <QMenuBar>
#include <QToolBar>

namespace fdp {

namespace {

// The menus keep the translation context they had as part of MainWindow.
QString tr(const char* text) { return QCoreApplication::translate("fdp::MainWindow", text); }

void addFileMenu(QMenuBar* bar, const EditorActions& a, QMenu* recentFiles)
{
    QMenu* file = bar->addMenu(tr("&File"));
    file->addAction(a.open);
    file->addMenu(recentFiles);
    file->addAction(a.openPoints);
    file->addSeparator();
    file->addAction(a.save);
    file->addAction(a.saveAs);
    file->addAction(a.exportVrml);
    file->addAction(a.exportAnimated);
    file->addSeparator();
    file->addAction(a.screenshot);
    file->addSeparator();
    file->addAction(a.quit);
}

void addEditMenu(QMenuBar* bar, const EditorActions& a)
{
    QMenu* edit = bar->addMenu(tr("&Edit"));
    edit->addAction(a.undo);
    edit->addAction(a.redo);
    edit->addSeparator();
    edit->addAction(a.preferences);
}

void addPointsMenu(QMenuBar* bar, const EditorActions& a)
{
    QMenu* points = bar->addMenu(tr("&Points"));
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
                            a.isolateLips, a.hideUpperLip, a.hideLowerLip, a.openMouthMotion})
        lips->addAction(action);
}

void addViewMenu(QMainWindow& window, const EditorActions& a)
{
    QMenu* view = window.menuBar()->addMenu(tr("&View"));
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
    for (QDockWidget* dock : window.findChildren<QDockWidget*>())
        view->addAction(dock->toggleViewAction());
}

}  // namespace

void addEditorMenus(QMainWindow& window, const EditorActions& a, QMenu* recentFiles)
{
    QMenuBar* bar = window.menuBar();
    addFileMenu(bar, a, recentFiles);
    addEditMenu(bar, a);
    addPointsMenu(bar, a);
    addViewMenu(window, a);
    QMenu* surfaces = bar->addMenu(tr("&Surfaces"));
    surfaces->addAction(a.isolate);
    surfaces->addAction(a.hideSurface);
    surfaces->addAction(a.showAll);
    QMenu* help = bar->addMenu(tr("&Help"));
    help->addAction(a.shortcuts);
    help->addAction(a.about);
    // Shortcuts work wherever the focus is in the window, also for actions not on a toolbar.
    window.addActions(a.all());
}

void addEditorToolBar(QMainWindow& window, const EditorActions& a)
{
    QToolBar* bar = window.addToolBar(tr("Tools"));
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

}  // namespace fdp
