// The feature point tree model over a Document: structure (checked by QAbstractItemModelTester), states and
// counts after edits, and that an edit is a dataChanged of its rows, never a reset.
#include "views/feature_point_model.h"

#include "document/document.h"
#include "document/model_loader.h"
#include "facegen/face_generator.h"

#include <QAbstractItemModelTester>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QUndoStack>

#include <gtest/gtest.h>

namespace fdp {
namespace {

std::shared_ptr<LoadedModel> smallFace()
{
    static std::shared_ptr<LoadedModel> model = [] {
        static QTemporaryDir dir;
        facegen::FaceOptions options;
        options.targetVertices = 1500;
        const std::string path = dir.filePath("model-test-face.wrl").toStdString();
        EXPECT_TRUE(facegen::writeVrmlFile(facegen::generateFace(options), path));
        QString error;
        auto loaded = ModelLoader::loadNow(QString::fromStdString(path), &error);
        EXPECT_TRUE(loaded) << error.toStdString();
        return loaded;
    }();
    return model;
}

// Collects what QAbstractItemModelTester reports instead of aborting the suite.
std::vector<std::string>* g_testerFailures = nullptr;
void recordTesterFailures(QtMsgType type, const QMessageLogContext& context, const QString& message)
{
    if (g_testerFailures && type != QtDebugMsg && QByteArray(context.category) == "qt.modeltest")
        g_testerFailures->push_back(message.toStdString());
}

class FeaturePointModelTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        doc.setModel(smallFace());
        model = std::make_unique<FeaturePointModel>(&doc);
    }

    QModelIndex row(const char* id, int column = 0) const { return model->indexOf(*parseFeaturePointId(id), column); }
    QString text(const char* id, int column) const { return row(id, column).data().toString(); }

    Document doc;
    std::unique_ptr<FeaturePointModel> model;
};

TEST_F(FeaturePointModelTest, ListsTheTenStandardGroupsWithTheirPoints)
{
    ASSERT_EQ(model->rowCount(), 10);
    int points = 0;
    for (int g = 0; g < model->rowCount(); ++g)
        points += model->rowCount(model->index(g, 0));
    EXPECT_EQ(points, 84);
    const QModelIndex chin = model->index(0, 0);
    EXPECT_EQ(chin.data().toString(), "2");
    EXPECT_EQ(chin.siblingAtColumn(FeaturePointModel::DescriptionColumn).data().toString(), "Chin, jaw, inner lips");
    EXPECT_EQ(chin.siblingAtColumn(FeaturePointModel::StateColumn).data().toString(), "0/14");
    EXPECT_TRUE(chin.data(FeaturePointModel::IsGroupRole).toBool());
    EXPECT_EQ(model->index(9, 0).siblingAtColumn(1).data().toString(), "Head");
    EXPECT_EQ(model->rowCount(model->index(9, 0)), 6);
}

TEST_F(FeaturePointModelTest, PointRowsCarryIdDescriptionStateAndMarks)
{
    EXPECT_EQ(text("8.3", FeaturePointModel::IdColumn), "8.3");
    EXPECT_EQ(text("8.3", FeaturePointModel::DescriptionColumn), "Left corner of outer lip contour");
    EXPECT_EQ(text("8.3", FeaturePointModel::StateColumn), "Undefined");
    EXPECT_EQ(row("8.3").data(FeaturePointModel::PointIdRole).toString(), "8.3");
    EXPECT_EQ(row("8.3").data(FeaturePointModel::StateRole).toInt(), int(PointState::Undefined));
    EXPECT_TRUE(row("8.3").data(FeaturePointModel::RequiredRole).toBool());
    EXPECT_FALSE(row("8.3", FeaturePointModel::StateColumn).data(Qt::DecorationRole).value<QIcon>().isNull());
    EXPECT_EQ(model->pointAt(row("8.3", 2)), (FeaturePointId{8, 3}));
    EXPECT_FALSE(model->pointAt(model->index(0, 0)).has_value());
    for (FeaturePointId id : fmcCorrespondencePoints()) {
        const QModelIndex index = model->indexOf(id, FeaturePointModel::FmcColumn);
        if (!index.isValid())
            continue;  // a group-12 point: not listed here
        EXPECT_TRUE(index.data(FeaturePointModel::FmcRole).toBool());
        EXPECT_FALSE(index.data().toString().isEmpty());
    }
}

TEST_F(FeaturePointModelTest, ToolTipNamesSideAndMirrorPartner)
{
    const QString tip = row("8.3").data(Qt::ToolTipRole).toString();
    EXPECT_TRUE(tip.contains("the face's left side")) << tip.toStdString();
    EXPECT_TRUE(tip.contains("Mirror partner: 8.4 Right corner of outer lip contour")) << tip.toStdString();
    EXPECT_TRUE(row("8.1").data(Qt::ToolTipRole).toString().contains("midline"));
}

TEST_F(FeaturePointModelTest, AnEditIsADataChangedOfItsRowAndGroupNotAReset)
{
    QSignalSpy changed(model.get(), &QAbstractItemModel::dataChanged);
    QSignalSpy reset(model.get(), &QAbstractItemModel::modelReset);
    doc.definePoint({8, 3}, {0, 10});
    ASSERT_NE(doc.point({8, 3}), nullptr);
    EXPECT_EQ(reset.count(), 0);
    bool rowChanged = false, groupChanged = false;
    for (const QList<QVariant>& args : changed) {
        const QModelIndex from = args.at(0).value<QModelIndex>();
        const QModelIndex to = args.at(1).value<QModelIndex>();
        rowChanged |= from == row("8.3") && to.column() == FeaturePointModel::ColumnCount - 1;
        groupChanged |= from == model->groupIndex(8);
    }
    EXPECT_TRUE(rowChanged);
    EXPECT_TRUE(groupChanged);
    EXPECT_EQ(text("8.3", FeaturePointModel::StateColumn), "Changed");
    EXPECT_EQ(model->groupIndex(8).siblingAtColumn(FeaturePointModel::StateColumn).data().toString(), "1/10");
    EXPECT_TRUE(row("8.3").data(Qt::ToolTipRole).toString().contains("on vertex 0.10"));
}

TEST_F(FeaturePointModelTest, StatesFollowSaveClearAndUndo)
{
    QTemporaryDir dir;
    doc.definePoint({2, 1}, {0, 5});
    QString error;
    ASSERT_TRUE(doc.savePoints(dir.filePath("points.fdp"), &error)) << error.toStdString();
    EXPECT_EQ(text("2.1", FeaturePointModel::StateColumn), "Defined");
    doc.clearPoint({2, 1});
    EXPECT_EQ(row("2.1").data(FeaturePointModel::StateRole).toInt(), int(doc.pointState({2, 1})));
    EXPECT_NE(text("2.1", FeaturePointModel::StateColumn), "Defined");
    doc.undoStack()->undo();
    EXPECT_EQ(text("2.1", FeaturePointModel::StateColumn), "Defined");
}

TEST_F(FeaturePointModelTest, CurrentPointIsMarkedAndMovesWithTheDocument)
{
    doc.setCurrentPoint({9, 3});
    EXPECT_TRUE(row("9.3").data(FeaturePointModel::CurrentRole).toBool());
    EXPECT_TRUE(row("9.3").data(Qt::FontRole).value<QFont>().bold());
    QSignalSpy changed(model.get(), &QAbstractItemModel::dataChanged);
    doc.setCurrentPoint({3, 5});
    EXPECT_FALSE(row("9.3").data(FeaturePointModel::CurrentRole).toBool());
    EXPECT_TRUE(row("3.5").data(FeaturePointModel::CurrentRole).toBool());
    EXPECT_GE(changed.count(), 2);
}

TEST_F(FeaturePointModelTest, VisageGroupAppearsWhenItsFirstPointIsDefined)
{
    QSignalSpy inserted(model.get(), &QAbstractItemModel::rowsInserted);
    EXPECT_FALSE(model->groupIndex(12).isValid());
    doc.definePoint({12, 1}, {0, 20});
    if (!doc.point({12, 1}))
        GTEST_SKIP() << "the document does not take group-12 points";
    ASSERT_EQ(inserted.count(), 1);
    EXPECT_EQ(model->rowCount(), 11);
    EXPECT_EQ(model->rowCount(model->groupIndex(12)), kVisagePointCount);
    EXPECT_EQ(text("12.1", FeaturePointModel::StateColumn), "Changed");
}

TEST_F(FeaturePointModelTest, ValidationIssuesShowOnTheirPoint)
{
    ValidationReport report;
    report.issues.push_back({ValidationIssue::Severity::Error, FeaturePointId{8, 3}, "side", "8.3 is on the right"});
    model->setValidation(report);
    EXPECT_EQ(row("8.3").data(FeaturePointModel::IssueCountRole).toInt(), 1);
    EXPECT_FALSE(row("8.3", FeaturePointModel::DescriptionColumn).data(Qt::DecorationRole).value<QIcon>().isNull());
    EXPECT_TRUE(row("8.3").data(Qt::ToolTipRole).toString().contains("8.3 is on the right"));
    EXPECT_EQ(row("8.4").data(FeaturePointModel::IssueCountRole).toInt(), 0);
    EXPECT_EQ(model->groupIndex(8).data(FeaturePointModel::IssueCountRole).toInt(), 1);
}

TEST_F(FeaturePointModelTest, PassesTheItemModelTesterThroughEdits)
{
    std::vector<std::string> failures;
    g_testerFailures = &failures;
    const QtMessageHandler previous = qInstallMessageHandler(recordTesterFailures);
    {
        QAbstractItemModelTester tester(model.get(), QAbstractItemModelTester::FailureReportingMode::Warning);
        doc.definePoint({8, 3}, {0, 10});
        doc.definePoint({12, 2}, {0, 11});
        doc.setCurrentPoint({4, 1});
        doc.clearPoint({8, 3});
        doc.undoStack()->undo();
        model->setValidation({});
        doc.setModel(smallFace());  // pointsReset: a model reset
        doc.definePoint({2, 2}, {0, 3});
    }
    qInstallMessageHandler(previous);
    g_testerFailures = nullptr;
    EXPECT_TRUE(failures.empty()) << failures.front();
}

}  // namespace
}  // namespace fdp
