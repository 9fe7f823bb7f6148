// The hostile and malformed corpus through the real editor under Xvfb: every file of tests/data/malformed (by its
// row in expected.tsv), the hostile .fdp files and the hostile models of tests/data/hostile, opened the way the
// artist opens them (File > Open's path MainWindow::openModel, File > Open points through its file dialog); the
// refused ones and the points files over a document with unsaved points. For each file the test checks what the
// artist sees: the editor asks before the points would be dropped, a refused file's error with its file, line and
// column in the error box and in the Messages panel, a file that loads with its warning in the Messages panel;
// that the window is still alive and answers; and that when the file is refused, the unsaved points are still in
// the document, still unsaved, and in the recovery file again. A file still loading after the budget is a hang.
#include "app/editor_actions.h"
#include "app/main_window.h"
#include "document/autosave.h"
#include "document/document.h"
#include "document/model_loader.h"
#include "views/messages_panel.h"
#include "views/viewport_widget.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fdp {
namespace {

const QString kData = QStringLiteral(FDP_TEST_DATA_DIR);
#if defined(__SANITIZE_ADDRESS__)
constexpr int kSanitizerFactor = 4;  // ASan + UBSan code runs a few times slower
#else
constexpr int kSanitizerFactor = 1;
#endif
// Far longer than any of these small files takes to load: a file still loading after this is a hang.
constexpr int kHangMs = 10000 * kSanitizerFactor;
// The editor's peak resident memory after all files of a test: far above what they need, far below an expansion
// bomb that got through (ASan's shadow memory and quarantine come on top under the sanitizers).
constexpr long kPeakKiB = (kSanitizerFactor == 1 ? 1536L : 4096L) * 1024;

struct ModelRow {
    std::string file, severity, message, in;
    int line = 0, column = 0, tableLine = 0;
};

std::vector<std::string> splitTabs(const std::string& line)
{
    std::vector<std::string> out;
    std::stringstream in(line);
    std::string cell;
    while (std::getline(in, cell, '\t'))
        out.push_back(cell);
    return out;
}

std::vector<ModelRow> malformedRows()
{
    std::vector<ModelRow> rows;
    std::ifstream in(FDP_TEST_DATA_DIR "/malformed/expected.tsv");
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        if (line.empty() || line[0] == '#')
            continue;
        const std::vector<std::string> c = splitTabs(line);
        if (c.size() == 7)  // the VRML suite reports malformed rows
            rows.push_back({c[0], c[1], c[4], c[6] == "-" ? std::string() : c[6], std::atoi(c[2].c_str()),
                            std::atoi(c[3].c_str()), number});
    }
    return rows;
}

long peakResidentKiB()
{
    std::ifstream status("/proc/self/status");
    std::string key;
    long value = 0;
    while (status >> key)
        if (key == "VmHWM:" && status >> value)
            return value;
    return 0;
}

// Answers every dialog the editor opens, as the artist would: Discard to the unsaved-points question (counted),
// the file asked for in a file dialog, OK to any other message box (its text kept for the test to read).
class DialogAnswerer : public QObject {
public:
    DialogAnswerer()
    {
        m_timer.setInterval(10);
        connect(&m_timer, &QTimer::timeout, this, &DialogAnswerer::answer);
        m_timer.start();
    }

    int unsavedQuestions = 0;
    QString fileToChoose;
    QStringList boxes;  // "title\ntext\ninformative text" of each box answered with OK

    void clear()
    {
        unsavedQuestions = 0;
        boxes.clear();
    }

private:
    void answer()
    {
        for (QWidget* w : QApplication::topLevelWidgets()) {
            if (!w->isVisible())
                continue;
            if (auto* dialog = qobject_cast<QFileDialog*>(w)) {
                dialog->selectFile(fileToChoose);
                QMetaObject::invokeMethod(dialog, "accept");
            } else if (auto* box = qobject_cast<QMessageBox*>(w)) {
                if (box->objectName() == QLatin1String("unsavedPoints")) {
                    ++unsavedQuestions;
                    box->button(QMessageBox::Discard)->click();
                } else {
                    boxes << box->windowTitle() + '\n' + box->text() + '\n' + box->informativeText();
                    box->close();
                }
            }
        }
    }

    QTimer m_timer;
};

class HostileFilesInTheEditor : public ::testing::Test {
protected:
    void SetUp() override
    {
        ASSERT_TRUE(QFile::copy(kData + "/cli/two-shapes.wrl", dir.filePath("face.wrl")));
        window = std::make_unique<MainWindow>();
        window->resize(800, 560);
        window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
        QApplication::setActiveWindow(window.get());
        window->autosave()->setDelay(20);
        document = window->document();
        messages = window->findChild<MessagesPanel*>();
        ASSERT_NE(messages, nullptr);
    }

    // The artist's work in progress: the base model with three points placed and not saved.
    void openWorkInProgress()
    {
        if (document->isModified() && document->path() == dir.filePath("face.wrl") && !unsaved.empty() &&
            document->points().points == unsaved && document->pointsPath().isEmpty())
            return;
        ASSERT_TRUE(open(dir.filePath("face.wrl")) == Outcome::Opened) << "the base model did not open";
        document->definePoint({2, 1}, {0, 0});
        document->definePoint({8, 3}, {0, 2});
        document->definePoint({9, 3}, {1, 1});
        ASSERT_TRUE(document->isModified());
        unsaved = document->points().points;
        ASSERT_EQ(unsaved.size(), 3u);
    }

    enum class Outcome { Opened, Failed, Hung };

    // File > Open of `path`; waits for the editor to show it or to give up on it.
    Outcome open(const QString& path)
    {
        QSignalSpy opened(window.get(), &MainWindow::modelOpened);
        QSignalSpy failed(window.get(), &MainWindow::modelFailed);
        window->openModel(path);
        QElapsedTimer clock;
        clock.start();
        while (opened.isEmpty() && failed.isEmpty() && clock.elapsed() < kHangMs)
            QTest::qWait(5);
        if (!failed.isEmpty())
            failMessage = failed.front().at(0).toString();
        return !opened.isEmpty() ? Outcome::Opened : !failed.isEmpty() ? Outcome::Failed : Outcome::Hung;
    }

    QStringList panelLines() const
    {
        QStringList lines;
        for (int i = 0; i < messages->count(); ++i)
            lines << messages->item(i)->text();
        return lines;
    }

    bool panelHas(const QString& text) const { return panelLines().join('\n').contains(text); }

    // Alive and answering: the event loop turns, a view mode action takes effect, the view repaints.
    void expectResponsive(const std::string& file)
    {
        EXPECT_TRUE(window->isVisible()) << file;
        bool turned = false;
        QTimer::singleShot(0, [&turned] { turned = true; });
        QTest::qWait(1);
        EXPECT_TRUE(turned) << file << ": the event loop does not turn";
        window->actions().wireframe->trigger();
        EXPECT_EQ(window->viewport()->renderMode(), render::RenderMode::Wireframe) << file;
        window->actions().solid->trigger();
        EXPECT_EQ(window->viewport()->renderMode(), render::RenderMode::Solid) << file;
        EXPECT_FALSE(window->loader()->isRunning()) << file;
    }

    // The unsaved points are still the document's, still unsaved, and written to the recovery file again.
    void expectUnsavedPointsKept(const std::string& file)
    {
        EXPECT_EQ(document->path(), dir.filePath("face.wrl")) << file << ": the open model was dropped";
        EXPECT_EQ(document->points().points, unsaved) << file << ": the unsaved points changed";
        EXPECT_TRUE(document->isModified()) << file;
        const QString recovery = window->autosave()->filePath();
        QElapsedTimer clock;
        clock.start();
        while (!QFileInfo::exists(recovery) && clock.elapsed() < 2000)
            QTest::qWait(10);
        const std::optional<Recovery> r = readRecovery(recovery);
        ASSERT_TRUE(r) << file << ": after the failed open the unsaved points are in no recovery file";
        EXPECT_EQ(r->points.points, unsaved) << file;
        EXPECT_EQ(r->modelPath, QFileInfo(dir.filePath("face.wrl")).absoluteFilePath()) << file;
    }

    // Opens one model of the corpus over the work in progress and checks what the artist sees.
    void checkModel(const QString& path, const ModelRow& row)
    {
        const std::string name = row.file;
        SCOPED_TRACE(name + (row.tableLine ? " (expected.tsv line " + std::to_string(row.tableLine) + ")" : ""));
        // A file that loads replaces the document (after the same question, which the refused files check), so
        // those open one after the other without unsaved work in between.
        const bool refused = row.severity == "error";
        if (refused)
            openWorkInProgress();
        dialogs.clear();
        failMessage.clear();
        const bool wasModified = document->isModified();
        const Outcome outcome = open(path);
        ASSERT_NE(outcome, Outcome::Hung) << name << " was still loading after " << kHangMs << " ms";
        EXPECT_EQ(dialogs.unsavedQuestions, wasModified ? 1 : 0)
            << name << ": the editor must ask before dropping unsaved points, and only then";
        if (refused) {
            EXPECT_TRUE(wasModified);
        }
        const QString message = QString::fromStdString(row.message);
        if (refused) {
            ASSERT_EQ(outcome, Outcome::Failed) << name << " was opened";
            const std::string place =
                row.line > 0 ? ":" + std::to_string(row.line) + ":" + std::to_string(row.column) : std::string();
            const QString where = QString::fromStdString((row.in.empty() ? row.file : row.in) + place + ": error: ");
            EXPECT_TRUE(failMessage.contains(where)) << "expected " << where.toStdString() << " in\n"
                                                     << failMessage.toStdString();
            EXPECT_TRUE(failMessage.contains(message)) << failMessage.toStdString();
            ASSERT_EQ(dialogs.boxes.size(), 1) << dialogs.boxes.join("\n---\n").toStdString();
            EXPECT_TRUE(dialogs.boxes.front().contains(where)) << dialogs.boxes.front().toStdString();
            EXPECT_TRUE(dialogs.boxes.front().contains(message)) << dialogs.boxes.front().toStdString();
            EXPECT_TRUE(panelHas(failMessage)) << panelLines().join('\n').toStdString();
            EXPECT_TRUE(messages->isVisibleTo(window.get())) << "the Messages panel is not shown";
            expectUnsavedPointsKept(name);
        } else {
            ASSERT_EQ(outcome, Outcome::Opened) << name << " was refused: " << failMessage.toStdString();
            EXPECT_EQ(document->path(), path);
            EXPECT_FALSE(document->isModified());
            if (row.severity == "warning") {
                EXPECT_TRUE(panelHas(message)) << "expected ..." << row.message << "... in\n"
                                               << panelLines().join('\n').toStdString();
                EXPECT_TRUE(messages->isVisibleTo(window.get())) << "the Messages panel is not shown";
            } else {
                EXPECT_FALSE(panelHas(QStringLiteral("warning:")) || panelHas(QStringLiteral("error:")))
                    << panelLines().join('\n').toStdString();
            }
        }
        expectResponsive(name);
    }

    // File > Open points of `path` over the work in progress: refused files keep the unsaved points; files that
    // load (the artist chose Discard) say what they dropped, with its line and column.
    void checkPoints(const std::string& file, const std::string& message, bool refused)
    {
        SCOPED_TRACE(file);
        openWorkInProgress();
        dialogs.clear();
        const QString path = kData + "/hostile/" + QString::fromStdString(file);
        dialogs.fileToChoose = path;
        const int linesBefore = messages->count();
        window->actions().openPoints->trigger();
        QElapsedTimer clock;
        clock.start();
        while (clock.elapsed() < 200)  // the non-modal re-match summary, when there is one
            QTest::qWait(10);
        EXPECT_EQ(dialogs.unsavedQuestions, 1) << file << ": the editor did not ask before dropping unsaved points";
        QStringList added = panelLines().mid(linesBefore);
        EXPECT_TRUE(added.join('\n').contains(QString::fromStdString(message)))
            << "expected ..." << message << "... in the Messages panel, found\n"
            << added.join('\n').toStdString();
        EXPECT_TRUE(messages->isVisibleTo(window.get())) << "the Messages panel is not shown";
        if (refused) {
            ASSERT_EQ(dialogs.boxes.size(), 1) << dialogs.boxes.join("\n---\n").toStdString();
            EXPECT_TRUE(dialogs.boxes.front().contains(QString::fromStdString(message)))
                << dialogs.boxes.front().toStdString();
            EXPECT_NE(document->pointsPath(), path);
            expectUnsavedPointsKept(file);
        } else {
            EXPECT_EQ(document->pointsPath(), path) << file << " was not opened";
        }
        expectResponsive(file);
    }

    void TearDown() override
    {
        EXPECT_LT(peakResidentKiB(), kPeakKiB) << "the editor's peak memory";
        // A clean exit: the unsaved-points question is answered Discard by the answerer.
        window.reset();
    }

    QTemporaryDir dir;
    DialogAnswerer dialogs;
    std::unique_ptr<MainWindow> window;
    Document* document = nullptr;
    MessagesPanel* messages = nullptr;
    std::vector<FeaturePoint> unsaved;
    QString failMessage;
};

TEST_F(HostileFilesInTheEditor, RefusedModelsSayWhereAndWhyAndKeepTheUnsavedPoints)
{
    int checked = 0;
    for (const ModelRow& row : malformedRows())
        if (row.severity == "error") {
            checkModel(kData + "/malformed/" + QString::fromStdString(row.file), row);
            ++checked;
        }
    EXPECT_GE(checked, 40);
}

TEST_F(HostileFilesInTheEditor, ModelsThatLoadShowTheirWarningsInTheMessagesPanel)
{
    int checked = 0;
    for (const ModelRow& row : malformedRows())
        if (row.severity != "error") {
            checkModel(kData + "/malformed/" + QString::fromStdString(row.file), row);
            ++checked;
        }
    EXPECT_GE(checked, 25);
    // The hostile models of tests/data/hostile: a texture that is not an image, files outside the model's folder.
    const auto warningRow = [](const std::string& file, const QString& message) {
        ModelRow row;
        row.file = file;
        row.severity = "warning";
        row.message = message.toStdString();
        return row;
    };
    checkModel(
        kData + "/hostile/texture_not_an_image.wrl",
        warningRow("texture_not_an_image.wrl", "not_an_image.png: warning: the texture is not a readable image"));
    checkModel(
        kData + "/hostile/outside_folder/reaches_out.wrl",
        warningRow("reaches_out.wrl", "Inline file '" + kData + "/cli/two-shapes.wrl' is outside the model's folder"));
    checkModel(
        kData + "/hostile/outside_folder/reaches_out.wrl",
        warningRow("reaches_out.wrl", "texture '" + kData + "/hostile/bmp_texture.bmp' is outside the model's folder"));
}

TEST_F(HostileFilesInTheEditor, PointsFilesSayWhereAndWhy)
{
    checkPoints("binary_garbage.fdp", "binary_garbage.fdp:1:1: error: binary data (byte 0x7F)", true);
    checkPoints("utf16.fdp", "utf16.fdp:1:1: error: the file is UTF-16 text", true);
    checkPoints("nul_bytes_after_points.fdp", "nul_bytes_after_points.fdp:3:1: error: binary data (byte 0x00)", false);
    checkPoints("nan_coordinate.fdp", "nan_coordinate.fdp:3:9: error: the x coordinate 'nan' is not a finite number",
                false);
    checkPoints("inf_coordinate.fdp", "inf_coordinate.fdp:4:13: error: the y coordinate '-inf' is not a finite number",
                false);
    checkPoints("huge_counts.fdp",
                "huge_counts.fdp:4:5: error: expected the number of vertices after NUL, found '4294967296'", false);
    checkPoints("points_lacking_vertices.fdp", "9.3 needs re-positioning", false);
}

}  // namespace
}  // namespace fdp
