#include "model_loader.h"

#include "import/model_import.h"
#include "image/sgi_image.h"

#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QMetaObject>
#include <cstring>

namespace fdp {

namespace {

// The model file as stamped before reading, then each Inline file and texture once, in the order first met.
std::vector<FileStamp> inputStamps(FileStamp model, const vrml::Scene& scene)
{
    std::vector<FileStamp> stamps{std::move(model)};
    const auto add = [&stamps](const std::string& path) {
        if (path.empty())
            return;
        for (const FileStamp& s : stamps)
            if (s.path == path)
                return;
        stamps.push_back(stampFile(path));
    };
    for (const std::string& file : scene.inlineFiles)
        add(file);
    for (const vrml::Surface& s : scene.surfaces)
        if (s.hasTexture)
            add(s.texture.path);
    return stamps;
}

}  // namespace

ModelLoader::ModelLoader(QObject* parent) : QObject(parent) { qRegisterMetaType<std::shared_ptr<fdp::LoadedModel>>(); }

ModelLoader::~ModelLoader()
{
    cancel();
    join();
}

void ModelLoader::join()
{
    if (m_thread.joinable())
        m_thread.join();
}

void ModelLoader::cancel()
{
    if (m_cancel)
        m_cancel->store(true);
}

void ModelLoader::start(const QString& path)
{
    cancel();
    join();
    m_cancel = std::make_shared<std::atomic<bool>>(false);
    m_running = true;
    auto flag = m_cancel;
    m_thread = std::thread([this, path, flag] {
        QString error;
        bool cancelled = false;
        auto model = loadNow(path, &error, &cancelled, flag.get(), [this, flag](double f) {
            if (!flag->load())
                QMetaObject::invokeMethod(
                    this, [this, f] { emit progress(f); }, Qt::QueuedConnection);
        });
        // Queued to the loader's thread; the destructor joins first, so `this` outlives the call.
        QMetaObject::invokeMethod(
            this,
            [this, model, error, cancelled] {
                m_running = false;
                if (model)
                    emit loaded(model);
                else
                    emit failed(error, cancelled);
            },
            Qt::QueuedConnection);
    });
}

std::shared_ptr<LoadedModel> ModelLoader::loadNow(const QString& path, QString* error, bool* cancelled,
                                                  const std::atomic<bool>* cancelFlag,
                                                  const std::function<void(double)>& onProgress)
{
    vrml::LoadOptions options;
    options.progress = [&](double f) {
        if (onProgress)
            onProgress(f);
        return !(cancelFlag && cancelFlag->load());
    };
    const FileStamp modelStamp = stampFile(path.toStdString());
    vrml::LoadResult result = import::loadModel(path.toStdString(), options);
    if (cancelled)
        *cancelled = result.cancelled;
    if (!result.ok()) {
        if (error)
            *error = QString::fromStdString(result.errorMessage());
        return nullptr;
    }
    auto model = std::make_shared<LoadedModel>();
    model->path = path.toStdString();
    model->scene = std::move(*result.scene);
    model->diagnostics = std::move(result.diagnostics);
    model->inputs = inputStamps(modelStamp, model->scene);
    model->textures.resize(model->scene.surfaces.size());
    for (std::size_t i = 0; i < model->scene.surfaces.size(); ++i) {
        if (cancelFlag && cancelFlag->load()) {
            if (cancelled)
                *cancelled = true;
            if (error)
                *error = path + ": loading was cancelled";
            return nullptr;
        }
        const vrml::Surface& s = model->scene.surfaces[i];
        if (!s.hasTexture || (s.texture.path.empty() && !s.texture.isPixelTexture()))
            continue;
        QString problem;
        model->textures[i] = decodeTexture(s.texture, &problem);
        if (!problem.isEmpty())
            model->diagnostics.push_back({vrml::Severity::Warning, s.texture.path, {}, problem.toStdString()});
    }
    return model;
}

image::TextureImage decodeTexture(const vrml::Texture& texture, QString* error)
{
    image::TextureImage image;
    if (texture.isPixelTexture()) {
        // VRML stores PixelTexture rows bottom to top; TextureImage wants them from the top.
        image.width = texture.width;
        image.height = texture.height;
        image.rgba.resize(texture.pixels.size());
        const std::size_t row = std::size_t(texture.width) * 4;
        for (int y = 0; y < texture.height; ++y)
            std::copy_n(texture.pixels.data() + std::size_t(texture.height - 1 - y) * row, row,
                        image.rgba.data() + std::size_t(y) * row);
        return image;
    }
    const QString path = QString::fromStdString(texture.path);
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == "rgb" || suffix == "rgba" || suffix == "bw" || suffix == "sgi" || suffix == "int" ||
        suffix == "inta") {
        QFile file(path);
        if (!file.open(QIODevice::ReadOnly)) {
            *error = "cannot read the texture: " + file.errorString();
            return {};
        }
        const QByteArray bytes = file.readAll();
        std::string message;
        if (!image::decodeSgi({reinterpret_cast<const std::uint8_t*>(bytes.constData()), std::size_t(bytes.size())},
                              image, &message)) {
            *error = "the texture is not a readable SGI image: " + QString::fromStdString(message);
            return {};
        }
        return image;
    }
    QImage decoded(path);
    if (decoded.isNull()) {
        *error = "the texture is not a readable image (PNG, JPEG, BMP or SGI)";
        return {};
    }
    decoded = decoded.convertToFormat(QImage::Format_RGBA8888);
    image.width = decoded.width();
    image.height = decoded.height();
    image.rgba.resize(std::size_t(image.width) * std::size_t(image.height) * 4);
    for (int y = 0; y < image.height; ++y)
        std::memcpy(image.rgba.data() + std::size_t(y) * std::size_t(image.width) * 4, decoded.constScanLine(y),
                    std::size_t(image.width) * 4);
    return image;
}

}  // namespace fdp
