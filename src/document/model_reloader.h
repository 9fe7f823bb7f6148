#pragma once

#include "fdp/rematch.h"

#include <QObject>
#include <QString>
#include <QStringList>

#include <memory>

namespace fdp {

class Document;
class ModelLoader;
class ModelWatcher;
struct LoadedModel;

// Live reload (thesis 3.4: "a small change in a 3D editor must be equally visible in the .fdp editor"). Watches
// the files the document's model was read from; when an exporter has rewritten them and they have settled, reads
// the model again in the background and hands it to Document::reloadModel, which re-matches the points and lip
// lists as one undo step. A file that does not read (caught half-written, or broken) leaves the model on screen
// and is read again at its next change. Opening another model re-targets the watch; a reload still running for
// the old one is dropped.
class ModelReloader : public QObject {
    Q_OBJECT
public:
    explicit ModelReloader(Document* document, QObject* parent = nullptr);
    ~ModelReloader() override;

    void setEnabled(bool enabled);
    bool isEnabled() const;
    bool isReloading() const;
    ModelWatcher* watcher() const { return m_watcher; }

signals:
    // The files changed and settled; the model is being read again.
    void reloadStarted(const QString& modelPath, const QStringList& changedFiles);
    // The new model is on screen and the points were re-matched (`report`: what became of each).
    void reloaded(const QString& modelPath, const fdp::RematchReport& report);
    // The changed files could not be read; the model read before stays. `message` is the reader's first error.
    void reloadFailed(const QString& modelPath, const QString& message);
    // The model file is gone (deleted or renamed away); the model on screen stays, and is read again if it
    // comes back.
    void modelMissing(const QString& modelPath);

private:
    void onSceneReplaced();
    void onChanged(const QStringList& files);
    void onLoaded(std::shared_ptr<LoadedModel> model);
    void onFailed(const QString& message, bool cancelled);

    Document* m_document;
    ModelWatcher* m_watcher;
    ModelLoader* m_loader;
    QString m_loading;  // the model path being read again, empty when none
};

}  // namespace fdp
