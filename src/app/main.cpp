#include "main_window.h"

#include "sys/memory_tuning.h"
#include "views/theme.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QSurfaceFormat>

#include <iostream>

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
    parser.setApplicationDescription("Marks MPEG-4 facial feature points on VRML97 face models.");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument("model", "A VRML97 face model (.wrl, .wrl.gz).", "[MODEL.wrl");
    parser.addPositionalArgument("points", "Feature points to open with it (default: the .fdp beside it).",
                                 "[POINTS.fdp]]");
    parser.process(app);
    const QStringList args = parser.positionalArguments();
    if (args.size() > 2) {
        std::cerr << "fdpedit: at most a model and a .fdp file\n";
        return 2;
    }

    fdp::MainWindow window;
    window.show();
    if (!args.isEmpty())
        window.openModel(args.front(), args.size() == 2 ? args[1] : QString());
    return app.exec();
}
