#pragma once

class QMainWindow;
class QMenu;

namespace fdp {

struct EditorActions;

// The window's menu bar: File (with `recentFiles` under Open), Edit, Points (with Lips), View (with Camera and a
// toggle for each dock the window has now), Surfaces, Help. Also adds every action to the window, so shortcuts
// work wherever the focus is, also for actions on no toolbar.
void addEditorMenus(QMainWindow& window, const EditorActions& actions, QMenu* recentFiles);
// The main toolbar ("mainToolBar"): files, undo, render modes, cameras, surfaces, suggestions, lips.
void addEditorToolBar(QMainWindow& window, const EditorActions& actions);

}  // namespace fdp
