// Lip mode's "Open the mouth (motion)" as the artist sees it (issue 18): the guide face's real motion cloned onto a
// generated face whose upper-lip vertex was put in the lower lip's list tears the upper lip, and the main view,
// posed, draws a warning triangle in the attention colour on every stretched triangle, over the posed face (the
// torn skin folds into the lip around it, which used to hide every marker behind the mesh), with the lip colours of
// the lip region's vertices at their posed positions. Checked in the frame's markers and in a grab of the view.
#include "app/editor_actions.h"
#include "app/lip_mode_controller.h"
#include "app/main_window.h"
#include "app/motion_controller.h"
#include "document/document.h"
#include "document/lip_session.h"
#include "facegen/face_fdp.h"
#include "facegen/face_generator.h"
#include "views/viewport_widget.h"

#include <QAction>
#include <QApplication>
#include <QImage>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

namespace fdp {
namespace {

glm::vec3 at(const FdpFile& points, const char* id)
{
    const FeaturePoint* p = points.find(*parseFeaturePointId(id));
    return p ? glm::vec3(p->position.x, p->position.y, p->position.z) : glm::vec3(0.0f);
}

std::size_t countKind(const std::vector<render::Marker>& markers, render::MarkerKind kind)
{
    return std::size_t(
        std::count_if(markers.begin(), markers.end(), [kind](const render::Marker& m) { return m.kind == kind; }));
}

// Pixels of `image` within `radius` of `centre` (device pixels) in the attention colour (MarkerStyle::attention,
// a saturated red that neither the clay skin nor the lip colours come near).
int attentionPixelsNear(const QImage& image, glm::vec2 centre, int radius)
{
    int found = 0;
    for (int y = int(centre.y) - radius; y <= int(centre.y) + radius; ++y)
        for (int x = int(centre.x) - radius; x <= int(centre.x) + radius; ++x) {
            if (x < 0 || y < 0 || x >= image.width() || y >= image.height())
                continue;
            const QColor c = image.pixelColor(x, y);
            found += c.red() > 200 && c.green() < 100 && c.blue() < 100;
        }
    return found;
}

class LipTearMarksTest : public ::testing::Test {
protected:
    static void SetUpTestSuite()
    {
        // The case of the report: variant 3 at 5000 vertices, the standard guide's motion.
        dir = new QTemporaryDir;
        facegen::FaceOptions options;
        options.targetVertices = 5000;
        options.variant = 3;
        ASSERT_TRUE(facegen::writeFaceFiles(facegen::generateFace(options), dir->filePath("face.wrl").toStdString(),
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
        window->actions().solid->trigger();
        motion->setDebounce(0);
        motion->setGuideFace(QStringLiteral(FDP_GUIDE_FACES_DIR "/standard.wrl.gz"));
        motion->waitForIdle();
        ASSERT_NE(motion->motion(), nullptr) << motion->unavailableReason().toStdString();
    }

    // Draws the view and waits for the frame.
    QImage grab()
    {
        view->update();
        QTest::qWait(50);
        QApplication::processEvents();
        return view->screenshot();
    }

    static inline QTemporaryDir* dir = nullptr;
    std::unique_ptr<MainWindow> window;
    Document* document = nullptr;
    ViewportWidget* view = nullptr;
    MotionController* motion = nullptr;
};

TEST_F(LipTearMarksTest, OpenTheMouthDrawsTheTearsInTheAttentionColourOverThePosedFaceWithTheLipColours)
{
    window->actions().lipMode->trigger();
    LipSession* lips = document->lips();
    ASSERT_TRUE(lips->isActive());
    ASSERT_FALSE(document->points().upperLip.empty());

    // The upper-lip vertex nearest the middle of 2.2 and 8.1 put on the lower lip, as in the report.
    const glm::vec3 middle = glm::mix(at(document->points(), "2.2"), at(document->points(), "8.1"), 0.5f);
    const std::vector<glm::vec3>& skin = document->scene()->surfaces[0].positions;
    int nearest = -1;
    for (const LipVertex& l : document->points().upperLip)
        if (l.surface == 0 && (nearest < 0 || glm::distance(skin[std::size_t(l.vertex)], middle) <
                                                  glm::distance(skin[std::size_t(nearest)], middle)))
            nearest = l.vertex;
    ASSERT_GE(nearest, 0);
    lips->assign(lips->regionIndicesOf({{0, nearest}}), Lip::Lower);
    motion->waitForIdle();
    ASSERT_NE(motion->motion(), nullptr);

    QAction* open = window->actions().openMouthMotion;
    ASSERT_TRUE(open->isEnabled());
    open->trigger();
    ASSERT_TRUE(view->isPosed());
    const std::vector<motion::PoseStretch> tears = window->lipMode()->tears();
    ASSERT_FALSE(tears.empty());
    const QImage image = grab();
    ASSERT_TRUE(view->rendererPosed());

    // The frame drew a warning triangle per tear, at the tear's posed centre, and the lip region's colours.
    const std::vector<render::Marker>& drawn = view->frameMarkers();
    EXPECT_EQ(countKind(drawn, render::MarkerKind::Attention), tears.size());
    for (const motion::PoseStretch& tear : tears)
        EXPECT_TRUE(std::any_of(drawn.begin(), drawn.end(), [&](const render::Marker& m) {
            return m.kind == render::MarkerKind::Attention && m.position == tear.centroid;
        }));
    EXPECT_GT(countKind(drawn, render::MarkerKind::LipUpper), 0u);
    EXPECT_GT(countKind(drawn, render::MarkerKind::LipLower), 0u);
    // The vertex on the wrong lip is coloured as the lower lip where the pose took it, not where it was.
    const glm::vec3 posedVertex = view->posedPositions()[0][std::size_t(nearest)];
    ASSERT_GT(glm::distance(posedVertex, skin[std::size_t(nearest)]), 0.0f);
    EXPECT_TRUE(std::any_of(drawn.begin(), drawn.end(), [&](const render::Marker& m) {
        return m.kind == render::MarkerKind::LipLower && m.position == posedVertex;
    }));

    // And they are seen: the attention colour on the grab at every tear's centre, though the torn skin folds
    // round it.
    const render::Viewport vp = view->viewport();
    ASSERT_EQ(image.width(), vp.width);
    for (const motion::PoseStretch& tear : tears) {
        bool inView = false;
        const glm::vec3 p = view->camera().worldToScreen(tear.centroid, vp, &inView);
        ASSERT_TRUE(inView);
        EXPECT_GE(attentionPixelsNear(image, {p.x, p.y}, int(6 * vp.devicePixelRatio)), 6)
            << "triangle " << tear.triangle.triangle << " at (" << p.x << ", " << p.y << ")";
    }

    // Closed again: no tear, no warning, the lip colours back on the neutral face.
    open->trigger();
    EXPECT_FALSE(view->isPosed());
    grab();
    EXPECT_EQ(countKind(view->frameMarkers(), render::MarkerKind::Attention), 0u);
    EXPECT_GT(countKind(view->frameMarkers(), render::MarkerKind::LipUpper), 0u);
}

}  // namespace
}  // namespace fdp
