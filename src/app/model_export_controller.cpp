#include "model_export_controller.h"

#include "document/document.h"
#include "views/messages_panel.h"
#include "vrml/scene_writer.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>

namespace fdp {

ModelExportController::ModelExportController(Document* document, MessagesPanel* messages, QWidget* window)
    : QObject(window), m_document(document), m_messages(messages), m_window(window)
{}

QString ModelExportController::suggestedPath(const QString& modelPath)
{
    const QFileInfo info(modelPath);
    QString base = info.fileName();
    for (const char* suffix : {".wrl.gz", ".vrml.gz", ".wrz", ".wrl", ".vrml", ".gz"})
        if (base.endsWith(QLatin1String(suffix), Qt::CaseInsensitive)) {
            base.chop(int(qstrlen(suffix)));
            return info.dir().filePath(base + QStringLiteral("-export.wrl"));
        }
    return info.dir().filePath(info.completeBaseName() + QStringLiteral(".wrl"));
}

void ModelExportController::chooseAndExport()
{
    if (!m_document->scene()) {
        QMessageBox::information(m_window, tr("Export VRML97"), tr("Open a model first."));
        return;
    }
    const QString path = QFileDialog::getSaveFileName(m_window, tr("Export VRML97"), suggestedPath(m_document->path()),
                                                      tr("VRML97 models (*.wrl *.wrl.gz)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!exportTo(path, &error))
        QMessageBox::warning(m_window, tr("Export VRML97"), error);
}

bool ModelExportController::exportTo(const QString& path, QString* error)
{
    const vrml::Scene* scene = m_document->scene();
    if (!scene) {
        *error = tr("Open a model first.");
        return false;
    }
    vrml::WriteOptions options;
    options.gzip = path.endsWith(QLatin1String(".gz"), Qt::CaseInsensitive) ||
                   path.endsWith(QLatin1String(".wrz"), Qt::CaseInsensitive);
    const vrml::WriteResult written = vrml::writeSceneFile(*scene, path.toStdString(), options);
    for (const std::string& warning : written.warnings)
        m_messages->addMessage(QString::fromStdString(warning), MessagesPanel::Kind::Warning);
    if (!written.ok) {
        *error = QString::fromStdString(written.error);
        m_messages->addError(*error);
        return false;
    }
    m_messages->addMessage(tr("Exported %1 surfaces to %2; the feature points refer to it unchanged.")
                               .arg(scene->surfaces.size())
                               .arg(QFileInfo(path).fileName()),
                           MessagesPanel::Kind::Note);
    emit exported(path);
    return true;
}

}  // namespace fdp
