// The viewport on a heavy model (over Renderer::kDefaultSceneCacheTriangles) in the real widget under Xvfb:
// while a drag moves the camera it asks for interactive (single-sampled) frames, the frame after the release is
// drawn at full quality, over several frames the widget asks for itself (the progressive frame at rest), and
// frames in which only the markers change reuse the scene layer.
#include "document/document.h"
#include "document/model_loader.h"
#include "facegen/face_generator.h"
#include "views/viewport_widget.h"

#include <QTemporaryDir>
#include <QTest>

#include <gtest/gtest.h>

namespace fdp {
namespace {

TEST(ViewportQuality, DragsDrawFastTheRestingFrameFullAndMarkerFramesReuse)
{
    QTemporaryDir dir;
    facegen::FaceOptions options;
    options.targetVertices = 60000;  // about 118k triangles
    ASSERT_TRUE(facegen::writeVrmlFile(facegen::generateFace(options), dir.filePath("heavy.wrl").toStdString()));
    QString error;
    auto model = ModelLoader::loadNow(dir.filePath("heavy.wrl"), &error);
    ASSERT_TRUE(model) << error.toStdString();
    ASSERT_GE(model->scene.triangleCount(), render::Renderer::kDefaultSceneCacheTriangles);

    Document document;
    document.setModel(model);
    ViewportWidget view(&document);
    view.resize(400, 300);
    view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
    view.frameAll();
    const auto paint = [&] {
        view.repaint();
        QTest::qWait(30);
    };
    paint();
    const render::Renderer::FrameStats* stats = view.frameStats();
    ASSERT_NE(stats, nullptr);
    const render::Renderer::FrameStats before = *stats;

    const QPoint centre(200, 150);
    QTest::mousePress(&view, Qt::MiddleButton, {}, centre);
    QTest::mouseMove(&view, centre + QPoint(30, 0));
    paint();
    EXPECT_GT(stats->interactiveFrames, before.interactiveFrames) << "an orbit drag draws interactive frames";
    const std::uint64_t drawsWhileMoving = stats->sceneDraws;
    const std::uint64_t interactive = stats->interactiveFrames;
    QTest::mouseRelease(&view, Qt::MiddleButton, {}, centre + QPoint(30, 0));
    paint();
    EXPECT_EQ(stats->interactiveFrames, interactive) << "the frame after the release is at full quality";
    EXPECT_GT(stats->refineSteps, before.refineSteps) << "drawn progressively, the coarse layer shown meanwhile";
    // Nobody asks for frames now: the widget does, until the full-quality layer is finished and shown.
    EXPECT_TRUE(QTest::qWaitFor(
        [&] { return stats->sceneDraws > drawsWhileMoving && stats->reusedFrames > before.reusedFrames; }, 10000));
    EXPECT_EQ(stats->interactiveFrames, interactive);

    const std::uint64_t reusedBefore = stats->reusedFrames;
    paint();  // nothing moved: only the markers and the pulse could have changed
    EXPECT_GT(stats->reusedFrames, reusedBefore);
}

}  // namespace
}  // namespace fdp
