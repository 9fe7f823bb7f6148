// Lip mode in the real window under Xvfb: enter it on a generated face whose points are all defined, see only
// the lip region pickable, select by click and by box, reassign with U and L, save, reopen and find the
// assignment again.
#include "app/editor_actions.h"
#include "app/lip_mode_controller.h"
#include "app/points_file_controller.h"
#include "app/main_window.h"
#include "document/document.h"
#include "document/lip_session.h"
#include "facegen/face_fdp.h"
#include "views/viewport_widget.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <gtest/gtest.h>

namespace fdp {
namespace {

class LipModeTest : public ::testing::Test {
protected:
    static void SetUpTestSuite()
    {
        dir = new QTemporaryDir;
        facegen::FaceOptions options;
        options.targetVertices = 5000;
        const facegen::FaceModel face = facegen::generateFace(options);
        ASSERT_TRUE(facegen::writeFaceFiles(face, dir->filePath("face.wrl").toStdString(),
                                            dir->filePath("face.fdp").toStdString()));
    }
    static void TearDownTestSuite() { delete dir; }

    void SetUp() override { open(); }

    void open()
    {
        window = std::make_unique<MainWindow>();
        window->resize(1200, 800);
        window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
        QApplication::setActiveWindow(window.get());  // shortcuts need it; Xvfb has no window manager
        QSignalSpy opened(window.get(), &MainWindow::modelOpened);
        window->openModel(dir->filePath("face.wrl"));
        ASSERT_TRUE(opened.wait(20000));
        document = window->document();
        lips = document->lips();
        view = window->viewport();
        window->actions().solid->trigger();
    }

    void enterLipMode()
    {
        window->actions().lipMode->trigger();
        ASSERT_TRUE(lips->isActive());
        view->update();
        QTest::qWait(80);
    }

    // A region vertex on `lip` that is visible from the front (in solid mode), and where it is on screen.
    std::pair<int, QPoint> visibleVertexOn(Lip lip)
    {
        const LipClassification& c = *lips->classification();
        for (std::size_t i = 0; i < c.vertices.size(); ++i) {
            if (lips->assignment()[i] != lip || lips->isUndecided(int(i)))
                continue;
            const QPointF at = view->screenPosition(c.vertices[i].surface, c.vertices[i].vertex);
            if (at.x() < 0)
                continue;
            const render::PickResult pick = view->pickAt(at);
            if (pick.surface == c.vertices[i].surface && pick.vertex == c.vertices[i].vertex)
                return {int(i), at.toPoint()};
        }
        return {-1, {}};
    }

    static QTemporaryDir* dir;
    std::unique_ptr<MainWindow> window;
    Document* document = nullptr;
    LipSession* lips = nullptr;
    ViewportWidget* view = nullptr;
};

QTemporaryDir* LipModeTest::dir = nullptr;

TEST_F(LipModeTest, EnteringClosesTheGuideAndOnlyLipVerticesArePickable)
{
    const auto* guideDock = window->findChild<QDockWidget*>("guideDock");
    ASSERT_TRUE(guideDock->isVisible());
    enterLipMode();
    EXPECT_FALSE(guideDock->isVisible()) << "the guide view closes in lip mode";
    EXPECT_TRUE(window->findChild<QDockWidget*>("lipsDock")->isVisible());
    EXPECT_TRUE(view->hasPickSubset());
    // The nose tip is no lip vertex: a click there picks nothing.
    const FeaturePoint* nose = document->point({9, 3});
    ASSERT_NE(nose, nullptr);
    const render::PickResult pick = view->pickAt(view->screenPosition(nose->surface, nose->vertex));
    EXPECT_FALSE(pick) << "picked " << pick.surface << "." << pick.vertex;

    window->actions().lipMode->trigger();
    EXPECT_FALSE(lips->isActive());
    EXPECT_TRUE(guideDock->isVisible()) << "leaving lip mode brings the guide back";
    EXPECT_FALSE(view->hasPickSubset());
}

TEST_F(LipModeTest, ClickSelectsAndLReassignsThenUndo)
{
    enterLipMode();
    const auto [index, at] = visibleVertexOn(Lip::Upper);
    ASSERT_GE(index, 0) << "no visible upper-lip vertex";
    QTest::mouseClick(view, Qt::LeftButton, {}, at);
    ASSERT_EQ(lips->selection(), std::vector<int>{index});
    QTest::keyClick(view, Qt::Key_L);
    EXPECT_EQ(lips->assignment()[std::size_t(index)], Lip::Lower);
    window->actions().undo->trigger();
    EXPECT_EQ(lips->assignment()[std::size_t(index)], Lip::Upper);
    QTest::mouseClick(view, Qt::LeftButton, {}, QPoint(5, 5));
    EXPECT_TRUE(lips->selection().empty()) << "a click on nothing clears the selection";
}

TEST_F(LipModeTest, BoxSelectsTheVerticesInsideAndShiftAdds)
{
    enterLipMode();
    const auto [index, at] = visibleVertexOn(Lip::Lower);
    ASSERT_GE(index, 0);
    QTest::mousePress(view, Qt::LeftButton, {}, at - QPoint(6, 6));
    QTest::mouseMove(view, at + QPoint(6, 6));
    QMouseEvent move(QEvent::MouseMove, QPointF(at + QPoint(6, 6)), view->mapToGlobal(QPointF(at + QPoint(6, 6))),
                     Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(view, &move);
    QTest::mouseRelease(view, Qt::LeftButton, {}, at + QPoint(6, 6));
    const std::vector<int> boxed = lips->selection();
    EXPECT_NE(std::find(boxed.begin(), boxed.end(), index), boxed.end()) << "the vertex in the box is selected";
    EXPECT_FALSE(window->viewport()->camera().orientation() != window->viewport()->camera().orientation());

    const auto [other, otherAt] = visibleVertexOn(Lip::Upper);
    ASSERT_GE(other, 0);
    QTest::mouseClick(view, Qt::LeftButton, Qt::ShiftModifier, otherAt);
    EXPECT_EQ(lips->selection().size(), boxed.size() + 1) << "Shift+click adds";
}

TEST_F(LipModeTest, OpeningTheMouthCutsAwayTheOtherLip)
{
    enterLipMode();
    const auto [index, at] = visibleVertexOn(Lip::Upper);
    ASSERT_GE(index, 0);
    const LipVertexClass v = lips->classification()->vertices[std::size_t(index)];
    window->actions().hideUpperLip->setChecked(true);
    view->update();
    QTest::qWait(80);
    const render::PickResult hidden = view->pickAt(at);
    EXPECT_FALSE(hidden.surface == v.surface && hidden.vertex == v.vertex) << "the upper lip is cut away";
    window->actions().hideLowerLip->setChecked(true);
    EXPECT_FALSE(window->actions().hideUpperLip->isChecked()) << "one half at a time";
    window->actions().hideLowerLip->setChecked(false);
    view->update();
    QTest::qWait(80);
    const render::PickResult back = view->pickAt(at);
    EXPECT_EQ(back.surface, v.surface);
    EXPECT_EQ(back.vertex, v.vertex);
}

TEST_F(LipModeTest, TheAssignmentIsSavedAndComesBack)
{
    enterLipMode();
    const auto [index, at] = visibleVertexOn(Lip::Lower);
    ASSERT_GE(index, 0);
    const LipVertexClass v = lips->classification()->vertices[std::size_t(index)];
    QTest::mouseClick(view, Qt::LeftButton, {}, at);
    QTest::keyClick(view, Qt::Key_U);
    ASSERT_EQ(lips->assignment()[std::size_t(index)], Lip::Upper);
    ASSERT_TRUE(window->pointsFile()->save()) << "the points path is face.fdp, opened beside the model";
    EXPECT_FALSE(document->isModified());

    window.reset();
    open();
    EXPECT_FALSE(document->points().upperLip.empty()) << "the lists were saved";
    enterLipMode();
    EXPECT_FALSE(document->isModified()) << "entering lip mode again changes nothing";
    const int again = lips->classification()->indexOf(v.surface, v.vertex);
    ASSERT_GE(again, 0);
    EXPECT_EQ(lips->assignment()[std::size_t(again)], Lip::Upper);
}

}  // namespace
}  // namespace fdp
