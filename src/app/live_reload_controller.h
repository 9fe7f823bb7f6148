#pragma once

#include <QObject>
#include <QString>

class QStatusBar;

namespace fdp {

class Document;
class MessagesPanel;
class ModelReloader;
struct RematchReport;

// Live reload in the window: the document's ModelReloader (document/model_reloader.h), and what the artist is
// told when a re-exported model is read again: in the status bar at once, and in the Messages panel line by line
// (what was kept, re-indexed, moved or is to be re-placed), or that the file could not be read yet.
class LiveReloadController : public QObject {
    Q_OBJECT
public:
    LiveReloadController(Document* document, MessagesPanel* messages, QStatusBar* status, QObject* parent);

    void setEnabled(bool enabled);
    ModelReloader* reloader() const { return m_reloader; }

signals:
    // Told to the artist, for tests and scripts: after the reloaded model is in the document, or after a read
    // that failed.
    void modelReloaded(const QString& path);
    void reloadFailed(const QString& path, const QString& message);
    // The Messages panel has something the artist should see.
    void showMessages();

private:
    void onReloaded(const QString& path, const RematchReport& report);
    void onFailed(const QString& path, const QString& message);

    Document* m_document;
    MessagesPanel* m_messages;
    QStatusBar* m_status;
    ModelReloader* m_reloader;
};

}  // namespace fdp
