// The user guide's tour (docs/user-guide.md), step by step in the real window under Xvfb: open the demo face,
// define points by clicking, the guide face, suggestions, lip mode, save. Each step asserts what the guide says
// the artist sees. With FDP_USER_GUIDE_DIR set (scripts/user-guide-shots) every step also writes its picture
// there; docs/images/guide-*.png are those pictures.
#include "app/editor_actions.h"
#include "app/lip_mode_controller.h"
#include "app/main_window.h"
#include "app/suggestion_controller.h"
#include "document/document.h"
#include "document/lip_session.h"
#include "facegen/face_fdp.h"
#include "facegen/face_generator.h"
#include "views/guide_view.h"
#include "views/theme.h"
#include "views/viewport_widget.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QLineEdit>
#include <QSettings>
#include <QStatusBar>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <gtest/gtest.h>

namespace fdp {
namespace {

QString shotDir() { return qEnvironmentVariable("FDP_USER_GUIDE_DIR"); }

// Writes the picture of `widget` as docs/images/guide-NAME.png would be, when pictures are asked for.
void shoot(QWidget* widget, const char* name)
{
    if (shotDir().isEmpty())
        return;
    QTest::qWait(150);  // let the views finish their frame
    EXPECT_TRUE(widget->grab().save(shotDir() + "/guide-" + name + ".png")) << name;
}

void waitUntil(const std::function<bool()>& done, int ms = 20000)
{
    QElapsedTimer clock;
    clock.start();
    while (!done() && clock.elapsed() < ms)
        QTest::qWait(30);
}

TEST(UserGuideTour, FromOpeningTheDemoFaceToSavingItsPoints)
{
    // The bundled demo face, copied so the save lands in a scratch folder; the generator, with the options of
    // resources/demo/README.md, tells where its points truly are.
    QTemporaryDir dir;
    const QString demo = QStringLiteral(FDP_GUIDE_FACES_DIR "/../resources/demo/");
    for (const char* file : {"demo-face.wrl.gz", "demo-face-iris.png"})
        ASSERT_TRUE(QFile::copy(demo + file, dir.filePath(file))) << file;
    facegen::FaceOptions options;
    options.variant = 7;
    options.targetVertices = 9000;
    options.rotationDegrees = {0.0f, 12.0f, 0.0f};
    options.eyeTextureUrl = "demo-face-iris.png";
    const facegen::FaceModel face = facegen::generateFace(options);

    QSettings().clear();  // the first start's layout, whatever earlier tests left
    if (!shotDir().isEmpty())
        applyDarkTheme(*qApp);  // as fdpedit's main() does: the pictures show the real look
    MainWindow window;
    window.resize(1440, 880);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    QApplication::setActiveWindow(&window);

    // 1. Open.
    QSignalSpy opened(&window, &MainWindow::modelOpened);
    window.openModel(dir.filePath("demo-face.wrl.gz"));
    ASSERT_TRUE(opened.wait(20000));
    Document* document = window.document();
    ASSERT_EQ(document->scene()->vertexCount(), face.vertexCount())
        << "resources/demo/demo-face.wrl.gz is not what its README's command makes";
    EXPECT_TRUE(document->model()->diagnostics.empty()) << "the demo face reads with warnings";
    ViewportWidget* view = window.viewport();
    waitUntil([&] { return window.guideView()->isReady(); });
    ASSERT_TRUE(window.guideView()->isReady());
    window.actions().textured->trigger();  // the artist's first look: materials and the eyes' irises
    EXPECT_EQ(document->surfaceCount(), 7);
    EXPECT_EQ(document->requiredDefinedCount(), 0);
    shoot(&window, "1-open");
    window.actions().solid->trigger();  // clay: the shape reads best for placing points

    // 2. Define points: make a point current, click its vertex, Enter.
    const auto place = [&](const char* id) {
        const facegen::Landmark* l = face.landmark(id);
        ASSERT_NE(l, nullptr) << id;
        document->setCurrentPoint(*parseFeaturePointId(id));
        const QPoint at = view->screenPosition(l->surface, l->vertex).toPoint();
        QTest::mouseClick(view, Qt::LeftButton, {}, at);
        ASSERT_TRUE(document->candidate()) << id;
        QTest::keyClick(view, Qt::Key_Return);
    };
    for (const char* id : {"9.3", "3.5", "3.6", "3.11", "3.8", "3.7", "3.12", "8.1", "8.2", "8.4", "2.1", "9.1"})
        place(id);
    EXPECT_EQ(document->requiredDefinedCount(), 12);
    // The inner lip points sit on the mouth line, two vertices 1 mm apart: an artist zooms in for them. Here
    // they go straight to their vertices, so the lip mode below starts from a carefully placed mouth.
    for (const char* id : {"2.2", "2.3", "2.4", "2.5", "2.6", "2.7", "2.8", "2.9", "8.5", "8.6", "8.7", "8.8"}) {
        const facegen::Landmark* l = face.landmark(id);
        document->definePoint(*parseFeaturePointId(id), {l->surface, l->vertex});
    }
    // The current point with a candidate clicked but not yet accepted: the moment the guide is for.
    document->setCurrentPoint({8, 3});
    const facegen::Landmark* corner = face.landmark("8.3");
    QTest::mouseClick(view, Qt::LeftButton, {}, view->screenPosition(corner->surface, corner->vertex).toPoint());
    ASSERT_TRUE(document->candidate());
    shoot(&window, "2-define-points");

    // 3. The guide face shows where the current point lies on a known face.
    auto* guideDock = window.findChild<QDockWidget*>("guideDock");
    ASSERT_TRUE(guideDock && guideDock->isVisible());
    shoot(guideDock, "3-guide-face");
    QTest::keyClick(view, Qt::Key_Return);

    // 4. Suggestions for the rest, from the guide face aligned to the accepted points.
    window.actions().suggest->setChecked(true);
    window.suggestions()->waitForIdle();
    QTest::qWait(100);
    EXPECT_FALSE(window.suggestions()->suggestions().points.empty());
    shoot(&window, "4-suggestions");
    window.actions().acceptAllSuggestions->trigger();
    window.actions().suggest->setChecked(false);
    EXPECT_EQ(document->requiredDefinedCount(), 84);

    // 5. Lip mode: the guide closes; upper and lower lip vertices in colours, the mouth framed.
    window.actions().lipMode->trigger();
    ASSERT_TRUE(document->lips()->isActive());
    EXPECT_FALSE(guideDock->isVisible());
    window.actions().frameMouth->trigger();
    shoot(&window, "5-lip-mode");
    window.actions().lipMode->trigger();

    // 6. Save: the dialog proposes the .fdp beside the model.
    bool dialogSeen = false;
    auto* timer = new QTimer(&window);
    timer->setInterval(20);
    QObject::connect(timer, &QTimer::timeout, [&] {
        for (QWidget* w : QApplication::topLevelWidgets()) {
            auto* dialog = qobject_cast<QFileDialog*>(w);
            if (!dialog || !dialog->isVisible())
                continue;
            timer->stop();
            dialogSeen = true;
            if (auto* name = dialog->findChild<QLineEdit*>("fileNameEdit")) {
                EXPECT_EQ(name->text(), "demo-face.fdp");
            }
            shoot(dialog, "6-save");
            dialog->selectFile(dir.filePath("demo-face.fdp"));
            QMetaObject::invokeMethod(dialog, "accept");
            return;
        }
    });
    timer->start();
    window.actions().save->trigger();
    EXPECT_TRUE(dialogSeen);
    EXPECT_TRUE(QFileInfo::exists(dir.filePath("demo-face.fdp")));
    EXPECT_FALSE(document->isModified());
    EXPECT_TRUE(window.statusBar()->currentMessage().startsWith("Saved demo-face.fdp (84 of 84 feature points, "))
        << window.statusBar()->currentMessage().toStdString();
    window.actions().viewFront->trigger();
    window.actions().frameAll->trigger();
    shoot(&window, "7-saved");
}

}  // namespace
}  // namespace fdp
