// The loader thread and texture decoding; no GL and no window needed.
#include "document/document.h"
#include "document/model_loader.h"

#include <QCoreApplication>
#include <QGuiApplication>
#include <QImage>
#include <QSignalSpy>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <fstream>

namespace fdp {
namespace {

TEST(DecodeTexture, PngThroughQtRowsFromTheTop)
{
    QTemporaryDir dir;
    QImage image(2, 2, QImage::Format_RGBA8888);
    image.setPixelColor(0, 0, QColor(255, 0, 0));
    image.setPixelColor(1, 0, QColor(0, 255, 0));
    image.setPixelColor(0, 1, QColor(0, 0, 255));
    image.setPixelColor(1, 1, QColor(255, 255, 255));
    const QString path = dir.filePath("t.png");
    ASSERT_TRUE(image.save(path));
    vrml::Texture texture;
    texture.path = path.toStdString();
    QString error;
    const image::TextureImage decoded = decodeTexture(texture, &error);
    EXPECT_TRUE(error.isEmpty()) << error.toStdString();
    ASSERT_EQ(decoded.width, 2);
    ASSERT_EQ(decoded.height, 2);
    EXPECT_EQ(std::vector<std::uint8_t>(decoded.rgba.begin(), decoded.rgba.begin() + 8),
              (std::vector<std::uint8_t>{255, 0, 0, 255, 0, 255, 0, 255}));
}

TEST(DecodeTexture, PixelTextureIsTurnedTopDown)
{
    vrml::Texture texture;
    texture.width = 1;
    texture.height = 2;
    texture.pixels = {1, 2, 3, 4, /* top row in VRML order comes last */ 5, 6, 7, 8};
    QString error;
    const image::TextureImage decoded = decodeTexture(texture, &error);
    EXPECT_EQ(decoded.rgba, (std::vector<std::uint8_t>{5, 6, 7, 8, 1, 2, 3, 4}));
}

TEST(DecodeTexture, NotAnImageGivesAMessage)
{
    QTemporaryDir dir;
    const QString path = dir.filePath("fake.jpg");
    std::ofstream(path.toStdString()) << "not a jpeg";
    vrml::Texture texture;
    texture.path = path.toStdString();
    QString error;
    const image::TextureImage decoded = decodeTexture(texture, &error);
    EXPECT_EQ(decoded.width, 0);
    EXPECT_TRUE(error.contains("not a readable image")) << error.toStdString();
}

TEST(ModelLoader, LoadsOnAWorkerAndReportsTextureWarnings)
{
    const LoadedModel* model = nullptr;
    std::shared_ptr<LoadedModel> kept;
    ModelLoader loader;
    QSignalSpy loaded(&loader, &ModelLoader::loaded);
    loader.start(QStringLiteral(FDP_TEST_DATA_DIR "/cli/two-shapes.wrl"));
    ASSERT_TRUE(loaded.wait(10000));
    kept = loaded.front().at(0).value<std::shared_ptr<LoadedModel>>();
    model = kept.get();
    ASSERT_NE(model, nullptr);
    EXPECT_EQ(model->scene.surfaces.size(), 2u);
    ASSERT_EQ(model->textures.size(), 2u);
    EXPECT_EQ(model->textures[1].width, 0);  // eye.png is not really a PNG: a warning, no image
    bool warned = false;
    for (const vrml::Diagnostic& d : model->diagnostics)
        warned |= d.message.find("not a readable image") != std::string::npos;
    EXPECT_TRUE(warned);
    Document document;
    QSignalSpy replaced(&document, &Document::sceneReplaced);
    document.setModel(kept);
    EXPECT_EQ(replaced.size(), 1);
    EXPECT_EQ(document.surfaceCount(), 2);
    document.setIsolatedSurface(1);
    EXPECT_FALSE(document.isSurfaceVisible(0));
    document.setIsolatedSurface(-1);
    document.setSurfaceHidden(0, true);
    EXPECT_FALSE(document.isSurfaceVisible(0));
    EXPECT_TRUE(document.isSurfaceVisible(1));
}

TEST(ModelLoader, ReportsAnUnreadableModel)
{
    ModelLoader loader;
    QSignalSpy failed(&loader, &ModelLoader::failed);
    loader.start(QStringLiteral(FDP_TEST_DATA_DIR "/cli/broken.wrl"));
    ASSERT_TRUE(failed.wait(10000));
    EXPECT_TRUE(failed.front().at(0).toString().contains("broken.wrl:4:1"));
    EXPECT_FALSE(failed.front().at(1).toBool());
}

}  // namespace
}  // namespace fdp

int main(int argc, char** argv)
{
    qputenv("QT_QPA_PLATFORM", "offscreen");  // QImage and signals only: no display, no GL
    QGuiApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
