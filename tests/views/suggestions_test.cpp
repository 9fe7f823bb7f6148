// Assisted placement in the real window under Xvfb: with "Suggest points" on, the current point's suggestion
// is its candidate (Enter accepts it), "accept all" defines every point in one undo step, and "mirror point"
// puts a lip corner's partner on the other side. A generated face of other proportions and pose than the guide.
#include "app/editor_actions.h"
#include "app/main_window.h"
#include "app/suggestion_controller.h"
#include "document/document.h"
#include "facegen/face_generator.h"
#include "views/guide_view.h"
#include "views/viewport_widget.h"

#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include "generated_face_file.h"

namespace fdp {
namespace {

class SuggestionsTest : public ::testing::Test {
protected:
    static void SetUpTestSuite()
    {
        file = new views_test::GeneratedFaceFile(6000, 3, {0.0f, 15.0f, 0.0f});
        ASSERT_TRUE(file->written);
        face = &file->model;
    }
    static void TearDownTestSuite() { delete file; }

    void SetUp() override
    {
        window = views_test::windowWith(file->path());
        ASSERT_NE(window, nullptr);
        document = window->document();
        window->actions().suggest->setChecked(true);
        window->suggestions()->waitForIdle();
    }

    void TearDown() override { window->actions().suggest->setChecked(false); }

    // Distance from a defined point to the generator's true position, in percent of |3.5 - 2.1|.
    float errorPercent(const char* id) const
    {
        return file->errorPercent(document->point(*parseFeaturePointId(id)), id);
    }

    static views_test::GeneratedFaceFile* file;
    static const facegen::FaceModel* face;
    std::unique_ptr<MainWindow> window;
    Document* document = nullptr;
};

views_test::GeneratedFaceFile* SuggestionsTest::file = nullptr;
const facegen::FaceModel* SuggestionsTest::face = nullptr;

TEST_F(SuggestionsTest, TheCurrentPointsSuggestionIsTheCandidateAndEnterAcceptsIt)
{
    ASSERT_FALSE(window->suggestions()->suggestions().points.empty());
    document->setCurrentPoint({9, 3});
    ASSERT_TRUE(document->candidate()) << "the suggestion becomes the candidate";
    QTest::keyClick(window->viewport(), Qt::Key_Return);
    EXPECT_LT(errorPercent("9.3"), 5.0f) << "the nose tip is suggested near the true one";
    window->suggestions()->waitForIdle();
    EXPECT_TRUE(document->candidate()) << "the next point gets its suggestion too";
}

TEST_F(SuggestionsTest, AcceptAllIsOneUndoStep)
{
    const int before = document->undoStack()->count();
    window->actions().acceptAllSuggestions->trigger();
    EXPECT_EQ(document->requiredDefinedCount(), 84);
    EXPECT_EQ(document->undoStack()->count(), before + 1);
    std::vector<float> errors;
    for (const char* id : {"2.1", "3.5", "3.6", "8.3", "8.4", "9.3", "2.2", "4.1", "5.1"})
        errors.push_back(errorPercent(id));
    std::sort(errors.begin(), errors.end());
    EXPECT_LT(errors[errors.size() / 2], 5.0f) << "median error with no point accepted";
    document->undoStack()->undo();
    EXPECT_EQ(document->requiredDefinedCount(), 0);
}

TEST_F(SuggestionsTest, MirrorPutsThePartnerOnTheOtherSide)
{
    const facegen::Landmark* corner = face->landmark("8.3");
    document->definePoint({8, 3}, {corner->surface, corner->vertex});
    document->setCurrentPoint({8, 3});
    window->actions().mirrorPoint->trigger();
    ASSERT_NE(document->point({8, 4}), nullptr);
    EXPECT_LT(errorPercent("8.4"), 5.0f);
    const FeaturePoint* left = document->point({8, 3});
    const FeaturePoint* right = document->point({8, 4});
    EXPECT_TRUE(left->surface != right->surface || left->vertex != right->vertex);
}

}  // namespace
}  // namespace fdp
