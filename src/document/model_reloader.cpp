#include "model_reloader.h"

#include "document.h"
#include "model_loader.h"
#include "model_watcher.h"

namespace fdp {

ModelReloader::ModelReloader(Document* document, QObject* parent)
    : QObject(parent), m_document(document), m_watcher(new ModelWatcher(this)), m_loader(new ModelLoader(this))
{
    connect(document, &Document::sceneReplaced, this, &ModelReloader::onSceneReplaced);
    connect(m_watcher, &ModelWatcher::changed, this, &ModelReloader::onChanged);
    connect(m_watcher, &ModelWatcher::missing, this, [this] {
        if (m_document->model())
            emit modelMissing(m_document->path());
    });
    connect(m_loader, &ModelLoader::loaded, this, &ModelReloader::onLoaded);
    connect(m_loader, &ModelLoader::failed, this, &ModelReloader::onFailed);
    onSceneReplaced();
}

ModelReloader::~ModelReloader() = default;

void ModelReloader::setEnabled(bool enabled)
{
    m_watcher->setEnabled(enabled);
    if (!enabled && isReloading()) {
        m_loader->cancel();
        m_loading.clear();
    }
}

bool ModelReloader::isEnabled() const { return m_watcher->isEnabled(); }

bool ModelReloader::isReloading() const { return !m_loading.isEmpty(); }

void ModelReloader::onSceneReplaced()
{
    const LoadedModel* model = m_document->model();
    if (!m_document->isReloading() && isReloading()) {
        m_loader->cancel();  // its result is for the model that was just replaced
        m_loading.clear();
    }
    m_watcher->watch(model ? model->inputs : std::vector<FileStamp>{});
}

void ModelReloader::onChanged(const QStringList& files)
{
    if (!m_document->model() || isReloading())
        return;
    // Taken as seen: a read that fails is not repeated until the files change again.
    m_watcher->setBaseline(restamp(m_watcher->baseline()));
    m_loading = m_document->path();
    emit reloadStarted(m_loading, files);
    m_loader->start(m_loading);
}

void ModelReloader::onLoaded(std::shared_ptr<LoadedModel> model)
{
    const QString path = std::exchange(m_loading, QString());
    if (path.isEmpty() || path != m_document->path())
        return;  // cancelled, or another model was opened meanwhile
    const RematchReport report = m_document->reloadModel(std::move(model));
    emit reloaded(path, report);
}

void ModelReloader::onFailed(const QString& message, bool cancelled)
{
    const QString path = std::exchange(m_loading, QString());
    if (cancelled || path.isEmpty() || path != m_document->path())
        return;
    emit reloadFailed(path, message);
}

}  // namespace fdp
