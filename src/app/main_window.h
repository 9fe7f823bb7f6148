#pragma once

#include "views/preferences.h"

#include <QMainWindow>
#include <memory>

class QLabel;
class QProgressBar;
class QToolButton;
class QMenu;

namespace fdp {

class Document;
class ModelLoader;
class ViewportWidget;
class SurfacePanel;
class MessagesPanel;
struct EditorActions;
struct LoadedModel;
struct HoverInfo;

// The editor window. It wires the document, the views, the panels and the actions together; the work itself
// happens in those.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    // Starts loading `path` in the background; the window shows progress and can cancel.
    void openModel(const QString& path);

    Document* document() const { return m_document; }
    ViewportWidget* viewport() const { return m_viewport; }
    SurfacePanel* surfacePanel() const { return m_surfaces; }
    const EditorActions& actions() const { return *m_actions; }
    ModelLoader* loader() const { return m_loader; }

signals:
    // After a model has been shown, or a load has failed (for tests and scripts).
    void modelOpened(const QString& path);
    void modelFailed(const QString& message);

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void createMenus();
    void createToolBar();
    void createDocks();
    void createStatusBar();
    void connectActions();
    void applyPreferences();
    void onLoaded(std::shared_ptr<LoadedModel> model);
    void onLoadFailed(const QString& message, bool cancelled);
    void onHover(const HoverInfo& hover);
    void chooseModel();
    void saveScreenshot();
    void editPreferences();
    void showAbout();
    int surfaceForCommand() const;
    void addRecentFile(const QString& path);
    void rebuildRecentMenu();

    Document* m_document;
    ModelLoader* m_loader;
    std::unique_ptr<EditorActions> m_actions;
    ViewportWidget* m_viewport;
    SurfacePanel* m_surfaces;
    MessagesPanel* m_messages;
    QMenu* m_recentMenu = nullptr;
    QLabel* m_hoverLabel;
    QLabel* m_modelLabel;
    QProgressBar* m_progress;
    QToolButton* m_cancel;
    Preferences m_preferences;
};

}  // namespace fdp
