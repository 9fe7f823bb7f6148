// The guide view under Xvfb: a generated face with an .fdp of its landmarks; the shown point is on screen after
// showPoint, side views look from the right side, the tongue is isolated, a missing .fdp is reported, and a
// click picks nothing.
#include "views/guide_view.h"

#include "document/document.h"
#include "facegen/face_generator.h"
#include "fdp/fdp_file.h"
#include "views/viewport_widget.h"

#include <QApplication>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <gtest/gtest.h>

namespace fdp {
namespace {

class GuideViewTest : public ::testing::Test {
protected:
    static void SetUpTestSuite()
    {
        dir = new QTemporaryDir;
        facegen::FaceOptions options;
        options.targetVertices = 6000;
        face = new facegen::FaceModel(facegen::generateFace(options));
        ASSERT_TRUE(facegen::writeVrmlFile(*face, dir->filePath("guide.wrl").toStdString()));
        FdpFile points;
        for (const facegen::Landmark& l : face->landmarks) {
            const std::optional<FeaturePointId> id = parseFeaturePointId(l.id);
            ASSERT_TRUE(id);
            const glm::vec3 p = face->surfaces[std::size_t(l.surface)].positions[std::size_t(l.vertex)];
            points.points.push_back({id->group, id->index, {p.x, p.y, p.z}, l.surface, l.vertex});
        }
        std::string error;
        ASSERT_TRUE(writeFdpFile(points, dir->filePath("guide.fdp").toStdString(), &error)) << error;
        ASSERT_TRUE(facegen::writeVrmlFile(*face, dir->filePath("no-points.wrl").toStdString()));
    }
    static void TearDownTestSuite()
    {
        delete face;
        delete dir;
    }

    void SetUp() override
    {
        guide = std::make_unique<GuideView>();
        guide->resize(420, 340);
        guide->setAnimationDuration(0);
        guide->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(guide.get()));
    }

    void load()
    {
        QSignalSpy loaded(guide.get(), &GuideView::guideLoaded);
        guide->setGuideFace(dir->filePath("guide.wrl"));
        ASSERT_TRUE(loaded.wait(20000)) << guide->message().toStdString();
        ASSERT_TRUE(guide->isReady());
    }

    // Where the guide's point appears in its viewport; (-1, -1) when not in view.
    QPointF onScreen(const char* id)
    {
        const FeaturePoint* p = guide->document()->point(*parseFeaturePointId(id));
        if (!p)
            return {-1, -1};
        return guide->viewport()->screenPosition(p->surface, p->vertex);
    }
    bool inside(QPointF at) const
    {
        const QRectF rect = QRectF(guide->viewport()->rect()).adjusted(4, 4, -4, -4);
        return rect.contains(at);
    }

    static QTemporaryDir* dir;
    static facegen::FaceModel* face;
    std::unique_ptr<GuideView> guide;
};

QTemporaryDir* GuideViewTest::dir = nullptr;
facegen::FaceModel* GuideViewTest::face = nullptr;

TEST_F(GuideViewTest, ShowsTheLipCornerFromTheFront)
{
    load();
    guide->showPoint({8, 3});
    const QPointF at = onScreen("8.3");
    EXPECT_TRUE(inside(at)) << at.x() << ", " << at.y();
    const render::Camera& camera = guide->viewport()->camera();
    EXPECT_GT(camera.eye().z - camera.target().z, 0.9f * camera.distance());  // from the front (+z)
    // The left corner (+x) is on the image's right, as in a photograph.
    EXPECT_GT(at.x(), guide->viewport()->width() / 2.0);
    // The mouth in its context, not the whole head: the head does not fit, the lips do.
    EXPECT_TRUE(inside(onScreen("8.4")));
    EXPECT_FALSE(inside(onScreen("11.4")));
    EXPECT_EQ(guide->caption(), "Guide: guide — 8.3 Left corner of outer lip contour");
}

TEST_F(GuideViewTest, ShowsTheLeftEarFromTheFacesLeft)
{
    load();
    if (!guide->document()->point({10, 1}))
        GTEST_SKIP() << "the generated face has no ears yet";
    guide->showPoint({10, 1});
    const QPointF at = onScreen("10.1");
    EXPECT_TRUE(inside(at)) << at.x() << ", " << at.y();
    const render::Camera& camera = guide->viewport()->camera();
    EXPECT_GT(camera.eye().x - camera.target().x, 0.9f * camera.distance());  // looking from +x
}

TEST_F(GuideViewTest, IsolatesTheTongueForTonguePoints)
{
    load();
    const FeaturePoint* tip = guide->document()->point({6, 1});
    ASSERT_NE(tip, nullptr);
    guide->showPoint({6, 1});
    EXPECT_EQ(guide->document()->isolatedSurface(), tip->surface);
    EXPECT_TRUE(inside(onScreen("6.1")));
    guide->showPoint({3, 5});
    EXPECT_EQ(guide->document()->isolatedSurface(), -1);
    EXPECT_TRUE(inside(onScreen("3.5")));
    EXPECT_TRUE(inside(onScreen("3.6")));  // both eyes in view
}

TEST_F(GuideViewTest, APointShownBeforeLoadingIsShownOnceLoaded)
{
    guide->showPoint({9, 3});
    load();
    EXPECT_TRUE(inside(onScreen("9.3")));
    ASSERT_TRUE(guide->currentShot().has_value());
}

TEST_F(GuideViewTest, AnimatesToTheNewPointAndEndsThere)
{
    load();
    guide->setAnimationDuration(250);
    guide->showPoint({8, 3});
    if (!guide->document()->point({10, 1}))
        GTEST_SKIP() << "the generated face has no ears yet";
    guide->showPoint({10, 1});
    EXPECT_TRUE(guide->isAnimating());
    const render::Camera& camera = guide->viewport()->camera();
    EXPECT_LT(camera.eye().x - camera.target().x, 0.5f * camera.distance());  // still near the front
    // Time-based: it ends after 250 ms however slowly frames come (llvmpipe on a busy machine).
    EXPECT_TRUE(QTest::qWaitFor([&] { return !guide->isAnimating(); }, 5000));
    EXPECT_GT(camera.eye().x - camera.target().x, 0.9f * camera.distance());
}

TEST_F(GuideViewTest, AGuideWithoutPointsFailsWithAMessage)
{
    QSignalSpy failed(guide.get(), &GuideView::guideFailed);
    guide->setGuideFace(dir->filePath("no-points.wrl"));
    ASSERT_GE(failed.count() + int(failed.wait(5000)), 1);
    EXPECT_TRUE(failed.front().at(0).toString().contains("no-points.fdp"));
    EXPECT_FALSE(guide->isReady());
    EXPECT_TRUE(guide->message().contains("no-points.fdp"));
}

TEST_F(GuideViewTest, AnUnreadableModelFailsWithAMessage)
{
    QFile::copy(dir->filePath("guide.fdp"), dir->filePath("broken.fdp"));
    QFile broken(dir->filePath("broken.wrl"));
    ASSERT_TRUE(broken.open(QIODevice::WriteOnly));
    broken.write("#VRML V2.0 utf8\nShape { geometry IndexedFaceSet { coord Coordinate { point [ 1 2 ");
    broken.close();
    QSignalSpy failed(guide.get(), &GuideView::guideFailed);
    guide->setGuideFace(dir->filePath("broken.wrl"));
    ASSERT_TRUE(failed.wait(10000));
    EXPECT_FALSE(guide->message().isEmpty());
}

TEST_F(GuideViewTest, NeverPicksButStillOrbits)
{
    load();
    guide->showPoint({8, 3});
    ViewportWidget* view = guide->viewport();
    EXPECT_FALSE(view->pickingEnabled());
    QSignalSpy picked(view, &ViewportWidget::vertexPicked);
    const QPoint at = onScreen("8.3").toPoint();
    QMouseEvent move(QEvent::MouseMove, at, view->mapToGlobal(QPointF(at)), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(view, &move);
    EXPECT_EQ(view->hover().surface, -1);
    QTest::mouseClick(view, Qt::LeftButton, {}, at);
    EXPECT_TRUE(picked.isEmpty());
    const glm::vec3 eyeBefore = view->camera().eye();
    QTest::mousePress(view, Qt::LeftButton, {}, at);
    for (int i = 1; i <= 5; ++i) {
        QMouseEvent drag(QEvent::MouseMove, at + QPointF(10 * i, 0), view->mapToGlobal(QPointF(at + QPoint(10 * i, 0))),
                         Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(view, &drag);
    }
    QTest::mouseRelease(view, Qt::LeftButton, {}, at + QPoint(50, 0));
    EXPECT_GT(glm::distance(view->camera().eye(), eyeBefore), 1e-4f);
    EXPECT_TRUE(picked.isEmpty());
}

TEST_F(GuideViewTest, EveryStandardPointOfTheShippedGuideComesIntoView)
{
    QSignalSpy loaded(guide.get(), &GuideView::guideLoaded);
    guide->setGuideFace(QStringLiteral(FDP_GUIDE_FACES_DIR "/standard.wrl.gz"));
    ASSERT_TRUE(loaded.wait(30000)) << guide->message().toStdString();
    EXPECT_EQ(guide->guideName(), "standard");
    for (const FeaturePointInfo& info : standardFeaturePoints()) {
        const FeaturePoint* p = guide->document()->point(info.id);
        ASSERT_NE(p, nullptr) << formatFeaturePointId(info.id);
        guide->showPoint(info.id);
        const QPointF at = guide->viewport()->screenPosition(p->surface, p->vertex);
        EXPECT_TRUE(inside(at)) << formatFeaturePointId(info.id) << " at " << at.x() << ", " << at.y();
        const int isolated = guide->document()->isolatedSurface();
        EXPECT_TRUE(isolated < 0 || isolated == p->surface) << formatFeaturePointId(info.id);
    }
}

}  // namespace
}  // namespace fdp
