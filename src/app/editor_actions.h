#pragma once

#include <QList>

class QAction;
class QActionGroup;
class QObject;

namespace fdp {

// Every command of the main window, with its text, icon, shortcut and tooltip. Created in one place so the
// menus, the toolbar and the shortcut sheet show the same thing.
struct EditorActions {
    explicit EditorActions(QObject* parent);

    QAction* open;
    QAction* screenshot;
    QAction* quit;
    QAction* preferences;

    QActionGroup* modes;
    QAction* textured;
    QAction* solid;
    QAction* solidWireframe;
    QAction* wireframe;
    QAction* points;
    QAction* xray;
    QAction* labels;

    QAction* frameAll;
    QAction* frameVertex;
    QAction* viewFront;
    QAction* viewBack;
    QAction* viewLeft;
    QAction* viewRight;
    QAction* viewTop;
    QAction* viewBottom;
    QAction* projection;

    QAction* isolate;
    QAction* hideSurface;
    QAction* showAll;

    QAction* shortcuts;
    QAction* about;

    QList<QAction*> all() const;
};

}  // namespace fdp
