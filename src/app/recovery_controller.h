#pragma once

#include <QObject>
#include <QString>

#include <memory>

class QLockFile;
class QStatusBar;
class QWidget;

namespace fdp {

class Autosave;
class Document;
class MessagesPanel;
struct Recovery;

// Crash recovery in the window: at start-up, a recovery file that no running editor owns is the work of one
// that crashed. offer() asks (without blocking) whether to restore it; Restore asks the window to open its
// model (openModelRequested) and, once that model is loaded, restoreFor() puts the recovered points in.
// Discard deletes the file, Later keeps it for the next start. While offered or being restored the file is
// claimed, so no other editor offers it meanwhile.
class RecoveryController : public QObject {
    Q_OBJECT
public:
    RecoveryController(Document* document, Autosave* autosave, MessagesPanel* messages, QStatusBar* statusBar,
                       QWidget* window);
    ~RecoveryController() override;

    // Looks for an orphaned recovery file and offers it; does nothing when there is none.
    void offer();
    // After a model was loaded: when it is the model being recovered, restores the recovered points and
    // returns true (the window then opens no points file); false otherwise.
    bool restoreFor(const QString& modelPath);
    // After loading a model failed: a pending recovery is kept on disk and offered again at the next start.
    void loadFailed();

signals:
    void openModelRequested(const QString& path);

private:
    bool claimOrphan();
    void ask();
    void restore();

    Document* m_document;
    Autosave* m_autosave;
    MessagesPanel* m_messages;
    QStatusBar* m_statusBar;
    QWidget* m_window;
    std::unique_ptr<Recovery> m_recovery;        // offered or being restored after a crash
    std::unique_ptr<QLockFile> m_recoveryClaim;  // so no other editor offers it meanwhile
};

}  // namespace fdp
