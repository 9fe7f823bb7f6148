#pragma once

#include <QList>
#include <QString>

class QAction;
class QActionGroup;
class QObject;
class QUndoStack;

namespace fdp {

// Every command of the main window, with its text, icon, shortcut and tooltip. Created in one place so the
// menus, the toolbar and the shortcut sheet show the same thing. Undo and redo are `undoStack`'s own actions:
// they trigger it, follow its texts and are enabled when it can undo or redo.
struct EditorActions {
    EditorActions(QObject* parent, QUndoStack* undoStack);

    QAction* open;
    QAction* openPoints;
    QAction* save;
    QAction* saveAs;
    QAction* exportVrml;
    QAction* exportAnimated;
    QAction* screenshot;
    QAction* quit;
    QAction* preferences;

    QAction* undo;
    QAction* redo;
    QAction* acceptPoint;
    QAction* clearPoint;
    QAction* nextPoint;
    QAction* previousPoint;
    QAction* nextOpenPoint;
    QAction* jumpToPoint;
    QAction* autoAccept;
    QAction* validate;
    QAction* stepOrder;

    QAction* suggest;
    QAction* detect;
    QAction* acceptAllSuggestions;
    QAction* acceptGroupSuggestions;
    QAction* mirrorPoint;
    QAction* mirrorSide;

    QAction* lipMode;
    QAction* assignUpper;
    QAction* assignLower;
    QAction* selectUndecided;
    QAction* clearSelection;
    QAction* frameMouth;
    QAction* isolateLips;
    QAction* hideUpperLip;
    QAction* hideLowerLip;
    QAction* openMouthMotion;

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

    // The File > Open filter: every model format fdpedit reads (import/model_import.h), then each one alone.
    static QString modelFileFilter();

private:
    void createFileActions(QObject* parent);
    void createPointActions(QObject* parent, QUndoStack* undoStack);
    void createSuggestionActions(QObject* parent);
    void createLipActions(QObject* parent);
    void createViewActions(QObject* parent);
    void createCameraActions(QObject* parent);
    void createSurfaceAndHelpActions(QObject* parent);
};

}  // namespace fdp
