// The artist's main job, end to end in the real window under Xvfb: define points by clicking a generated face,
// accept with Enter, undo, save through the dialog, reopen the model and find the points again; and the
// question before unsaved points would be lost.
#include "app/editor_actions.h"
#include "app/main_window.h"
#include "app/points_file_controller.h"
#include "document/document.h"
#include "document/model_loader.h"
#include "facegen/face_generator.h"
#include "views/viewport_widget.h"

#include <QAction>
#include <QApplication>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include "when_shown.h"

#include <gtest/gtest.h>

#include "generated_face_file.h"

#include <glm/geometric.hpp>

#include <functional>
#include <map>

namespace fdp {
namespace {

class PointWorkflowTest : public ::testing::Test {
protected:
    static void SetUpTestSuite()
    {
        file = new views_test::GeneratedFaceFile(4000, 0, {0.0f, 0.0f, 0.0f});
        ASSERT_TRUE(file->written);
        face = &file->model;
    }
    static void TearDownTestSuite() { delete file; }

    void SetUp() override
    {
        QFile::remove(file->dir.filePath("face.fdp"));
        open();
    }

    void open()
    {
        window = std::make_unique<MainWindow>();
        window->resize(1200, 800);
        window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
        // Xvfb has no window manager to activate the window, and shortcuts (Enter) need the application's
        // active window: set it directly.
        QApplication::setActiveWindow(window.get());
        QSignalSpy opened(window.get(), &MainWindow::modelOpened);
        window->openModel(file->dir.filePath("face.wrl"));
        ASSERT_TRUE(opened.wait(20000)) << "the model did not load";
        view = window->viewport();
        document = window->document();
        window->actions().solid->trigger();
        view->setViewPreset(render::ViewPreset::Front);
        view->frameAll();
        view->update();
        QTest::qWait(80);
    }

    const facegen::Landmark& landmark(const char* id) const
    {
        const facegen::Landmark* l = face->landmark(id);
        EXPECT_NE(l, nullptr) << id;
        return *l;
    }

    // Makes `id` current, clicks its landmark vertex in the view and presses Enter. Returns the vertex the
    // view picked there (the landmark's, or one that projects to the same pixel in front of it).
    VertexRef place(const char* id)
    {
        const FeaturePointId point = *parseFeaturePointId(id);
        document->setCurrentPoint(point);
        const facegen::Landmark& l = landmark(id);
        const QPointF at = view->screenPosition(l.surface, l.vertex);
        EXPECT_GE(at.x(), 0) << id << " is not in view";
        const render::PickResult expected = view->pickAt(at.toPoint());
        QTest::mouseClick(view, Qt::LeftButton, {}, at.toPoint());
        EXPECT_TRUE(document->candidate()) << "the click on " << id << " picked nothing";
        EXPECT_EQ(document->candidate().value_or(VertexRef{}), (VertexRef{expected.surface, expected.vertex}));
        const glm::vec3 picked = face->surfaces[std::size_t(expected.surface)].positions[std::size_t(expected.vertex)];
        EXPECT_LT(glm::distance(picked, l.position), 0.01f) << id << ": the pick is far from the landmark";
        QTest::keyClick(view, Qt::Key_Return);
        return {expected.surface, expected.vertex};
    }

    static views_test::GeneratedFaceFile* file;
    static const facegen::FaceModel* face;
    std::unique_ptr<MainWindow> window;
    ViewportWidget* view = nullptr;
    Document* document = nullptr;
};

views_test::GeneratedFaceFile* PointWorkflowTest::file = nullptr;
const facegen::FaceModel* PointWorkflowTest::face = nullptr;

TEST_F(PointWorkflowTest, ClickAndEnterDefineThePointAndStepOn)
{
    place("9.3");
    const FeaturePoint* nose = document->point({9, 3});
    ASSERT_NE(nose, nullptr) << "Enter did not accept the candidate";
    EXPECT_EQ(nose->surface, landmark("9.3").surface);
    EXPECT_EQ(nose->vertex, landmark("9.3").vertex);
    EXPECT_EQ(document->currentPoint(), (FeaturePointId{9, 4})) << "the next open point becomes current";
    EXPECT_TRUE(document->isModified());
    EXPECT_TRUE(window->isWindowModified());

    window->actions().undo->trigger();
    EXPECT_EQ(document->point({9, 3}), nullptr);
    EXPECT_EQ(document->currentPoint(), (FeaturePointId{9, 3}));
    EXPECT_FALSE(window->isWindowModified());
    window->actions().redo->trigger();
    EXPECT_NE(document->point({9, 3}), nullptr);
}

TEST_F(PointWorkflowTest, SavedPointsComeBackWithTheModel)
{
    const std::map<std::string, VertexRef> placed = {
        {"9.3", place("9.3")}, {"2.10", place("2.10")}, {"4.1", place("4.1")}};
    const QString saved = file->dir.filePath("face.fdp");
    whenShown<QFileDialog>([saved](QFileDialog* dialog) {
        EXPECT_EQ(QFileInfo(dialog->selectedFiles().value(0)).fileName(), QStringLiteral("face.fdp"))
            << "the suggested name is the model's, beside it";
        dialog->selectFile(saved);
        QMetaObject::invokeMethod(dialog, "accept");
    });
    window->actions().save->trigger();
    ASSERT_TRUE(QFileInfo::exists(saved));
    EXPECT_FALSE(document->isModified());
    EXPECT_EQ(document->pointState({9, 3}), PointState::Defined);

    window.reset();
    open();  // the .fdp beside the model opens with it
    EXPECT_EQ(document->pointsPath(), saved);
    EXPECT_FALSE(document->isModified());
    for (const auto& [id, vertex] : placed) {
        const FeaturePoint* p = document->point(*parseFeaturePointId(id));
        ASSERT_NE(p, nullptr) << id;
        EXPECT_EQ((VertexRef{p->surface, p->vertex}), vertex) << id;
        EXPECT_EQ(document->pointState(p->id()), PointState::Defined) << id;
    }
    EXPECT_EQ(document->requiredDefinedCount(), 3);
}

TEST_F(PointWorkflowTest, ClosingWithUnsavedPointsAsksAndCancelKeepsThem)
{
    place("9.3");
    whenShown<QMessageBox>([](QMessageBox* box) { box->button(QMessageBox::Cancel)->click(); });
    EXPECT_FALSE(window->close());
    EXPECT_TRUE(window->isVisible());
    EXPECT_NE(document->point({9, 3}), nullptr);

    whenShown<QMessageBox>([](QMessageBox* box) { box->button(QMessageBox::Discard)->click(); });
    EXPECT_TRUE(window->close());
    EXPECT_FALSE(QFileInfo::exists(file->dir.filePath("face.fdp"))) << "discard writes nothing";
}

TEST_F(PointWorkflowTest, OpeningAnotherModelAsksFirst)
{
    place("9.3");
    whenShown<QMessageBox>([](QMessageBox* box) { box->button(QMessageBox::Cancel)->click(); });
    window->openModel(file->dir.filePath("face.wrl"));
    EXPECT_NE(document->point({9, 3}), nullptr) << "cancel keeps the points and the model";
    EXPECT_FALSE(window->loader()->isRunning());
}

TEST_F(PointWorkflowTest, AutoAcceptDefinesOnClick)
{
    window->actions().autoAccept->setChecked(true);
    document->setCurrentPoint({2, 10});
    const facegen::Landmark& chin = landmark("2.10");
    const QPoint at = view->screenPosition(chin.surface, chin.vertex).toPoint();
    const render::PickResult expected = view->pickAt(at);
    QTest::mouseClick(view, Qt::LeftButton, {}, at);
    const FeaturePoint* defined = document->point({2, 10});
    ASSERT_NE(defined, nullptr) << "a click alone defines the point";
    EXPECT_EQ((VertexRef{defined->surface, defined->vertex}), (VertexRef{expected.surface, expected.vertex}));
    EXPECT_FALSE(document->candidate());
    EXPECT_EQ(document->currentPoint(), (FeaturePointId{2, 11}));
    window->actions().autoAccept->setChecked(false);
}

}  // namespace
}  // namespace fdp
