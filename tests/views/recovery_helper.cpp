// The editor as recovery_test.cpp runs it in a child process: fdpedit's own start-up (application and
// organisation name, so the recovery folder is the real one under the child's XDG_DATA_HOME) around the real
// MainWindow, driven from inside with QTest as an artist would drive it. Two modes:
//
//   recovery_helper crash MODEL ID=S.V... [clear=ID]...
//       opens MODEL (and the .fdp beside it), for each ID=S.V makes ID current, clicks vertex S.V in the view
//       and presses Enter; for each clear=ID makes ID current and presses Delete. Waits until the autosave has
//       written exactly this state (with the real 2 s delay), prints it, prints "ready", waits for a line on
//       stdin and then kills itself with SIGKILL: no destructor, no close event, nothing cleaned up.
//   recovery_helper offer Restore|Discard|Later
//       starts like fdpedit, waits for the recovery offer, prints its text and presses the button. After
//       Restore it waits for the model, prints the document's state, then closes the window and answers
//       Discard to the unsaved-points question (a clean exit); after the others it closes the window.
//
// Output lines: "offer TEXT", "point G.I S V X Y Z STATE", "cleared G.I", "current G.I", "modified 0|1",
// "points PATH", "ready", "closed". Exit status 0, else 3 with a line "error ..." on stdout.
#include "app/main_window.h"
#include "document/autosave.h"
#include "document/document.h"
#include "views/viewport_widget.h"

#include <QAbstractButton>
#include <QApplication>
#include <QMessageBox>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QTest>
#include <QTimer>

#include <csignal>
#include <cstdio>
#include <iostream>
#include <string>

namespace {

using namespace fdp;

int fail(const std::string& message)
{
    std::cout << "error " << message << std::endl;
    return 3;
}

const char* stateName(PointState s)
{
    switch (s) {
        case PointState::NeedsAttention: return "attention";
        case PointState::Changed: return "changed";
        case PointState::Defined: return "defined";
        case PointState::Undefined: return "undefined";
    }
    return "?";
}

void printState(const Document& document)
{
    for (const FeaturePoint& p : document.points().points)
        std::cout << "point " << formatFeaturePointId(p.id()) << ' ' << p.surface << ' ' << p.vertex << ' '
                  << p.position.x << ' ' << p.position.y << ' ' << p.position.z << ' '
                  << stateName(document.pointState(p.id())) << '\n';
    for (FeaturePointId id : document.changedPoints())
        if (!document.point(id))
            std::cout << "cleared " << formatFeaturePointId(id) << '\n';
    std::cout << "current " << formatFeaturePointId(document.currentPoint()) << '\n'
              << "modified " << (document.isModified() ? 1 : 0) << '\n'
              << "points " << document.pointsPath().toStdString() << '\n';
    std::cout.flush();
}

// Whether the recovery file holds what the document holds now.
bool autosaved(const MainWindow& window)
{
    const std::optional<Recovery> r = readRecovery(window.autosave()->filePath());
    const Document& d = *window.document();
    return r && r->points.points == d.points().points && r->points.upperLip == d.points().upperLip &&
           r->points.lowerLip == d.points().lowerLip && r->current == d.currentPoint();
}

int crash(MainWindow& window, const QStringList& args)
{
    QSignalSpy opened(&window, &MainWindow::modelOpened);
    window.openModel(args.value(0));
    if (!opened.wait(60000))
        return fail("the model did not load");
    Document& document = *window.document();
    ViewportWidget* view = window.viewport();
    view->setRenderMode(render::RenderMode::Solid);
    view->setViewPreset(render::ViewPreset::Front);
    view->frameAll();
    view->update();
    QTest::qWait(100);
    for (const QString& arg : args.mid(1)) {
        const QStringList parts = arg.split('=');
        const std::optional<FeaturePointId> id = parseFeaturePointId(parts.value(0).toStdString());
        const std::optional<FeaturePointId> cleared = parseFeaturePointId(parts.value(1).toStdString());
        if (parts.value(0) == "clear" && cleared) {
            document.setCurrentPoint(*cleared);
            QTest::keyClick(view, Qt::Key_Delete);
            continue;
        }
        const QStringList vertex = parts.value(1).split('.');
        if (!id || vertex.size() != 2)
            return fail("bad edit " + arg.toStdString());
        document.setCurrentPoint(*id);
        const QPoint at = view->screenPosition(vertex[0].toInt(), vertex[1].toInt()).toPoint();
        QTest::mouseClick(view, Qt::LeftButton, {}, at);
        if (!document.candidate())
            return fail("the click for " + arg.toStdString() + " picked nothing");
        QTest::keyClick(view, Qt::Key_Return);
    }
    // The real delay: the autosave must come by itself, a few seconds after the last edit.
    for (int waited = 0; !autosaved(window); waited += 100) {
        if (waited > 15000)
            return fail("no autosave of the edits within 15 s");
        QTest::qWait(100);
    }
    printState(document);
    std::cout << "recovery " << window.autosave()->filePath().toStdString() << '\n' << "ready" << std::endl;
    std::string line;
    std::getline(std::cin, line);
    std::raise(SIGKILL);
    return fail("still alive after SIGKILL");
}

QMessageBox* visibleBox(const char* name)
{
    for (QWidget* w : QApplication::topLevelWidgets())
        if (auto* box = qobject_cast<QMessageBox*>(w); box && box->isVisible() && box->objectName() == name)
            return box;
    return nullptr;
}

int answerOffer(MainWindow& window, const QString& answer)
{
    QMessageBox* offer = nullptr;
    for (int waited = 0; !(offer = visibleBox("recoveryOffer")); waited += 50) {
        if (waited > 10000)
            return fail("no recovery offer");
        QTest::qWait(50);
    }
    QString text = offer->text() + ' ' + offer->informativeText();
    std::cout << "offer " << text.replace('\n', ' ').toStdString() << '\n';
    QAbstractButton* button = nullptr;
    for (QAbstractButton* b : offer->buttons())
        if (b->text() == answer)
            button = b;
    if (!button)
        return fail("the offer has no button " + answer.toStdString());
    QSignalSpy opened(&window, &MainWindow::modelOpened);
    button->click();
    if (answer != QLatin1String("Restore")) {
        QTest::qWait(200);
        if (window.document()->model())
            return fail("a model was opened");
        window.close();
        std::cout << "closed" << std::endl;
        return 0;
    }
    if (!opened.wait(60000))
        return fail("the recovered model did not load");
    printState(*window.document());
    std::cout << "title-modified " << (window.isWindowModified() ? 1 : 0) << '\n';

    // A clean exit: the unsaved-points question, answered Discard.
    auto* discard = new QTimer(&window);
    discard->setInterval(50);
    QObject::connect(discard, &QTimer::timeout, [discard] {
        if (QMessageBox* box = visibleBox("unsavedPoints")) {
            discard->stop();
            box->button(QMessageBox::Discard)->click();
        }
    });
    discard->start();
    if (!window.close())
        return fail("the window did not close");
    std::cout << "closed" << std::endl;
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    // As src/app/main.cpp sets them up.
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    QSurfaceFormat::setDefaultFormat(format);
    QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
    QApplication app(argc, argv);
    QApplication::setApplicationName("fdpedit");
    QApplication::setOrganizationName("fdpedit");

    const QStringList args = app.arguments().mid(1);
    if (args.isEmpty())
        return fail("usage: recovery_helper crash MODEL ID=S.V... | offer Restore|Discard|Later");
    MainWindow window;
    window.resize(1200, 800);
    window.show();
    if (!QTest::qWaitForWindowExposed(&window))
        return fail("the window was not shown");
    QApplication::setActiveWindow(&window);  // no window manager under Xvfb: shortcuts need an active window
    if (args.front() == "crash")
        return crash(window, args.mid(1));
    if (args.front() == "offer")
        return answerOffer(window, args.value(1));
    return fail("unknown mode " + args.front().toStdString());
}
