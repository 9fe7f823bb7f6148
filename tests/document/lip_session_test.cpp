// Lip mode in the document: admission, the classification written into the lists, assignments as undo
// commands, and the assignment coming back when the file is reopened. A generated face, no GL.
#include "document/document.h"
#include "document/lip_session.h"
#include "document/model_loader.h"
#include "facegen/face_fdp.h"

#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QUndoStack>

#include <gtest/gtest.h>

namespace fdp {
namespace {

class LipSessionTest : public ::testing::Test {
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

    void SetUp() override
    {
        QString error;
        std::shared_ptr<LoadedModel> model = ModelLoader::loadNow(dir->filePath("face.wrl"), &error);
        ASSERT_TRUE(model) << error.toStdString();
        document.setModel(model);
        ASSERT_TRUE(document.openPoints(dir->filePath("face.fdp"), &error)) << error.toStdString();
        lips = document.lips();
    }

    static QTemporaryDir* dir;
    Document document;
    LipSession* lips = nullptr;
};

QTemporaryDir* LipSessionTest::dir = nullptr;

TEST_F(LipSessionTest, NotAdmittedWithoutTheLipPointsAndSaysWhich)
{
    document.clearPoint({2, 2});
    document.clearPoint({8, 3});
    const LipAdmission admission = lips->admission();
    EXPECT_FALSE(admission.admitted());
    EXPECT_NE(admission.message.find("2.2"), std::string::npos) << admission.message;
    EXPECT_NE(admission.message.find("8.3"), std::string::npos) << admission.message;
    QString message;
    EXPECT_FALSE(lips->enter(&message));
    EXPECT_FALSE(lips->isActive());
    EXPECT_FALSE(message.isEmpty());
}

TEST_F(LipSessionTest, EnteringWritesTheEstimateIntoTheListsAsOneEdit)
{
    ASSERT_TRUE(document.points().upperLip.empty());
    QSignalSpy active(lips, &LipSession::activeChanged);
    QString message;
    ASSERT_TRUE(lips->enter(&message)) << message.toStdString();
    EXPECT_EQ(active.count(), 1);
    ASSERT_NE(lips->classification(), nullptr);
    EXPECT_GT(lips->count(Lip::Upper), 10);
    EXPECT_GT(lips->count(Lip::Lower), 10);
    EXPECT_EQ(int(document.points().upperLip.size()), lips->count(Lip::Upper));
    EXPECT_EQ(int(document.points().lowerLip.size()), lips->count(Lip::Lower));
    EXPECT_TRUE(document.isModified());
    EXPECT_EQ(document.undoStack()->undoText(), QStringLiteral("Classify the lips"));
    document.undoStack()->undo();
    EXPECT_TRUE(document.points().upperLip.empty());
    EXPECT_FALSE(document.isModified());
}

TEST_F(LipSessionTest, AssignIsUndoableAndMovesTheVertexBetweenTheLists)
{
    ASSERT_TRUE(lips->enter(nullptr));
    const LipClassification& c = *lips->classification();
    // An upper-lip vertex.
    int index = -1;
    for (std::size_t i = 0; i < c.vertices.size() && index < 0; ++i)
        if (lips->assignment()[i] == Lip::Upper)
            index = int(i);
    ASSERT_GE(index, 0);
    const LipVertexClass& v = c.vertices[std::size_t(index)];
    const auto inList = [](const std::vector<LipVertex>& list, const LipVertexClass& v) {
        return std::any_of(list.begin(), list.end(),
                           [&v](const LipVertex& l) { return l.surface == v.surface && l.vertex == v.vertex; });
    };
    const int upperBefore = lips->count(Lip::Upper);
    QSignalSpy changed(lips, &LipSession::assignmentChanged);
    lips->assign({index}, Lip::Lower);
    EXPECT_EQ(changed.count(), 1);
    EXPECT_EQ(lips->assignment()[std::size_t(index)], Lip::Lower);
    EXPECT_EQ(lips->count(Lip::Upper), upperBefore - 1);
    EXPECT_TRUE(inList(document.points().lowerLip, v));
    EXPECT_FALSE(inList(document.points().upperLip, v));
    EXPECT_EQ(document.undoStack()->undoText(), QStringLiteral("Assign a vertex to the lower lip"));

    document.undoStack()->undo();
    EXPECT_EQ(lips->assignment()[std::size_t(index)], Lip::Upper);
    EXPECT_TRUE(inList(document.points().upperLip, v));
    document.undoStack()->redo();
    EXPECT_EQ(lips->assignment()[std::size_t(index)], Lip::Lower);

    lips->assign({index}, Lip::Lower);
    EXPECT_EQ(document.undoStack()->count(), 2) << "assigning what is already decided is no edit";
}

TEST_F(LipSessionTest, ASavedAssignmentComesBackOnReopen)
{
    ASSERT_TRUE(lips->enter(nullptr));
    int index = -1;
    for (std::size_t i = 0; i < lips->assignment().size() && index < 0; ++i)
        if (lips->assignment()[i] == Lip::Lower)
            index = int(i);
    ASSERT_GE(index, 0);
    const LipVertexClass v = lips->classification()->vertices[std::size_t(index)];
    lips->assign({index}, Lip::Upper);
    QString error;
    const QString saved = dir->filePath("lips.fdp");
    ASSERT_TRUE(document.savePoints(saved, &error)) << error.toStdString();

    Document reopened;
    reopened.setModel(document.sharedModel());
    ASSERT_TRUE(reopened.openPoints(saved, &error));
    EXPECT_FALSE(reopened.isModified());
    ASSERT_TRUE(reopened.lips()->enter(nullptr));
    EXPECT_FALSE(reopened.isModified()) << "the lists already hold the assignment: entering changes nothing";
    const int again = reopened.lips()->classification()->indexOf(v.surface, v.vertex);
    ASSERT_GE(again, 0);
    EXPECT_EQ(reopened.lips()->assignment()[std::size_t(again)], Lip::Upper);
    EXPECT_FALSE(reopened.lips()->isUndecided(again)) << "moved away from the estimate: the artist decided it";
}

TEST_F(LipSessionTest, SelectionHelpers)
{
    ASSERT_TRUE(lips->enter(nullptr));
    const LipVertexClass& first = lips->classification()->vertices.front();
    const std::vector<int> found = lips->regionIndicesOf({{first.surface, first.vertex}, {first.surface, -5}});
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0], 0);
    lips->setSelection({3, 1, 3, -2, 1 << 30});
    EXPECT_EQ(lips->selection(), (std::vector<int>{1, 3}));
    lips->toggleSelected(1);
    EXPECT_EQ(lips->selection(), (std::vector<int>{3}));
    lips->selectUndecided();
    EXPECT_EQ(int(lips->selection().size()), lips->undecidedCount());
    lips->leave();
    EXPECT_FALSE(lips->isActive());
    EXPECT_TRUE(lips->selection().empty());
}

TEST_F(LipSessionTest, ALiveReloadKeepsLipModeOnTheNewLipsAndUndoGivesTheOldListsBack)
{
    QString message;
    ASSERT_TRUE(lips->enter(&message)) << message.toStdString();
    const FdpFile before = document.points();
    const int upper = lips->count(Lip::Upper);
    // The re-export puts a new surface in front: every lip vertex is now on the next surface.
    QFile original(dir->filePath("face.wrl"));
    ASSERT_TRUE(original.open(QIODevice::ReadOnly));
    QByteArray text = original.readAll();
    text.insert(text.indexOf("\n") + 1,
                "Shape { geometry IndexedFaceSet { coord Coordinate { point [ 0 1 0, 1 1 0, "
                "0 2 0 ] } coordIndex [ 0 1 2 -1 ] } }\n");
    QTemporaryDir other;
    QFile reexported(other.filePath("face.wrl"));
    ASSERT_TRUE(reexported.open(QIODevice::WriteOnly));
    reexported.write(text);
    reexported.close();
    std::shared_ptr<LoadedModel> model = ModelLoader::loadNow(reexported.fileName(), &message);
    ASSERT_TRUE(model) << message.toStdString();

    QSignalSpy active(lips, &LipSession::activeChanged);
    document.reloadModel(model);
    EXPECT_TRUE(lips->isActive()) << "the artist stays in lip mode";
    EXPECT_EQ(active.count(), 0);
    ASSERT_NE(lips->classification(), nullptr);
    EXPECT_EQ(lips->count(Lip::Upper), upper);
    for (const LipVertexClass& v : lips->classification()->vertices)
        EXPECT_GE(v.surface, 1) << "the region is classified on the new model";
    ASSERT_FALSE(document.points().upperLip.empty());
    EXPECT_EQ(document.points().upperLip.front().surface, before.upperLip.front().surface + 1);

    document.undoStack()->undo();
    EXPECT_TRUE(document.points().samePoints(before)) << "lists and points as they were";
}

}  // namespace
}  // namespace fdp
