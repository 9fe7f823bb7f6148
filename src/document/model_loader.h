#pragma once

#include "loaded_model.h"

#include <QObject>
#include <QString>

#include <atomic>
#include <memory>
#include <thread>

namespace fdp {

// Reads a model and decodes its textures on a worker thread, so the window stays responsive and a large scan
// can be cancelled. Emits progress while it reads and exactly one of loaded/failed at the end (also after
// cancel(), with `cancelled` true).
class ModelLoader : public QObject {
    Q_OBJECT
public:
    explicit ModelLoader(QObject* parent = nullptr);
    ~ModelLoader() override;

    // Starts loading `path`; a load still running is cancelled first.
    void start(const QString& path);
    void cancel();
    bool isRunning() const { return m_running; }

    // Synchronous variant for the command line and tests: the same work on the calling thread.
    static std::shared_ptr<LoadedModel> loadNow(const QString& path, QString* error, bool* cancelled = nullptr,
                                                const std::atomic<bool>* cancelFlag = nullptr,
                                                const std::function<void(double)>& onProgress = {});

signals:
    void progress(double fraction);
    void loaded(std::shared_ptr<fdp::LoadedModel> model);
    void failed(const QString& message, bool cancelled);

private:
    void join();

    std::thread m_thread;
    std::shared_ptr<std::atomic<bool>> m_cancel;
    bool m_running = false;
};

// Decodes the image a surface's texture names: PNG, JPEG and BMP through Qt, SGI (.rgb, .rgba, .bw, .sgi) with
// our own decoder, PixelTexture from its pixels. Returns an empty image and sets `error` when it cannot.
image::TextureImage decodeTexture(const vrml::Texture& texture, QString* error);

}  // namespace fdp
