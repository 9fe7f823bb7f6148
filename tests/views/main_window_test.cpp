// Drives the real editor window with QTest under Xvfb: open a model, click vertices, switch modes, isolate.
#include "app/editor_actions.h"
#include "app/main_window.h"
#include "document/document.h"
#include "document/model_loader.h"
#include "views/guide_view.h"
#include "views/surface_panel.h"
#include "views/viewport_widget.h"
#include "when_shown.h"

#include <QAction>
#include <QApplication>
#include <QLabel>
#include <QMessageBox>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>
#include <QTemporaryDir>
#include <QTimer>
#include <QFile>

#include <string_view>

#include <gtest/gtest.h>

namespace fdp {
namespace {

const QString kModel = QStringLiteral(FDP_TEST_DATA_DIR "/views/two-layers.wrl");

class MainWindowTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        window = std::make_unique<MainWindow>();
        window->resize(1000, 700);
        window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
        QSignalSpy opened(window.get(), &MainWindow::modelOpened);
        window->openModel(kModel);
        ASSERT_TRUE(opened.wait(10000)) << "the model did not load";
        view = window->viewport();
        view->setViewPreset(render::ViewPreset::Front);
        view->frameAll();
        repaint();
    }

    void repaint()
    {
        view->update();
        QTest::qWait(50);  // let the frame be drawn, so the depth buffer matches what is on screen
        QApplication::processEvents();
    }

    // Clicks where a vertex appears; returns what the view reported as picked.
    std::pair<int, int> clickAt(QPointF at)
    {
        QSignalSpy picked(view, &ViewportWidget::vertexPicked);
        QTest::mouseClick(view, Qt::LeftButton, {}, at.toPoint());
        if (picked.isEmpty())
            return {-1, -1};
        return {picked.front().at(0).toInt(), picked.front().at(1).toInt()};
    }

    // QTest::mouseMove moves the system cursor, which Xvfb reports late or not at all: send the event itself.
    void hoverAt(QPointF at)
    {
        QMouseEvent move(QEvent::MouseMove, at, view->mapToGlobal(at), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
        QApplication::sendEvent(view, &move);
    }

    std::unique_ptr<MainWindow> window;
    ViewportWidget* view = nullptr;
};

TEST_F(MainWindowTest, OpensTheModelAndListsItsSurfaces)
{
    ASSERT_NE(window->document()->scene(), nullptr);
    EXPECT_EQ(window->document()->surfaceCount(), 2);
    EXPECT_TRUE(window->windowTitle().startsWith("two-layers.wrl"));
}

TEST_F(MainWindowTest, ClickPicksTheVertexUnderTheCursor)
{
    const QPointF corner = view->screenPosition(0, 2);
    ASSERT_GE(corner.x(), 0);
    EXPECT_EQ(clickAt(corner + QPointF(2, -1)), std::make_pair(0, 2));
    EXPECT_EQ(clickAt(view->screenPosition(0, 4)), std::make_pair(0, 4));
}

TEST_F(MainWindowTest, HiddenVertexIsNotPickableInSolidButIsInWireframe)
{
    const QPointF behind = view->screenPosition(1, 4);  // the back sheet's vertex, behind the front sheet
    ASSERT_GE(behind.x(), 0);
    window->actions().solid->trigger();
    repaint();
    EXPECT_EQ(clickAt(behind), std::make_pair(-1, -1));
    window->actions().wireframe->trigger();
    EXPECT_EQ(view->renderMode(), render::RenderMode::Wireframe);
    repaint();
    EXPECT_EQ(clickAt(behind), std::make_pair(1, 4));
    window->actions().textured->trigger();
    window->actions().xray->setChecked(true);
    repaint();
    EXPECT_EQ(clickAt(behind), std::make_pair(1, 4));
}

// A wheel step moves the camera before the next frame is drawn, and the hover is found at once, against the
// depth of the frame on screen (drawn from nearer): the vertex under the cursor must stay hovered and in front.
TEST_F(MainWindowTest, HoverAfterAWheelZoomSeesTheNewFramesDepth)
{
    window->actions().solid->trigger();
    repaint();
    const QPointF centre = view->screenPosition(0, 4);  // the front sheet's centre vertex
    ASSERT_GE(centre.x(), 0);
    hoverAt(centre);
    ASSERT_EQ(view->hover().surface, 0);
    ASSERT_EQ(view->hover().vertex, 4);
    for (int step = 0; step < 4; ++step) {
        QWheelEvent wheel(centre, view->mapToGlobal(centre), QPoint(), QPoint(0, -120), Qt::NoButton, Qt::NoModifier,
                          Qt::NoScrollPhase, false);
        QApplication::sendEvent(view, &wheel);
    }
    QTest::qWait(400);  // the frames after the steps, and the one when the camera settles
    QApplication::processEvents();
    EXPECT_EQ(view->hover().surface, 0) << "the front sheet's vertex is still under the cursor, in front";
    EXPECT_EQ(view->hover().vertex, 4);
    EXPECT_FALSE(view->hover().occluded);
}

TEST_F(MainWindowTest, IsolatingTheBackSurfaceMakesItsVerticesPickable)
{
    window->surfacePanel()->selectSurface(1);
    window->actions().solid->trigger();
    hoverAt(QPointF(2, 2));  // nothing hovered: the command takes the list's selection
    window->actions().isolate->trigger();
    EXPECT_EQ(window->document()->isolatedSurface(), 1);
    EXPECT_NEAR(view->camera().target().z, -1.0f, 1e-4f);  // the view frames the isolated surface
    repaint();
    EXPECT_EQ(clickAt(view->screenPosition(1, 4)), std::make_pair(1, 4));
    EXPECT_EQ(clickAt(view->screenPosition(0, 4)), std::make_pair(-1, -1));  // the front sheet is not drawn
    window->actions().showAll->trigger();
    EXPECT_EQ(window->document()->isolatedSurface(), -1);
}

TEST_F(MainWindowTest, HoverShowsTheVertexInTheStatusBar)
{
    hoverAt(view->screenPosition(0, 4));
    EXPECT_EQ(view->hover().surface, 0);
    EXPECT_EQ(view->hover().vertex, 4);
    auto* label = window->findChild<QLabel*>("hoverLabel");
    ASSERT_NE(label, nullptr);
    EXPECT_TRUE(label->text().startsWith("0.4  (Front)")) << label->text().toStdString();
}

TEST_F(MainWindowTest, ScreenshotShowsTheModelOverTheBackground)
{
    const QImage shot = view->screenshot();
    ASSERT_FALSE(shot.isNull());
    const QPointF centre = view->screenPosition(0, 4) * shot.devicePixelRatio();
    const QColor atModel = shot.pixelColor(centre.toPoint() + QPoint(8, 8));
    const QColor atCorner = shot.pixelColor(2, 2);
    EXPECT_GT(std::abs(atModel.red() - atCorner.red()) + std::abs(atModel.green() - atCorner.green()), 40)
        << atModel.name().toStdString() << " vs " << atCorner.name().toStdString();
}

TEST_F(MainWindowTest, FrameVertexCentresTheCameraOnTheHoveredVertex)
{
    hoverAt(view->screenPosition(0, 2));
    ASSERT_EQ(view->hover().vertex, 2);
    const float before = view->camera().distance();
    window->actions().frameVertex->trigger();
    const glm::vec3 target = view->camera().target();
    EXPECT_NEAR(target.x, 1.0f, 1e-4f);
    EXPECT_NEAR(target.y, 1.0f, 1e-4f);
    EXPECT_NEAR(target.z, 0.0f, 1e-4f);
    EXPECT_LT(view->camera().distance(), before);
}

TEST_F(MainWindowTest, LoadingCanBeCancelledAndKeepsTheOpenModel)
{
    QTemporaryDir dir;
    QFile big(dir.filePath("big.wrl"));
    ASSERT_TRUE(big.open(QIODevice::WriteOnly));
    big.write("#VRML V2.0 utf8\nShape { geometry IndexedFaceSet { coord Coordinate { point [\n");
    const QByteArray line = "0.123456 -0.654321 0.5,\n";
    for (int i = 0; i < 400000; ++i)
        big.write(line);
    big.write("] } coordIndex [ 0 1 2 -1 ] } }\n");
    big.close();
    QSignalSpy failed(window.get(), &MainWindow::modelFailed);
    QSignalSpy opened(window.get(), &MainWindow::modelOpened);
    window->openModel(big.fileName());
    window->loader()->cancel();
    ASSERT_TRUE(failed.wait(10000));
    EXPECT_TRUE(opened.isEmpty());
    EXPECT_EQ(window->document()->surfaceCount(), 2);
    EXPECT_TRUE(window->windowTitle().startsWith("two-layers.wrl"));
}

TEST_F(MainWindowTest, BrokenModelReportsItsErrorAndKeepsTheOldOne)
{
    QSignalSpy failed(window.get(), &MainWindow::modelFailed);
    // A message box would block the test: close it as soon as it opens.
    whenShown<QMessageBox>([](QMessageBox* box) { box->close(); });
    window->openModel(QStringLiteral(FDP_TEST_DATA_DIR "/cli/broken.wrl"));
    ASSERT_TRUE(failed.wait(10000));
    EXPECT_NE(failed.front().at(0).toString().indexOf("broken.wrl:4:1"), -1);
    EXPECT_EQ(window->document()->surfaceCount(), 2);
}

// The guide face waits until the main view has shown the model (GuideView::holdLoading): on a software
// rasterizer its load, its GL context and its first frames would otherwise come before the model's first frame.
TEST(MainWindowStart, TheGuideFaceLoadsAfterTheModelsFirstFrame)
{
    MainWindow window;
    window.resize(1000, 700);
    GuideView* guide = window.guideView();
    bool modelFrame = false, guideHadFaceThen = true;
    QObject::connect(window.viewport(), &QOpenGLWidget::frameSwapped, &window, [&] {
        if (!modelFrame && window.document()->model()) {
            modelFrame = true;
            guideHadFaceThen = guide->document()->model() != nullptr;
        }
    });
    QSignalSpy opened(&window, &MainWindow::modelOpened);
    window.show();
    window.openModel(kModel);
    ASSERT_TRUE(opened.wait(10000));
    EXPECT_TRUE(guide->isLoading()) << "the guide is waiting, and says it is loading";
    EXPECT_EQ(guide->document()->model(), nullptr);
    QSignalSpy loaded(guide, &GuideView::guideLoaded);
    ASSERT_TRUE(loaded.wait(20000)) << guide->message().toStdString();
    EXPECT_TRUE(modelFrame);
    EXPECT_FALSE(guideHadFaceThen) << "the guide face was read before the model was shown";
}

TEST(MainWindowStart, WithoutAModelTheGuideFaceLoadsAtOnce)
{
    MainWindow window;
    window.resize(1000, 700);
    QSignalSpy loaded(window.guideView(), &GuideView::guideLoaded);
    window.show();
    ASSERT_TRUE(loaded.wait(20000)) << window.guideView()->message().toStdString();
}

TEST(MainWindowStart, AModelThatFailsToLoadReleasesTheGuideFace)
{
    MainWindow window;
    window.resize(1000, 700);
    QSignalSpy loaded(window.guideView(), &GuideView::guideLoaded);
    whenShown<QMessageBox>([](QMessageBox* box) { box->close(); });  // the load's error, modal
    window.show();
    window.openModel(QStringLiteral(FDP_TEST_DATA_DIR "/cli/broken.wrl"));
    ASSERT_TRUE(loaded.wait(20000)) << window.guideView()->message().toStdString();
}

}  // namespace
}  // namespace fdp

int main(int argc, char** argv)
{
    // ctest lists the tests at build time, where there is no display: no QApplication is needed for that.
    for (int i = 1; i < argc; ++i)
        if (std::string_view(argv[i]) == "--gtest_list_tests") {
            ::testing::InitGoogleTest(&argc, argv);
            return RUN_ALL_TESTS();
        }
    QStandardPaths::setTestModeEnabled(true);  // QSettings of the tests never touch the user's
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    QSurfaceFormat::setDefaultFormat(format);
    QApplication app(argc, argv);
    QApplication::setOrganizationName("fdpedit-tests");
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
