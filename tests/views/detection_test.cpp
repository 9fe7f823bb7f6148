// Points > Detect points in the real window under Xvfb: the face found on a generated head of other proportions
// and pose than the guide, every point proposed as a ghost (nothing defined until accepted), Accept all as one
// undo step; Cancel, and closing the window, while it runs leave the points as they were. Skipped when dlib's
// predictor is not installed (Debian's libdlib-data).
#include "app/detection_controller.h"
#include "app/editor_actions.h"
#include "app/main_window.h"
#include "app/suggestion_controller.h"
#include "detect/landmark_model.h"
#include "document/document.h"
#include "facegen/face_generator.h"
#include "views/guide_view.h"
#include "views/messages_panel.h"
#include "views/viewport_widget.h"

#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QElapsedTimer>
#include <QProgressBar>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <QUndoStack>

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include "generated_face_file.h"

namespace fdp {
namespace {

constexpr int kDetectTimeout = 180000;  // ms: OSMesa renders and dlib on a shared 2-core machine

class DetectionTest : public ::testing::Test {
protected:
    static void SetUpTestSuite()
    {
        file = new views_test::GeneratedFaceFile(8000, 3, {0.0f, 15.0f, 0.0f});
        ASSERT_TRUE(file->written);
        face = &file->model;
    }
    static void TearDownTestSuite() { delete file; }

    void SetUp() override
    {
        std::string error;
        if (detect::findPredictor("", &error).empty())
            GTEST_SKIP() << error;
        window = views_test::windowWith(file->path());
        ASSERT_NE(window, nullptr);
        document = window->document();
    }

    void TearDown() override { window.reset(); }  // no close(): it would ask about the unsaved points

    void pressDetect() { QTest::keyClick(window->viewport(), Qt::Key_D, Qt::ControlModifier | Qt::ShiftModifier); }

    QStringList messages() const
    {
        QStringList lines;
        const MessagesPanel* panel = window->findChild<MessagesPanel*>("messages");
        for (int i = 0; panel && i < panel->count(); ++i)
            lines << panel->item(i)->text();
        return lines;
    }

    // Distance from a defined point to the generator's true position, in percent of |3.5 - 2.1|.
    float errorPercent(const char* id) const
    {
        return file->errorPercent(document->point(*parseFeaturePointId(id)), id);
    }

    // Waits until the detection has read its predictor and is drawing the model.
    bool waitUntilSearching()
    {
        QElapsedTimer clock;
        clock.start();
        auto* progress = window->findChild<QProgressBar*>("detectionProgress");
        while (clock.elapsed() < 30000 && window->detection()->isRunning()) {
            if (progress && progress->isVisible() && progress->value() > 0)
                return true;
            QTest::qWait(20);
        }
        return false;
    }

    static views_test::GeneratedFaceFile* file;
    static const facegen::FaceModel* face;
    std::unique_ptr<MainWindow> window;
    Document* document = nullptr;
};

views_test::GeneratedFaceFile* DetectionTest::file = nullptr;
const facegen::FaceModel* DetectionTest::face = nullptr;

TEST_F(DetectionTest, DetectProposesEveryPointAndAcceptAllIsOneUndoStep)
{
    QSignalSpy finished(window->detection(), &DetectionController::finished);
    pressDetect();
    EXPECT_TRUE(window->detection()->isRunning());
    ASSERT_TRUE(finished.wait(kDetectTimeout));
    ASSERT_TRUE(finished.front().front().toBool()) << messages().join("\n").toStdString();
    window->suggestions()->waitForIdle();

    EXPECT_EQ(document->points().points.size(), 0u) << "ghosts only: nothing is defined before Accept";
    EXPECT_TRUE(window->suggestions()->hasSource());
    EXPECT_TRUE(window->actions().suggest->isChecked());
    const std::size_t proposed = window->suggestions()->suggestions().points.size();
    EXPECT_GE(proposed, 80u);
    EXPECT_TRUE(messages().filter("Detected the face (score").size() == 1) << messages().join("\n").toStdString();
    ASSERT_FALSE(window->detection()->picture().isNull());
    window->detection()->showPicture();
    EXPECT_NE(window->findChild<QDialog*>("detectionPicture"), nullptr);

    const int before = document->undoStack()->count();
    QTest::keyClick(window->viewport(), Qt::Key_Return, Qt::ControlModifier | Qt::ShiftModifier);
    EXPECT_EQ(document->points().points.size(), proposed);
    EXPECT_EQ(document->undoStack()->count(), before + 1);
    const FeaturePoint* corner = document->point({8, 3});
    ASSERT_NE(corner, nullptr);
    EXPECT_GT(corner->position.x, 0.0) << "8.3 is the face's left lip corner, on +x";
    std::vector<float> errors;
    for (const char* id : {"2.1", "3.5", "3.6", "8.3", "8.4", "9.3", "2.2", "3.11", "3.12"})
        errors.push_back(errorPercent(id));
    std::sort(errors.begin(), errors.end());
    EXPECT_LT(errors[errors.size() / 2], 5.0f) << "median error of the front points";

    document->undoStack()->undo();
    EXPECT_EQ(document->points().points.size(), 0u) << "one Undo takes them all back";
}

// A Z-up face opened in the front view shows the top of the head; after Detect the view looks at the face.
TEST_F(DetectionTest, TheViewTurnsToTheFaceOfAZUpModel)
{
    // -90 degrees about x: the face looks along +y, its up is -z.
    const views_test::GeneratedFaceFile zUp(4000, 5, {-90.0f, 0.0f, 0.0f});
    ASSERT_TRUE(zUp.written);
    QSignalSpy opened(window.get(), &MainWindow::modelOpened);
    window->openModel(zUp.path());
    ASSERT_TRUE(opened.wait(20000));
    const auto looking = [&] { return window->viewport()->camera().orientation() * glm::vec3(0.0f, 0.0f, -1.0f); };
    EXPECT_LT(glm::dot(looking(), glm::vec3(0.0f, -1.0f, 0.0f)), 0.5f) << "the model opens in its own axes";
    QSignalSpy finished(window->detection(), &DetectionController::finished);
    pressDetect();
    ASSERT_TRUE(finished.wait(kDetectTimeout));
    ASSERT_TRUE(finished.front().front().toBool()) << messages().join("\n").toStdString();
    EXPECT_GT(glm::dot(looking(), glm::vec3(0.0f, -1.0f, 0.0f)), 0.94f) << "looking at the face, within 20 degrees";
    const glm::vec3 up = window->viewport()->camera().orientation() * glm::vec3(0.0f, 1.0f, 0.0f);
    EXPECT_GT(glm::dot(up, glm::vec3(0.0f, 0.0f, -1.0f)), 0.94f) << "the face's up is the screen's up";
}

TEST_F(DetectionTest, CancelWhileRunningLeavesThePointsAsTheyWere)
{
    const facegen::Landmark* tip = face->landmark("9.3");
    document->definePoint({9, 3}, {tip->surface, tip->vertex});
    const FdpFile before = document->points();
    QSignalSpy finished(window->detection(), &DetectionController::finished);
    window->actions().detect->trigger();
    ASSERT_TRUE(waitUntilSearching());
    auto* cancel = window->findChild<QToolButton*>("detectionCancel");
    ASSERT_NE(cancel, nullptr);
    ASSERT_TRUE(cancel->isVisible());
    QTest::mouseClick(cancel, Qt::LeftButton);
    ASSERT_EQ(finished.size(), 1);
    EXPECT_FALSE(finished.front().front().toBool());
    EXPECT_FALSE(window->detection()->isRunning());
    EXPECT_FALSE(cancel->isVisible());
    QTest::qWait(1500);  // whatever the worker still sends is dropped
    window->suggestions()->waitForIdle();
    EXPECT_EQ(document->points().points, before.points);
    EXPECT_FALSE(window->suggestions()->hasSource());
    EXPECT_EQ(finished.size(), 1);
}

TEST_F(DetectionTest, ASecondPressCancelsAndClosingTheWindowWhileRunningDoesNotHang)
{
    QSignalSpy finished(window->detection(), &DetectionController::finished);
    pressDetect();
    ASSERT_TRUE(waitUntilSearching());
    pressDetect();
    ASSERT_EQ(finished.size(), 1);
    EXPECT_FALSE(window->detection()->isRunning());

    pressDetect();
    ASSERT_TRUE(waitUntilSearching());
    QElapsedTimer clock;
    clock.start();
    window.reset();
    EXPECT_LT(clock.elapsed(), 10000) << "the worker stops at its next step and is joined";
}

TEST_F(DetectionTest, AMissingPredictorIsNamedWithItsPackageAndThePreference)
{
    const QByteArray saved = qgetenv("FDP_DLIB_PREDICTOR");
    qputenv("FDP_DLIB_PREDICTOR", file->dir.filePath("no-such-predictor.dat").toLocal8Bit());
    QSignalSpy finished(window->detection(), &DetectionController::finished);
    pressDetect();
    if (saved.isEmpty())
        qunsetenv("FDP_DLIB_PREDICTOR");
    else
        qputenv("FDP_DLIB_PREDICTOR", saved);
    ASSERT_EQ(finished.size(), 1);
    EXPECT_FALSE(finished.front().front().toBool());
    EXPECT_FALSE(window->detection()->isRunning());
    const QStringList said = messages().filter("libdlib-data");
    ASSERT_EQ(said.size(), 1) << messages().join("\n").toStdString();
    EXPECT_TRUE(said.front().contains("Preferences > Landmark predictor"));
    EXPECT_TRUE(document->points().points.empty());
}

}  // namespace
}  // namespace fdp
