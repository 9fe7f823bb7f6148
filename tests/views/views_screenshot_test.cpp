// Pictures of the feature point panel and the guide view, for looking at: written only when FDP_SCREENSHOT_DIR
// names a folder (FDP_SCREENSHOT_DIR=/tmp/shots xvfb-run -a views_tests --gtest_filter='ViewScreenshots*').
#include "views/feature_point_panel.h"
#include "views/guide_view.h"
#include "views/theme.h"

#include "document/document.h"
#include "document/model_loader.h"
#include "facegen/face_generator.h"
#include "fdp/fdp_file.h"
#include "views/viewport_widget.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QLineEdit>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QVBoxLayout>

#include <gtest/gtest.h>

namespace fdp {
namespace {

QString shotDir() { return qEnvironmentVariable("FDP_SCREENSHOT_DIR"); }

FdpFile landmarkPoints(const facegen::FaceModel& face)
{
    FdpFile points;
    for (const facegen::Landmark& l : face.landmarks) {
        const std::optional<FeaturePointId> id = parseFeaturePointId(l.id);
        const glm::vec3 p = face.surfaces[std::size_t(l.surface)].positions[std::size_t(l.vertex)];
        points.points.push_back({id->group, id->index, {p.x, p.y, p.z}, l.surface, l.vertex});
    }
    return points;
}

TEST(ViewScreenshots, PanelAndGuide)
{
    if (shotDir().isEmpty())
        GTEST_SKIP() << "set FDP_SCREENSHOT_DIR to write the pictures";
    QDir().mkpath(shotDir());
    applyDarkTheme(*qApp);
    QTemporaryDir dir;
    facegen::FaceOptions options;
    options.targetVertices = 12000;
    const facegen::FaceModel face = facegen::generateFace(options);
    ASSERT_TRUE(facegen::writeVrmlFile(face, dir.filePath("standard.wrl").toStdString()));
    const FdpFile all = landmarkPoints(face);
    std::string error;
    ASSERT_TRUE(writeFdpFile(all, dir.filePath("standard.fdp").toStdString(), &error));

    // The panel: some points saved, some changed since, one the model no longer has.
    FdpFile some;
    for (const FeaturePoint& p : all.points)
        if (p.group <= 3 || (p.group == 8 && p.index <= 2))
            some.points.push_back(p);
    some.points.push_back({8, 4, {0.5f, 0.5f, 0.5f}, 0, 999999});
    ASSERT_TRUE(writeFdpFile(some, dir.filePath("work.fdp").toStdString(), &error));
    Document doc;
    QString message;
    doc.setModel(ModelLoader::loadNow(dir.filePath("standard.wrl"), &message));
    ASSERT_TRUE(doc.openPoints(dir.filePath("work.fdp"), &message)) << message.toStdString();
    for (const FeaturePoint& p : all.points)
        if (p.group == 8 && p.index >= 5 && p.index <= 7)
            doc.definePoint(p.id(), {p.surface, p.vertex});
    doc.setCurrentPoint({8, 3});

    FeaturePointPanel panel(&doc);
    QAction previous(QIcon(":/icons/previous.svg"), "Previous"), next(QIcon(":/icons/next.svg"), "Next");
    QAction accept(QIcon(":/icons/accept.svg"), "Accept"), clear(QIcon(":/icons/clear.svg"), "Clear");
    panel.setActions(&previous, &next, &accept, &clear);
    ValidationReport report;
    report.issues.push_back({ValidationIssue::Severity::Error, FeaturePointId{8, 4}, "index", "8.4 is on no vertex"});
    report.issues.push_back({ValidationIssue::Severity::Warning, FeaturePointId{2, 2}, "order", "2.2 is low"});
    panel.setValidation(report);
    panel.resize(380, 760);
    panel.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
    QTest::qWait(50);
    EXPECT_TRUE(panel.grab().save(shotDir() + "/panel.png"));
    QTest::keyClicks(panel.jumpField(), "corner");
    QTest::qWait(20);
    EXPECT_TRUE(panel.grab().save(shotDir() + "/panel-filtered.png"));

    GuideView guide;
    guide.setAnimationDuration(0);
    guide.resize(420, 340);
    guide.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&guide));
    QSignalSpy loaded(&guide, &GuideView::guideLoaded);
    guide.setGuideFace(QStringLiteral(FDP_GUIDE_FACES_DIR "/standard.wrl.gz"));
    ASSERT_TRUE(loaded.wait(30000)) << guide.message().toStdString();
    for (const FeaturePointInfo& info : standardFeaturePoints()) {
        guide.showPoint(info.id);
        QTest::qWait(30);
        const QString name = QString::fromStdString(formatFeaturePointId(info.id)).replace('.', '_');
        EXPECT_TRUE(guide.grab().save(shotDir() + "/guide-" + name + ".png"));
    }

    // As the dock stack will hold them: the guide above the panel.
    QWidget stack;
    auto* layout = new QVBoxLayout(&stack);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    auto* dockedGuide = new GuideView(&stack);
    dockedGuide->setAnimationDuration(0);
    dockedGuide->setMinimumHeight(280);
    layout->addWidget(dockedGuide);
    auto* dockedPanel = new FeaturePointPanel(&doc, &stack);
    dockedPanel->setActions(&previous, &next, &accept, &clear);
    layout->addWidget(dockedPanel, 1);
    stack.resize(380, 1000);
    stack.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&stack));
    QSignalSpy dockedLoaded(dockedGuide, &GuideView::guideLoaded);
    dockedGuide->setGuideFace(QStringLiteral(FDP_GUIDE_FACES_DIR "/standard.wrl.gz"));
    ASSERT_TRUE(dockedLoaded.wait(30000));
    doc.setCurrentPoint({3, 13});
    dockedGuide->showPoint({3, 13});
    QTest::qWait(50);
    EXPECT_TRUE(stack.grab().save(shotDir() + "/guide-and-panel.png"));

    dockedGuide->setGuideFace(dir.filePath("missing.wrl"));
    QTest::qWait(20);
    EXPECT_TRUE(dockedGuide->grab().save(shotDir() + "/guide-failed.png"));
}

}  // namespace
}  // namespace fdp
