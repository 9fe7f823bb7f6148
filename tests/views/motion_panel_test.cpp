// The motion in the editor (issue 18) in the real window under Xvfb: the Motion panel's sliders, presets, Play and
// Neutral drive the main view's posed face through the MotionController; lip mode's Open the mouth marks the tears a
// vertex on the wrong lip makes. Cloning itself is tested in tests/motion/; here a stand-in clone gives a motion
// made from the face's own points and lip lists, as FMC's lip rule would (the lower lip's list moves with the jaw).
#include "app/editor_actions.h"
#include "app/lip_mode_controller.h"
#include "app/main_window.h"
#include "app/motion_controller.h"
#include "document/document.h"
#include "document/lip_session.h"
#include "facegen/face_fdp.h"
#include "fdp/model_geometry.h"
#include "motion/expressions.h"
#include "motion/fap_table.h"
#include "views/messages_panel.h"
#include "views/motion_panel.h"
#include "views/viewport_widget.h"

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QFile>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <QElapsedTimer>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <cmath>
#include <memory>

namespace fdp {
namespace {

glm::vec3 at(const FdpFile& points, const char* id)
{
    const FeaturePoint* p = points.find(*parseFeaturePointId(id));
    return p ? glm::vec3(p->position.x, p->position.y, p->position.z) : glm::vec3(0.0f);
}

// A stand-in for cloning: the jaw opens the lower side of the mouth, which is the lower lip's list, the upper lip's
// list stays, and the other skin vertices go by the mouth line; the opening fades out to the inner lip corners, so
// a correct assignment tears nothing. The lower teeth and the tongue move with the jaw. Every other FAP but the
// rotations lifts a small bump at its feature point along its direction, enough to see a slider move the face.
motion::MotionSet standInMotion(const ModelGeometry& model, const FdpFile& points)
{
    motion::MotionSet motion;
    const glm::vec3 upper = at(points, "2.2"), lower = at(points, "2.3");
    const glm::vec3 left = at(points, "2.4"), right = at(points, "2.5");
    const float mouthY = 0.5f * (upper.y + lower.y), centreX = 0.5f * (left.x + right.x);
    const float halfWidth = 0.5f * std::abs(left.x - right.x);
    const float jaw = 2.5f * halfWidth;
    const auto listed = [](const std::vector<LipVertex>& list, int s, std::uint32_t v) {
        return std::any_of(list.begin(), list.end(),
                           [&](const LipVertex& l) { return l.surface == s && l.vertex == int(v); });
    };
    for (const motion::FapInfo& fap : motion::lowLevelFaps()) {
        if (fap.rotation)
            continue;
        motion::MorphTarget target{fap.number, fap.fullValue, {}};
        for (std::size_t s = 0; s < model.size(); ++s) {
            motion::SurfaceDisplacement d{int(s), {}, {}};
            for (std::uint32_t v = 0; v < model[s].positions.size(); ++v) {
                const glm::vec3 p = model[s].positions[v];
                glm::vec3 offset(0.0f);
                if (fap.number == 3 && s == 0) {
                    const bool lowerSide =
                        listed(points.lowerLip, int(s), v) || (!listed(points.upperLip, int(s), v) && p.y < mouthY);
                    const float across = (p.x - centreX) / halfWidth;
                    offset = lowerSide ? glm::vec3(0.0f, -jaw * std::max(0.0f, 1.0f - std::abs(across)), 0.0f) : offset;
                } else if (fap.number == 3 && (model[s].name == "LowerTeeth" || model[s].name == "Tongue")) {
                    offset = glm::vec3(0.0f, -jaw, 0.0f);
                } else if (fap.number != 3 && s == 0) {
                    const float r = glm::distance(p, at(points, std::string(fap.point).c_str())) / halfWidth;
                    offset = r < 0.5f ? fap.direction * (0.1f * halfWidth * (1.0f - 2.0f * r)) : offset;
                }
                if (offset != glm::vec3(0.0f)) {
                    d.vertices.push_back(v);
                    d.offsets.push_back(offset);
                }
            }
            if (!d.vertices.empty())
                target.surfaces.push_back(std::move(d));
        }
        motion.targets.push_back(std::move(target));
    }
    return motion;
}

class MotionPanelTest : public ::testing::Test {
protected:
    static void SetUpTestSuite()
    {
        dir = new QTemporaryDir;
        facegen::FaceOptions options;
        options.targetVertices = 8000;
        const facegen::FaceModel face = facegen::generateFace(options);
        ASSERT_TRUE(facegen::writeFaceFiles(face, dir->filePath("face.wrl").toStdString(),
                                            dir->filePath("face.fdp").toStdString()));
    }
    static void TearDownTestSuite() { delete dir; }

    void SetUp() override
    {
        window = std::make_unique<MainWindow>();
        window->resize(1400, 900);
        window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
        QApplication::setActiveWindow(window.get());
        QSignalSpy opened(window.get(), &MainWindow::modelOpened);
        window->openModel(dir->filePath("face.wrl"));
        ASSERT_TRUE(opened.wait(20000));
        document = window->document();
        view = window->viewport();
        motion = window->motion();
        panel = window->motionPanel();
        window->actions().solid->trigger();
        motion->setDebounce(0);
    }

    // The guide with its motion is the face itself; the stand-in clone makes the motion from the target's points.
    void giveMotion()
    {
        auto guide = std::make_shared<motion::AnimatedGuide>();
        guide->path = dir->filePath("elsewhere/guide.wrl").toStdString();  // not the face: cloned, not taken
        guide->points = document->points();
        motion->setCloneFunction([](const motion::CloneInput& input, const std::atomic<bool>*) {
            motion::CloneResult result;
            result.motion = standInMotion(*input.targetModel, *input.targetPoints);
            return result;
        });
        motion->setGuide(guide);
        motion->waitForIdle();
        ASSERT_NE(motion->motion(), nullptr) << motion->unavailableReason().toStdString();
    }

    // Surface 0's largest distance from neutral in the view's posed positions; 0 when not posed.
    float largestMotion() const
    {
        if (!view->isPosed())
            return 0.0f;
        const std::vector<glm::vec3>& neutral = document->scene()->surfaces[0].positions;
        const std::vector<glm::vec3>& posed = view->posedPositions()[0];
        float most = 0.0f;
        for (std::size_t i = 0; i < neutral.size(); ++i)
            most = std::max(most, glm::distance(neutral[i], posed[i]));
        return most;
    }

    static inline QTemporaryDir* dir = nullptr;
    std::unique_ptr<MainWindow> window;
    Document* document = nullptr;
    ViewportWidget* view = nullptr;
    MotionController* motion = nullptr;
    MotionPanel* panel = nullptr;
};

TEST_F(MotionPanelTest, ThePanelHasASliderPerFapOverItsRangeInFoldingGroups)
{
    ASSERT_EQ(panel->sliderCount(), motion::kLowLevelFapCount);
    for (const motion::FapInfo& fap : motion::lowLevelFaps()) {
        const QSlider* slider = panel->slider(fap.number);
        ASSERT_NE(slider, nullptr) << fap.number;
        EXPECT_EQ(slider->minimum(), int(std::lround(fap.minValue))) << fap.number;
        EXPECT_EQ(slider->maximum(), int(std::lround(fap.maxValue))) << fap.number;
        EXPECT_EQ(slider->value(), 0);
        QToolButton* section = panel->section(motion::groupName(fap.group));
        ASSERT_NE(section, nullptr) << fap.number;
        // The slider folds with its own group's section.
        section->setChecked(true);
        EXPECT_TRUE(slider->isVisibleTo(panel)) << fap.number;
        section->setChecked(false);
        EXPECT_FALSE(slider->isVisibleTo(panel)) << fap.number;
    }
}

// A guide without motion chosen while another guide is still being read: the superseded read must not leave the
// controller "reading" for ever (it did, under ASan, where reading the standard guide takes long enough).
TEST_F(MotionPanelTest, AGuideChosenWhileAnotherIsStillReadingIsNotLeftReading)
{
    motion->setGuideFace(QStringLiteral(FDP_GUIDE_FACES_DIR "/./standard.wrl.gz"));  // another path: read again
    motion->setGuideFace(dir->filePath("face.wrl"));
    QElapsedTimer clock;
    clock.start();
    motion->waitForIdle();
    EXPECT_LT(clock.elapsed(), 30000);
    EXPECT_TRUE(panel->reason().contains("no motion file")) << panel->reason().toStdString();
    // The superseded read finishing later changes nothing.
    QTest::qWait(200);
    motion->waitForIdle();
    EXPECT_EQ(motion->motion(), nullptr);
    EXPECT_TRUE(panel->reason().contains("no motion file")) << panel->reason().toStdString();
}

TEST_F(MotionPanelTest, WithoutAMotionThePanelIsDisabledAndSaysWhy)
{
    // A guide without a motion file beside it (this face has only its .fdp): the panel says so instead of
    // offering dead sliders.
    motion->setGuideFace(dir->filePath("face.wrl"));
    motion->waitForIdle();
    ASSERT_EQ(motion->motion(), nullptr);
    EXPECT_FALSE(panel->isAvailable());
    EXPECT_TRUE(panel->reason().contains("no motion file")) << panel->reason().toStdString();
    EXPECT_FALSE(panel->playButton()->isEnabled());
    EXPECT_FALSE(window->actions().exportAnimated->isEnabled());

    // With a motion but too few points, it says how many are needed.
    giveMotion();
    EXPECT_TRUE(panel->isAvailable());
    EXPECT_TRUE(window->actions().exportAnimated->isEnabled());
    FdpFile few = document->points();
    few.points.resize(2);
    ASSERT_TRUE(document->restorePoints(few, document->pointsPath()));
    motion->waitForIdle();
    EXPECT_FALSE(panel->isAvailable());
    EXPECT_TRUE(panel->reason().contains("at least")) << panel->reason().toStdString();
}

TEST_F(MotionPanelTest, TheGuideItselfOpenShowsItsOwnMotionWithoutCloning)
{
    auto guide = std::make_shared<motion::AnimatedGuide>();
    guide->path = dir->filePath("face.wrl").toStdString();
    guide->points = document->points();
    const ModelGeometry model = geometryOf(*document->scene());
    guide->motion = standInMotion(model, document->points());
    guide->motion.surfaces = motion::surfaceRecordsOf(model);
    bool cloned = false;
    motion->setCloneFunction([&cloned](const motion::CloneInput&, const std::atomic<bool>*) {
        cloned = true;
        return motion::CloneResult{};
    });
    motion->setGuide(guide);
    motion->waitForIdle();
    EXPECT_FALSE(cloned);
    ASSERT_NE(motion->motion(), nullptr);
    EXPECT_EQ(motion->motion()->targets.size(), guide->motion.targets.size());
    EXPECT_TRUE(panel->isAvailable());
}

TEST_F(MotionPanelTest, AChangeOfThePointsWhileCloningCancelsTheCloneAndClonesAgain)
{
    struct Calls {
        std::atomic<int> count{0};
        std::atomic<bool> firstStarted{false}, firstSawCancel{false};
        std::atomic<std::size_t> lastPointCount{0};
    };
    auto calls = std::make_shared<Calls>();
    auto guide = std::make_shared<motion::AnimatedGuide>();
    guide->path = dir->filePath("elsewhere/guide.wrl").toStdString();
    guide->points = document->points();
    motion->setCloneFunction([calls](const motion::CloneInput& input, const std::atomic<bool>* cancel) {
        motion::CloneResult result;
        if (calls->count++ == 0) {
            calls->firstStarted = true;
            // The first clone runs until it is told to stop, as a long clone of a big face would.
            for (int i = 0; i < 2000 && !cancel->load(); ++i)
                std::this_thread::sleep_for(std::chrono::milliseconds(5));
            calls->firstSawCancel = cancel->load();
            result.report.cancelled = true;
            return result;
        }
        calls->lastPointCount = input.targetPoints->points.size();
        result.motion = standInMotion(*input.targetModel, *input.targetPoints);
        return result;
    });
    motion->setGuide(guide);
    QTRY_VERIFY_WITH_TIMEOUT(calls->firstStarted.load(), 5000);
    EXPECT_TRUE(motion->isCloning());
    EXPECT_FALSE(motion->statusText().isEmpty());  // the status bar says it clones
    EXPECT_EQ(motion->motion(), nullptr);

    const std::size_t before = document->points().points.size();
    document->clearPoint(document->points().points.back().id());
    motion->waitForIdle();
    EXPECT_TRUE(calls->firstSawCancel.load());
    EXPECT_EQ(calls->count.load(), 2);
    EXPECT_EQ(calls->lastPointCount.load(), before - 1);
    EXPECT_NE(motion->motion(), nullptr);
    EXPECT_TRUE(motion->statusText().isEmpty());
}

TEST_F(MotionPanelTest, ValidationListsTheMotionChecksTearsAndALineSelectsItsVertex)
{
    // Lip mode writes the estimated lip lists; an upper lip vertex off the mouth line goes on the lower lip.
    window->actions().lipMode->trigger();
    ASSERT_TRUE(document->lips()->isActive());
    const glm::vec3 middle = glm::mix(at(document->points(), "2.2"), at(document->points(), "8.1"), 0.6f);
    const std::vector<glm::vec3>& skin = document->scene()->surfaces[0].positions;
    int wrong = -1;
    for (const LipVertex& l : document->points().upperLip)
        if (l.surface == 0 && (wrong < 0 || glm::distance(skin[std::size_t(l.vertex)], middle) <
                                                glm::distance(skin[std::size_t(wrong)], middle)))
            wrong = l.vertex;
    ASSERT_GE(wrong, 0);
    document->lips()->assign(document->lips()->regionIndicesOf({{0, wrong}}), Lip::Lower);
    window->actions().lipMode->trigger();
    ASSERT_FALSE(document->lips()->isActive());
    giveMotion();

    auto* messages = window->findChild<MessagesPanel*>("messages");
    ASSERT_NE(messages, nullptr);
    window->actions().validate->trigger();
    QListWidgetItem* line = nullptr;
    const QString name = QStringLiteral("tears at vertex 0.%1 ").arg(wrong);
    for (int i = 0; i < messages->count(); ++i)
        if (messages->item(i)->text().contains(name) && messages->item(i)->text().contains("FAP 3 open_jaw"))
            line = messages->item(i);
    ASSERT_NE(line, nullptr) << "no motion check line names vertex 0." << wrong;

    // Activating the line selects the vertex (the candidate, on the neutral face).
    panel->slider(3)->setValue(400);
    ASSERT_TRUE(view->isPosed());
    emit messages->itemActivated(line);
    EXPECT_FALSE(view->isPosed());
    ASSERT_TRUE(document->candidate().has_value());
    EXPECT_EQ(*document->candidate(), (VertexRef{0, wrong}));
}

TEST_F(MotionPanelTest, ExportAnimatedFaceWritesVrmlWithInterpolatorsAndGltf)
{
    giveMotion();
    ASSERT_TRUE(window->actions().exportAnimated->isEnabled());
    const QString wrl = dir->filePath("animated.wrl"), glb = dir->filePath("animated.glb");
    ASSERT_TRUE(window->exportAnimatedFaceTo(wrl));
    QFile text(wrl);
    ASSERT_TRUE(text.open(QIODevice::ReadOnly));
    const QByteArray vrml = text.readAll();
    EXPECT_TRUE(vrml.startsWith("#VRML V2.0 utf8"));
    EXPECT_TRUE(vrml.contains("CoordinateInterpolator"));
    EXPECT_TRUE(vrml.contains("TimeSensor"));
    ASSERT_TRUE(window->exportAnimatedFaceTo(glb));
    QFile binary(glb);
    ASSERT_TRUE(binary.open(QIODevice::ReadOnly));
    EXPECT_EQ(binary.read(4), QByteArray("glTF"));
    // Nowhere to write: false, and nothing is left behind.
    EXPECT_FALSE(window->exportAnimatedFaceTo(dir->filePath("no/such/folder/animated.wrl")));
}

TEST_F(MotionPanelTest, MovingASliderPosesTheViewAndNeutralPutsItBack)
{
    giveMotion();
    ASSERT_TRUE(panel->isAvailable());
    EXPECT_FALSE(view->isPosed());
    QSlider* jaw = panel->slider(3);
    jaw->setValue(512);
    // At once, not after a clone or a timer: the view holds the posed positions for its next frame.
    ASSERT_TRUE(view->isPosed());
    EXPECT_EQ(motion->pose()[3], 512.0f);
    const motion::MorphTarget* target = motion->motion()->find(3);
    ASSERT_NE(target, nullptr);
    const motion::SurfaceDisplacement& skin = target->surfaces.front();
    const std::uint32_t moved = skin.vertices[skin.vertices.size() / 2];
    const glm::vec3 expected = document->scene()->surfaces[0].positions[moved] +
                               skin.offsets[skin.vertices.size() / 2] * (512.0f / target->value);
    EXPECT_LT(glm::distance(view->posedPositions()[0][moved], expected), 1e-4f);
    QTRY_VERIFY_WITH_TIMEOUT(view->rendererPosed(), 5000);
    // Picking works on the neutral face only: none while posed.
    EXPECT_FALSE(view->pickAt(view->screenPosition(0, int(moved))));

    panel->neutralButton()->click();
    EXPECT_FALSE(view->isPosed());
    EXPECT_EQ(jaw->value(), 0);
    QTRY_VERIFY_WITH_TIMEOUT(!view->rendererPosed(), 5000);
}

TEST_F(MotionPanelTest, DoubleClickingASliderResetsItsFap)
{
    giveMotion();
    QSlider* jaw = panel->slider(3);
    jaw->setValue(800);
    ASSERT_TRUE(view->isPosed());
    QTest::mouseDClick(jaw, Qt::LeftButton);
    EXPECT_EQ(jaw->value(), 0);
    EXPECT_EQ(motion->pose()[3], 0.0f);
    EXPECT_FALSE(view->isPosed());
}

TEST_F(MotionPanelTest, PresetsSetTheirFaps)
{
    giveMotion();
    ASSERT_FALSE(motion::expressions().empty());
    for (const motion::Preset& preset : {motion::expressions().front(), motion::visemes().front()}) {
        QAbstractButton* button = panel->presetButton(preset.name);
        ASSERT_NE(button, nullptr) << preset.name;
        button->click();
        for (const motion::FapInfo& fap : motion::lowLevelFaps()) {
            EXPECT_EQ(motion->pose()[fap.number], preset.pose[fap.number]) << preset.name << " " << fap.number;
            EXPECT_EQ(panel->slider(fap.number)->value(), int(std::lround(preset.pose[fap.number])));
        }
        EXPECT_TRUE(view->isPosed()) << preset.name;
    }
}

TEST_F(MotionPanelTest, PlayAdvancesThroughTheSequenceAndStopsAtItsEnd)
{
    giveMotion();
    const float end = motion::testSequenceDuration();
    ASSERT_GT(end, 0.0f);
    QSignalSpy playing(panel, &MotionPanel::playingChanged);
    panel->playButton()->click();
    ASSERT_TRUE(panel->isPlaying());
    EXPECT_FALSE(panel->playButton()->isEnabled());
    // The timer shows the frames as time goes on.
    QTRY_VERIFY_WITH_TIMEOUT(!motion->pose().neutral(), 5000);
    // A frame in the middle is the sequence's pose there.
    const float middle = 0.5f * end;
    panel->playFrameAt(middle);
    const motion::Pose expected = motion::poseAt(motion::testSequence(), middle);
    for (int fap = motion::kFirstLowLevelFap; fap <= motion::kLastFap; ++fap)
        EXPECT_EQ(motion->pose()[fap], expected[fap]) << fap;
    panel->playFrameAt(end + 0.5f);
    EXPECT_FALSE(panel->isPlaying());
    EXPECT_TRUE(panel->playButton()->isEnabled());
    ASSERT_EQ(playing.count(), 2);

    // Stop stops before the end.
    panel->playButton()->click();
    ASSERT_TRUE(panel->isPlaying());
    panel->stopButton()->click();
    EXPECT_FALSE(panel->isPlaying());
}

TEST_F(MotionPanelTest, OpenTheMouthMarksTheTearOfAnUpperLipVertexPutOnTheLowerLip)
{
    window->actions().lipMode->trigger();
    LipSession* lips = document->lips();
    ASSERT_TRUE(lips->isActive());
    ASSERT_FALSE(document->points().upperLip.empty());
    giveMotion();
    QAction* open = window->actions().openMouthMotion;
    ASSERT_TRUE(open->isEnabled());
    open->trigger();
    ASSERT_TRUE(open->isChecked());
    const motion::FapInfo* jaw = motion::findFap("open_jaw");
    EXPECT_EQ(motion->pose()[3], LipModeController::kOpenJawFraction * jaw->fullValue);
    ASSERT_TRUE(view->isPosed());
    EXPECT_GT(largestMotion(), 0.0f);

    // An upper lip vertex in the middle of the lip, between the inner (2.2) and the outer contour (8.1): off the
    // mouth line, so the opening's own triangles are not in question.
    const glm::vec3 middle = glm::mix(at(document->points(), "2.2"), at(document->points(), "8.1"), 0.6f);
    const std::vector<glm::vec3>& skin = document->scene()->surfaces[0].positions;
    int nearest = -1;
    for (const LipVertex& l : document->points().upperLip)
        if (l.surface == 0 && (nearest < 0 || glm::distance(skin[std::size_t(l.vertex)], middle) <
                                                  glm::distance(skin[std::size_t(nearest)], middle)))
            nearest = l.vertex;
    ASSERT_GE(nearest, 0);
    const auto tornAtTheVertex = [&] {
        const std::vector<motion::PoseStretch>& tears = window->lipMode()->tears();
        return std::any_of(tears.begin(), tears.end(), [&](const motion::PoseStretch& t) {
            const vrml::Triangle& tri = document->scene()->surfaces[0].triangles[t.triangle.triangle];
            return t.triangle.surface == 0 && std::count(tri.v, tri.v + 3, std::uint32_t(nearest)) > 0;
        });
    };
    // On the upper lip, as lip mode estimated it, the vertex opens with the mouth and tears nothing. (Triangles
    // across the mouth opening itself may be marked until motion::OpeningMask knows the opening.)
    EXPECT_FALSE(tornAtTheVertex());

    // Put on the lower lip, it goes down with the jaw and tears the upper lip.
    lips->assign(lips->regionIndicesOf({{0, nearest}}), Lip::Lower);
    motion->waitForIdle();
    ASSERT_TRUE(open->isChecked());

    EXPECT_FALSE(window->lipMode()->tears().empty());
    EXPECT_TRUE(tornAtTheVertex());
    // The tears are drawn: a marker for each, over the posed face.
    EXPECT_TRUE(view->isPosed());

    open->trigger();
    EXPECT_FALSE(view->isPosed());
    EXPECT_TRUE(window->lipMode()->tears().empty());
}

}  // namespace
}  // namespace fdp
