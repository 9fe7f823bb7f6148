// The feature point dock under Xvfb: the tree and the jump field make points current, the current point follows
// the document, the filter, the progress bar, the buttons and the validation summary.
#include "views/feature_point_panel.h"

#include "document/document.h"
#include "document/model_loader.h"
#include "facegen/face_generator.h"
#include "views/feature_point_model.h"

#include <QAction>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QSignalSpy>
#include <QSortFilterProxyModel>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <QTreeView>

#include <gtest/gtest.h>

namespace fdp {
namespace {

std::shared_ptr<LoadedModel> panelFace()
{
    static std::shared_ptr<LoadedModel> model = [] {
        static QTemporaryDir dir;
        facegen::FaceOptions options;
        options.targetVertices = 1500;
        const std::string path = dir.filePath("panel-test-face.wrl").toStdString();
        EXPECT_TRUE(facegen::writeVrmlFile(facegen::generateFace(options), path));
        QString error;
        return ModelLoader::loadNow(QString::fromStdString(path), &error);
    }();
    return model;
}

class FeaturePointPanelTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        doc.setModel(panelFace());
        panel = std::make_unique<FeaturePointPanel>(&doc);
        panel->resize(380, 700);
        panel->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(panel.get()));
    }

    QModelIndex viewIndex(FeaturePointId id) const
    {
        return panel->filterModel()->mapFromSource(panel->model()->indexOf(id));
    }
    std::vector<QString> visiblePoints() const
    {
        std::vector<QString> ids;
        const QAbstractItemModel* m = panel->tree()->model();
        for (int g = 0; g < m->rowCount(); ++g)
            for (int r = 0; r < m->rowCount(m->index(g, 0)); ++r)
                ids.push_back(m->index(r, 0, m->index(g, 0)).data(FeaturePointModel::PointIdRole).toString());
        return ids;
    }

    Document doc;
    std::unique_ptr<FeaturePointPanel> panel;
};

TEST_F(FeaturePointPanelTest, ClickingARowMakesItsPointCurrent)
{
    const QModelIndex index = viewIndex({5, 1});
    panel->tree()->scrollTo(index);
    const QRect rect = panel->tree()->visualRect(index);
    ASSERT_TRUE(rect.isValid());
    QTest::mouseClick(panel->tree()->viewport(), Qt::LeftButton, {}, rect.center());
    EXPECT_EQ(doc.currentPoint(), (FeaturePointId{5, 1}));
    EXPECT_EQ(panel->currentIdLabel()->text(), "5.1");
    EXPECT_EQ(panel->currentDescriptionLabel()->text(), "Center of the left cheek");
}

TEST_F(FeaturePointPanelTest, TypingAnIdAndEnterMakesItCurrent)
{
    panel->jumpField()->setFocus();
    QTest::keyClicks(panel->jumpField(), "10.5");
    QTest::keyClick(panel->jumpField(), Qt::Key_Return);
    EXPECT_EQ(doc.currentPoint(), (FeaturePointId{10, 5}));
    EXPECT_TRUE(panel->jumpField()->text().isEmpty());
    EXPECT_EQ(panel->tree()->currentIndex(), viewIndex({10, 5}));
}

TEST_F(FeaturePointPanelTest, AnUnknownIdIsRefusedAndTheCurrentPointStays)
{
    doc.setCurrentPoint({3, 1});
    QTest::keyClicks(panel->jumpField(), "13.2");
    QTest::keyClick(panel->jumpField(), Qt::Key_Return);
    EXPECT_EQ(doc.currentPoint(), (FeaturePointId{3, 1}));
    EXPECT_EQ(panel->jumpField()->text(), "13.2");
}

TEST_F(FeaturePointPanelTest, CurrentPointChangedElsewhereSelectsAndRevealsItsRow)
{
    panel->tree()->scrollToTop();
    doc.setCurrentPoint({11, 4});
    const QModelIndex index = viewIndex({11, 4});
    EXPECT_EQ(panel->tree()->currentIndex(), index);
    EXPECT_TRUE(panel->tree()->selectionModel()->isRowSelected(index.row(), index.parent()));
    EXPECT_TRUE(panel->tree()->viewport()->rect().contains(panel->tree()->visualRect(index).center()));
    EXPECT_EQ(panel->currentIdLabel()->text(), "11.4");
    EXPECT_TRUE(panel->currentDescriptionLabel()->text().startsWith("Top of skull"));
}

TEST_F(FeaturePointPanelTest, WordsFilterByDescriptionAndEscClears)
{
    QTest::keyClicks(panel->jumpField(), "lip corner");
    const std::vector<QString> shown = visiblePoints();
    ASSERT_FALSE(shown.empty());
    for (const QString& id : shown) {
        const QString description =
            QString::fromUtf8(findFeaturePoint(*parseFeaturePointId(id.toStdString()))->description.data());
        EXPECT_TRUE(description.contains("lip", Qt::CaseInsensitive) &&
                    description.contains("corner", Qt::CaseInsensitive))
            << id.toStdString();
    }
    EXPECT_NE(std::find(shown.begin(), shown.end(), "8.3"), shown.end());
    EXPECT_NE(std::find(shown.begin(), shown.end(), "2.5"), shown.end());
    QTest::keyClick(panel->jumpField(), Qt::Key_Return);  // the first match becomes current
    EXPECT_EQ(formatFeaturePointId(doc.currentPoint()), shown.front().toStdString());
    QTest::keyClick(panel->jumpField(), Qt::Key_Escape);
    EXPECT_TRUE(panel->jumpField()->text().isEmpty());
    EXPECT_EQ(visiblePoints().size(), 84u);
}

TEST_F(FeaturePointPanelTest, DigitsFilterByIdPrefix)
{
    QTest::keyClicks(panel->jumpField(), "8.1");
    EXPECT_EQ(visiblePoints(), (std::vector<QString>{"8.1", "8.10"}));
}

TEST_F(FeaturePointPanelTest, ProgressCountsRequiredDefinedPoints)
{
    EXPECT_EQ(panel->progressBar()->text(), "0 / 84 required points defined");
    doc.definePoint({2, 1}, {0, 4});
    doc.definePoint({2, 2}, {0, 5});
    EXPECT_EQ(panel->progressBar()->text(), "2 / 84 required points defined");
    EXPECT_EQ(panel->progressBar()->value(), 2);
}

TEST_F(FeaturePointPanelTest, ButtonsTriggerTheActionsGivenToThem)
{
    QAction previous("Previous"), next("Next"), accept("Accept"), clear("Clear");
    panel->setActions(&previous, &next, &accept, &clear);
    QSignalSpy triggered(&next, &QAction::triggered);
    auto* button = panel->findChild<QToolButton*>("nextButton");
    ASSERT_NE(button, nullptr);
    EXPECT_TRUE(button->isVisible());
    EXPECT_EQ(button->text(), "Next");
    QTest::mouseClick(button, Qt::LeftButton);
    EXPECT_EQ(triggered.count(), 1);
    panel->setActions(&previous, &next, nullptr, nullptr);
    EXPECT_FALSE(panel->findChild<QToolButton*>("acceptButton")->isVisible());
}

TEST_F(FeaturePointPanelTest, ValidationShowsTheIssueCountAndThePointsIssues)
{
    EXPECT_FALSE(panel->issueLabel()->isVisible());
    ValidationReport report;
    report.issues.push_back({ValidationIssue::Severity::Error, FeaturePointId{8, 3}, "side", "8.3 is on the right"});
    report.issues.push_back({ValidationIssue::Severity::Warning, FeaturePointId{2, 2}, "order", "2.2 is low"});
    panel->setValidation(report);
    EXPECT_TRUE(panel->issueLabel()->isVisible());
    EXPECT_EQ(panel->issueLabel()->text(), "1 error · 1 warning");
    doc.setCurrentPoint({8, 3});
    auto* issues = panel->findChild<QLabel*>("currentPointIssues");
    ASSERT_NE(issues, nullptr);
    EXPECT_TRUE(issues->isVisible());
    EXPECT_TRUE(issues->text().contains("8.3 is on the right"));
    panel->setValidation({});
    EXPECT_TRUE(panel->issueLabel()->text().contains("Valid"));
}

TEST_F(FeaturePointPanelTest, SummaryReadsIdDescriptionAndGroup)
{
    EXPECT_EQ(FeaturePointPanel::pointSummary({8, 3}), "8.3 · Left corner of outer lip contour · outer lips");
}

}  // namespace
}  // namespace fdp
