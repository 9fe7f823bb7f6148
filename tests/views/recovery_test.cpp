// Nothing lost: the artist's edits survive a kill, and saves keep the previous file or say why they failed.
//
// The kill test runs the editor in child processes (recovery_helper.cpp): fdpedit's own start-up around the real
// MainWindow, with an isolated HOME and XDG folders, so the recovery folder is the one fdpedit really uses and
// nothing is shared with this process. The first child opens a generated face whose .fdp holds two points, clicks
// new points in the view, presses Enter and Delete as the artist would, waits for the autosave to come by itself
// and is then killed with SIGKILL: no destructor, no close event, no cleanup, exactly as in a crash. While it is
// alive its recovery file is not an orphan (its lock is held); after the kill it is. The second child starts like
// fdpedit, gets the recovery offer, presses Restore and reports what the document holds; this test compares that
// with what the first child held when it was killed, point by point, and checks that the clean exit that follows
// leaves no recovery file. The real `fdpedit` executable is this same MainWindow behind a thin main(); it cannot
// be driven from outside without a test-only switch, which the recovery path must not have.
#include "app/main_window.h"
#include "app/points_file_controller.h"
#include "document/autosave.h"
#include "document/document.h"
#include "facegen/face_generator.h"
#include "views/messages_panel.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLockFile>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include "when_shown.h"

#include <gtest/gtest.h>

#include <functional>
#include <map>

namespace fdp {
namespace {

QString vertexArg(const facegen::FaceModel& face, const char* id)
{
    const facegen::Landmark* l = face.landmark(id);
    return QStringLiteral("%1=%2.%3").arg(id).arg(l->surface).arg(l->vertex);
}

FeaturePoint pointOn(const facegen::FaceModel& face, const char* id)
{
    const facegen::Landmark* l = face.landmark(id);
    const glm::vec3 p = face.surfaces[std::size_t(l->surface)].positions[std::size_t(l->vertex)];
    const FeaturePointId fp = *parseFeaturePointId(id);
    return {fp.group, fp.index, {p.x, p.y, p.z}, l->surface, l->vertex};
}

// The helper's report: its lines by first word.
struct Report {
    std::map<std::string, std::string> points;  // "9.3" -> "s v x y z state"
    std::vector<std::string> cleared;
    std::map<std::string, std::string> values;  // current, modified, points, offer, ...
    std::string all;
};

Report parse(const QByteArray& output)
{
    Report r;
    r.all = output.toStdString();
    for (const QByteArray& raw : output.split('\n')) {
        const std::string line = raw.toStdString();
        const std::size_t space = line.find(' ');
        const std::string key = line.substr(0, space);
        const std::string rest = space == std::string::npos ? std::string() : line.substr(space + 1);
        if (key == "point")
            r.points[rest.substr(0, rest.find(' '))] = rest.substr(rest.find(' ') + 1);
        else if (key == "cleared")
            r.cleared.push_back(rest);
        else if (!key.empty())
            r.values[key] = rest;
    }
    return r;
}

class RecoveryTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        ASSERT_TRUE(temp.isValid());
        facegen::FaceOptions options;
        options.targetVertices = 4000;
        face = facegen::generateFace(options);
        model = temp.filePath("face.wrl");
        ASSERT_TRUE(facegen::writeVrmlFile(face, model.toStdString()));
        // The points as last saved: two of them.
        FdpFile saved;
        saved.points = {pointOn(face, "2.10"), pointOn(face, "9.3")};
        std::string error;
        ASSERT_TRUE(writeFdpFile(saved, temp.filePath("face.fdp").toStdString(), &error)) << error;
        QFile file(temp.filePath("face.fdp"));
        ASSERT_TRUE(file.open(QIODevice::ReadOnly));
        savedBytes = file.readAll();

        environment = QProcessEnvironment::systemEnvironment();
        for (const char* dir : {"home", "data", "config", "cache", "runtime"})
            ASSERT_TRUE(QDir(temp.path()).mkpath(dir));
        QFile::setPermissions(temp.filePath("runtime"), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
        environment.insert("HOME", temp.filePath("home"));
        environment.insert("XDG_DATA_HOME", temp.filePath("data"));
        environment.insert("XDG_CONFIG_HOME", temp.filePath("config"));
        environment.insert("XDG_CACHE_HOME", temp.filePath("cache"));
        environment.insert("XDG_RUNTIME_DIR", temp.filePath("runtime"));
        environment.insert("FDP_NO_RELAUNCH", "1");
        // Where fdpedit's AppDataLocation is with that XDG_DATA_HOME (organisation and application "fdpedit").
        recoveryDir = temp.filePath("data/fdpedit/fdpedit/recovery");
    }

    void start(QProcess& process, const QStringList& args)
    {
        process.setProcessEnvironment(environment);
        process.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        process.start(QStringLiteral(RECOVERY_HELPER_PATH), args);
        ASSERT_TRUE(process.waitForStarted(10000)) << process.errorString().toStdString();
    }

    // Reads the child's output until a line `last` (or its end, or the timeout).
    QByteArray readUntil(QProcess& process, const QByteArray& last, int timeoutMs)
    {
        QByteArray out;
        QElapsedTimer clock;
        clock.start();
        while (!out.contains("\n" + last + "\n") && clock.elapsed() < timeoutMs) {
            if (!process.waitForReadyRead(500) && process.state() == QProcess::NotRunning)
                break;
            out += process.readAllStandardOutput();
        }
        return out + process.readAllStandardOutput();
    }

    QStringList recoveryFiles() const { return QDir(recoveryDir).entryList({"*.fdprecovery"}, QDir::Files); }

    QTemporaryDir temp;
    facegen::FaceModel face;
    QString model;
    QByteArray savedBytes;
    QProcessEnvironment environment;
    QString recoveryDir;
};

TEST_F(RecoveryTest, EveryEditSurvivesASigkillAndComesBackOnRestore)
{
    // --- the session that gets killed --------------------------------------------------------------------
    QProcess editor;
    start(editor,
          {"crash", model, vertexArg(face, "4.1"), vertexArg(face, "4.2"), vertexArg(face, "8.3"), "clear=2.10"});
    const Report before = parse(readUntil(editor, "ready", 90000));
    ASSERT_TRUE(before.values.count("ready")) << "the editor did not get to its autosave:\n" << before.all;
    for (const char* id : {"4.1", "4.2", "8.3", "9.3"})
        ASSERT_TRUE(before.points.count(id)) << id << " is not defined:\n" << before.all;
    EXPECT_EQ(before.points.count("2.10"), 0u) << "Delete cleared it";
    EXPECT_EQ(before.cleared, std::vector<std::string>{"2.10"});
    EXPECT_EQ(before.values.at("modified"), "1");
    for (const char* id : {"4.1", "4.2", "8.3"})
        EXPECT_TRUE(before.points.at(id).ends_with(" changed")) << id;
    EXPECT_TRUE(before.points.at("9.3").ends_with(" defined"));

    ASSERT_EQ(recoveryFiles().size(), 1) << "one recovery file for one editor";
    EXPECT_TRUE(findOrphanedRecoveries(recoveryDir).isEmpty()) << "a running editor's file is no orphan";

    editor.write("kill\n");
    ASSERT_TRUE(editor.waitForFinished(10000));
    EXPECT_EQ(editor.exitStatus(), QProcess::CrashExit) << "killed, not exited";
    ASSERT_EQ(findOrphanedRecoveries(recoveryDir).size(), 1) << "after the kill nobody owns the file";

    // --- the next start ----------------------------------------------------------------------------------
    QProcess next;
    start(next, {"offer", "Restore"});
    ASSERT_TRUE(next.waitForFinished(90000));
    Report after = parse(next.readAllStandardOutput());
    ASSERT_EQ(next.exitCode(), 0) << after.all;
    const std::string& offer = after.values["offer"];
    EXPECT_NE(offer.find(model.toStdString()), std::string::npos) << "the offer names the model: " << offer;
    EXPECT_NE(offer.find(temp.filePath("face.fdp").toStdString()), std::string::npos)
        << "and the points file: " << offer;
    EXPECT_NE(offer.find("Autosaved: "), std::string::npos) << "and the time: " << offer;

    EXPECT_EQ(after.points, before.points) << "every point, on the same vertex, same position, same state";
    EXPECT_EQ(after.cleared, before.cleared) << "the cleared point is still cleared and shows as changed";
    EXPECT_EQ(after.values["current"], before.values.at("current"));
    EXPECT_EQ(after.values["points"], temp.filePath("face.fdp").toStdString());
    EXPECT_EQ(after.values["modified"], "1") << "restored, not saved: the artist saves";
    EXPECT_EQ(after.values["title-modified"], "1");
    EXPECT_TRUE(after.values.count("closed"));

    QFile fdp(temp.filePath("face.fdp"));
    ASSERT_TRUE(fdp.open(QIODevice::ReadOnly));
    EXPECT_EQ(fdp.readAll(), savedBytes) << "nothing was written to the .fdp";
    EXPECT_TRUE(recoveryFiles().isEmpty()) << "restored, then a clean exit: no recovery file is left";
}

TEST_F(RecoveryTest, LaterKeepsTheRecoveryAndDiscardDeletesIt)
{
    QProcess editor;
    start(editor, {"crash", model, vertexArg(face, "4.1")});
    ASSERT_TRUE(parse(readUntil(editor, "ready", 90000)).values.count("ready"));
    editor.write("kill\n");
    ASSERT_TRUE(editor.waitForFinished(10000));
    ASSERT_EQ(findOrphanedRecoveries(recoveryDir).size(), 1);

    QProcess later;
    start(later, {"offer", "Later"});
    ASSERT_TRUE(later.waitForFinished(60000));
    const Report afterLater = parse(later.readAllStandardOutput());
    ASSERT_EQ(later.exitCode(), 0) << afterLater.all;
    EXPECT_EQ(findOrphanedRecoveries(recoveryDir).size(), 1) << "Later keeps it for the next start";

    QProcess discard;
    start(discard, {"offer", "Discard"});
    ASSERT_TRUE(discard.waitForFinished(60000));
    const Report afterDiscard = parse(discard.readAllStandardOutput());
    ASSERT_EQ(discard.exitCode(), 0) << afterDiscard.all;
    EXPECT_TRUE(QDir(recoveryDir).entryList(QDir::Files).isEmpty()) << "file and lock are gone";
    QFile fdp(temp.filePath("face.fdp"));
    ASSERT_TRUE(fdp.open(QIODevice::ReadOnly));
    EXPECT_EQ(fdp.readAll(), savedBytes);
}

// --- saves ---------------------------------------------------------------------------------------------

std::shared_ptr<LoadedModel> gridModel(const QString& path)
{
    auto model = std::make_shared<LoadedModel>();
    model->path = path.toStdString();
    vrml::Surface skin;
    skin.name = "Skin";
    for (int i = 0; i < 9; ++i)
        skin.positions.push_back({float(i % 3), float(i / 3), 0.0f});
    model->scene.surfaces = {skin};
    return model;
}

QByteArray contents(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

struct SaveTest : ::testing::Test {
    SaveTest() { document.setModel(gridModel(temp.filePath("grid.wrl"))); }

    QTemporaryDir temp;
    QWidget window;
    Document document;
    MessagesPanel* messages = new MessagesPanel(&window);
    PointsFileController controller{&document, messages, &window};
};

TEST_F(SaveTest, TheFirstSaveOfASessionKeepsThePreviousFileAsTilde)
{
    const QString path = temp.filePath("grid.fdp");
    document.definePoint({8, 3}, {0, 4});
    QString error;
    ASSERT_TRUE(document.savePoints(path, &error)) << error.toStdString();  // a file from an earlier session
    const QByteArray earlier = contents(path);
    ASSERT_TRUE(document.openPoints(path, &error));

    document.definePoint({9, 3}, {0, 5});
    ASSERT_TRUE(controller.save());
    EXPECT_EQ(contents(path + "~"), earlier) << "the file as it was before this session's first save";
    const QByteArray first = contents(path);
    EXPECT_NE(first, earlier);

    document.definePoint({2, 1}, {0, 6});
    ASSERT_TRUE(controller.save());
    EXPECT_EQ(contents(path + "~"), earlier) << "later saves leave the backup alone";
    EXPECT_NE(contents(path), first);
}

TEST_F(SaveTest, AFailedSaveSaysSoAndTheDocumentStaysModified)
{
    // A file where a folder should be: no folder can be created there, even as root.
    QFile blocker(temp.filePath("not-a-folder"));
    ASSERT_TRUE(blocker.open(QIODevice::WriteOnly));
    blocker.close();
    const QString path = temp.filePath("not-a-folder/grid.fdp");
    document.definePoint({8, 3}, {0, 4});
    QString said;
    whenShown<QFileDialog>([path](QFileDialog* dialog) {
        dialog->selectFile(path);
        QMetaObject::invokeMethod(dialog, "accept");
    });
    whenShown<QMessageBox>([&said](QMessageBox* box) {
        said = box->text();
        box->button(QMessageBox::Ok)->click();
    });
    EXPECT_FALSE(controller.save());
    EXPECT_TRUE(said.contains("Could not save")) << said.toStdString();
    EXPECT_TRUE(said.contains("grid.fdp")) << said.toStdString();
    EXPECT_TRUE(document.isModified());
    EXPECT_EQ(document.pointState({8, 3}), PointState::Changed);
    EXPECT_TRUE(document.pointsPath().isEmpty()) << "the document did not move to a file it could not write";
    ASSERT_GE(messages->count(), 1);
    EXPECT_TRUE(messages->item(messages->count() - 1)->text().contains("Could not save"));
}

TEST_F(SaveTest, DiscardingAtTheUnsavedQuestionRemovesTheRecoveryFile)
{
    Autosave* autosave = new Autosave(&document, temp.filePath("recovery"));
    document.definePoint({8, 3}, {0, 4});
    ASSERT_TRUE(autosave->saveNow());
    ASSERT_TRUE(QFileInfo::exists(autosave->filePath()));
    whenShown<QMessageBox>([](QMessageBox* box) { box->button(QMessageBox::Discard)->click(); });
    EXPECT_TRUE(controller.maybeSave());
    EXPECT_FALSE(QFileInfo::exists(autosave->filePath()));
    EXPECT_TRUE(document.isModified()) << "discarding is the caller's business; the file is gone at once";
}

}  // namespace
}  // namespace fdp
