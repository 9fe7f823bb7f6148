#pragma once

#include "views/preferences.h"

#include <QMainWindow>
#include <memory>

class QDockWidget;

namespace fdp {

class Document;
class ModelLoader;
class ViewportWidget;
class SurfacePanel;
class MessagesPanel;
class FeaturePointPanel;
class GuideView;
class PointsFileController;
class ModelExportController;
class LipModeController;
class SuggestionController;
class DetectionController;
class LiveReloadController;
class LipPanel;
class MotionController;
class MotionPanel;
class Autosave;
class RecentFilesMenu;
class RecoveryController;
class StatusLabels;
struct EditorActions;
struct LoadedModel;

// The editor window. It wires the document, the views, the panels and the actions together; the work itself
// happens in those.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    // Starts loading `path` in the background; the window shows progress and can cancel. When the current
    // points are modified, asks first. With `pointsPath`, opens those points with the model; without, the
    // .fdp beside the model when there is one.
    void openModel(const QString& path, const QString& pointsPath = {});

    Document* document() const { return m_document; }
    ViewportWidget* viewport() const { return m_viewport; }
    SurfacePanel* surfacePanel() const { return m_surfaces; }
    const EditorActions& actions() const { return *m_actions; }
    ModelLoader* loader() const { return m_loader; }
    FeaturePointPanel* pointPanel() const { return m_pointPanel; }
    GuideView* guideView() const { return m_guide; }
    PointsFileController* pointsFile() const { return m_pointsFile; }
    ModelExportController* modelExport() const { return m_modelExport; }
    LipModeController* lipMode() const { return m_lipMode; }
    SuggestionController* suggestions() const { return m_suggestions; }
    DetectionController* detection() const { return m_detection; }
    LiveReloadController* liveReload() const { return m_liveReload; }
    LipPanel* lipPanel() const { return m_lipPanel; }
    Autosave* autosave() const { return m_autosave; }
    RecoveryController* recovery() const { return m_recovery; }
    MotionController* motion() const { return m_motion; }
    MotionPanel* motionPanel() const { return m_motionPanel; }
    // File > Export animated face without the file dialog: VRML97 (.wrl, .wrl.gz) or glTF 2.0 (.glb, .gltf) by the
    // suffix. False (the Messages panel says why) when there is no motion or nothing was written.
    bool exportAnimatedFaceTo(const QString& path);
    // The guide face used when the preferences name none: guide_faces/standard.wrl.gz.
    static QString standardGuideFace();

signals:
    // After a model has been shown, or a load has failed (for tests and scripts).
    void modelOpened(const QString& path);
    void modelFailed(const QString& message);

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void showMessages();
    void createDocks();
    void connectActions();
    void applyPreferences();
    void onLoaded(std::shared_ptr<LoadedModel> model);
    void onLoadFailed(const QString& message, bool cancelled);
    void releaseGuide();
    void chooseModel();
    void saveScreenshot();
    void editPreferences();
    void showAbout();
    int surfaceForCommand() const;
    void connectPointActions();
    // Suggestions, detection and lip mode, with their actions.
    void createAssistControllers();
    // The markers, the title and the guide follow the document.
    void connectDocument();
    void updateMarkers();
    void updateTitle();
    void onVertexPicked(int surface, int vertex);
    void runValidation();
    void editStepOrder();
    void applyWorkflowPreferences();
    // The cloned motion, the Motion panel and dock, lip mode's Open the mouth, Export animated face
    // (main_window_motion.cpp).
    void createMotion();
    void updateMotionPanel();
    // Validation's motion check into the Messages panel: one line per tear, naming the FAP and the vertex.
    void addMotionCheck();
    void exportAnimatedFace();

    Document* m_document;
    ModelLoader* m_loader;
    std::unique_ptr<EditorActions> m_actions;
    ViewportWidget* m_viewport;
    SurfacePanel* m_surfaces;
    MessagesPanel* m_messages;
    FeaturePointPanel* m_pointPanel;
    GuideView* m_guide;
    PointsFileController* m_pointsFile;
    ModelExportController* m_modelExport;
    LipModeController* m_lipMode = nullptr;
    SuggestionController* m_suggestions = nullptr;
    DetectionController* m_detection = nullptr;
    LiveReloadController* m_liveReload = nullptr;
    LipPanel* m_lipPanel = nullptr;
    MotionController* m_motion = nullptr;
    MotionPanel* m_motionPanel = nullptr;
    QDockWidget* m_motionDock = nullptr;
    QDockWidget* m_guideDock = nullptr;
    QDockWidget* m_lipDock = nullptr;
    bool m_layoutRestored = false;  // the window state of the last session was restored
    QMetaObject::Connection m_guideRelease;
    bool m_messagesShownBefore = false;
    QString m_pendingPoints;  // to open when the model being loaded arrives
    Autosave* m_autosave;
    RecoveryController* m_recovery = nullptr;
    RecentFilesMenu* m_recentFiles = nullptr;
    StatusLabels* m_status = nullptr;
    Preferences m_preferences;
};

}  // namespace fdp
