#include "main_window.h"
#include "motion_controller.h"

#include "document/document.h"
#include "sys/memory_tuning.h"
#include "views/theme.h"
#include "views/viewport_widget.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDockWidget>
#include <QFileInfo>
#include <QSurfaceFormat>
#include <QTimer>

#include <iostream>
#include <memory>
#include <optional>

namespace {

// FDP_EXIT_AFTER_FIRST_FRAME=1 (bench/startup_bench.cpp times the start with it): once the first frame of the
// opened model (or of the empty window, without one) is on screen, print "first frame" and quit.
void exitAfterFirstFrame(fdp::MainWindow& window, bool withModel)
{
    const auto armed = [viewport = window.viewport()] {
        QObject::connect(
            viewport, &QOpenGLWidget::frameSwapped, qApp,
            [] {
                std::cout << "first frame" << std::endl;
                QCoreApplication::quit();
            },
            Qt::SingleShotConnection);
    };
    if (withModel)
        QObject::connect(window.document(), &fdp::Document::sceneReplaced, qApp, armed, Qt::SingleShotConnection);
    else
        armed();
}

// --pose "3=600,12=200": FAP numbers 3..68 and values; nullopt when the text is not that.
std::optional<fdp::motion::Pose> parsePoseOption(const QString& text)
{
    fdp::motion::Pose pose;
    const QStringList items = text.split(',', Qt::SkipEmptyParts);
    for (const QString& item : items) {
        const QStringList parts = item.split('=');
        bool fapOk = false, valueOk = false;
        const int fap = parts.size() == 2 ? parts[0].trimmed().toInt(&fapOk) : 0;
        const float value = parts.size() == 2 ? parts[1].trimmed().toFloat(&valueOk) : 0.0f;
        if (!fapOk || !valueOk || fap < fdp::motion::kFirstLowLevelFap || fap > fdp::motion::kLastFap)
            return std::nullopt;
        pose[fap] = value;
    }
    if (items.isEmpty())
        return std::nullopt;
    return pose;
}

// The first time the face has a motion, shows it in `pose` (the Motion panel follows, brought to the front).
void poseWhenCloned(fdp::MainWindow& window, const fdp::motion::Pose& pose)
{
    fdp::MotionController* motion = window.motion();
    if (auto* dock = window.findChild<QDockWidget*>("motionDock"))
        QTimer::singleShot(0, dock, [dock] { dock->raise(); });
    auto connection = std::make_shared<QMetaObject::Connection>();
    *connection = QObject::connect(motion, &fdp::MotionController::motionChanged, motion, [motion, pose, connection] {
        if (!motion->motion())
            return;
        QObject::disconnect(*connection);
        motion->setPose(pose);
    });
}

}  // namespace

int main(int argc, char** argv)
{
    fdp::sys::relaunchWithMemoryTuning(argv);
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    QSurfaceFormat::setDefaultFormat(format);
    QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);

    QApplication app(argc, argv);
    QApplication::setApplicationName("fdpedit");
    QApplication::setOrganizationName("fdpedit");
    QApplication::setApplicationVersion(FDP_VERSION);
    fdp::applyDarkTheme(app);

    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Marks MPEG-4 facial feature points on face models (VRML97, OBJ, glTF, FBX, ...).");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument("model",
                                 "A face model (.wrl, .wrl.gz, .obj, .gltf, ...), or only a .fdp file: the model "
                                 "it names, or of its name, beside it.",
                                 "[MODEL");
    parser.addPositionalArgument("points", "Feature points to open with it (default: the .fdp beside it).",
                                 "[POINTS.fdp]]");
    const QCommandLineOption guideOption("guide",
                                         "The animated guide face to clone the motion from (a .wrl with its .fdp "
                                         "and .morphs.json[.gz] beside it; default: the guide face of the "
                                         "preferences).",
                                         "G.wrl");
    const QCommandLineOption poseOption("pose", "Show the face posed once its motion is cloned: \"3=600,12=200\".",
                                        "FAPS");
    parser.addOption(guideOption);
    parser.addOption(poseOption);
    parser.process(app);
    const QStringList args = parser.positionalArguments();
    if (args.size() > 2) {
        std::cerr << "fdpedit: at most a model and a .fdp file\n";
        return 2;
    }

    QString model = args.value(0);
    QString points = args.value(1);
    if (args.size() == 1 && model.endsWith(QLatin1String(".fdp"), Qt::CaseInsensitive)) {
        points = model;
        model = fdp::Document::modelForPoints(points);
        if (model.isEmpty())
            std::cerr << "fdpedit: no model for " << qPrintable(points)
                      << " beside it (the one its header names, or one of its name); open the model first\n";
    }

    std::optional<fdp::motion::Pose> pose;
    if (parser.isSet(poseOption)) {
        pose = parsePoseOption(parser.value(poseOption));
        if (!pose) {
            std::cerr << "fdpedit: --pose wants FAP=VALUE pairs separated by commas, FAPs 3 to 68\n";
            return 2;
        }
    }

    fdp::MainWindow window;
    if (parser.isSet(guideOption))
        window.motion()->setGuideFace(QFileInfo(parser.value(guideOption)).absoluteFilePath());
    if (pose)
        poseWhenCloned(window, *pose);
    if (qEnvironmentVariableIsSet("FDP_EXIT_AFTER_FIRST_FRAME"))
        exitAfterFirstFrame(window, !model.isEmpty());
    // The model is read on the loader's thread while the window shows and draws its first, empty frame.
    if (!model.isEmpty())
        window.openModel(model, points);
    window.show();
    return app.exec();
}
