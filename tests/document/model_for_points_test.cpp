// `fdpedit face.fdp`: finding the model a points file belongs to (Document::modelForPoints).
#include "document/document.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

namespace fdp {
namespace {

struct ModelForPoints : ::testing::Test {
    QTemporaryDir dir;

    QString write(const QString& name, const QByteArray& text = "#VRML V2.0 utf8\n")
    {
        QFile f(dir.filePath(name));
        EXPECT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(text);
        return QFileInfo(f).absoluteFilePath();
    }
    QString points(const QString& name, const QByteArray& header)
    {
        return write(name, "# FDP file\n" + header + "\n    2.1 0.0 0 0 0\n");
    }
};

TEST_F(ModelForPoints, TheModelTheHeaderNamesWinsOverTheBaseName)
{
    const QString named = write("head.wrl");
    write("points.wrl");
    EXPECT_EQ(Document::modelForPoints(points("points.fdp", "1.0 head.wrl 0 0 0 0 0 0")), named);
}

TEST_F(ModelForPoints, AWindowsPathInTheHeaderIsLookedForBesideThePoints)
{
    const QString named = write("Kungen.wrl.gz");
    EXPECT_EQ(Document::modelForPoints(points("k.fdp", R"(1.0 C:\My Documents\test face\Kungen 0 0 0 0 0 0)")), named);
}

TEST_F(ModelForPoints, WithoutAUsableHeaderTheBaseNameWithAModelSuffix)
{
    const QString model = write("face.obj");
    EXPECT_EQ(Document::modelForPoints(points("face.fdp", "1.0 missing.wrl 0 0 0 0 0 0")), model);
    const QString vrml = write("other.wrl");
    EXPECT_EQ(Document::modelForPoints(points("other.fdp", "1.0")), vrml);
}

TEST_F(ModelForPoints, NoneIsEmptyAndThePointsFileItselfIsNeverTheModel)
{
    EXPECT_TRUE(Document::modelForPoints(points("alone.fdp", "1.0 alone.fdp 0 0 0 0 0 0")).isEmpty());
    EXPECT_TRUE(Document::modelForPoints(dir.filePath("absent.fdp")).isEmpty());
}

}  // namespace
}  // namespace fdp
