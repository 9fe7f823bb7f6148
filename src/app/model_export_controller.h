#pragma once

#include <QObject>
#include <QString>

class QWidget;

namespace fdp {

class Document;
class MessagesPanel;

// File > Export VRML97: writes the document's model as VRML97 (vrml/scene_writer.h) with the surface numbering
// kept, so the points refer to the written file unchanged (docs/model-formats.md). The model in the editor
// and its points path stay as they are. Dialogs are parented to `window`; reports go to the messages panel.
class ModelExportController : public QObject {
    Q_OBJECT
public:
    ModelExportController(Document* document, MessagesPanel* messages, QWidget* window);

    // Asks where to write (MODEL.wrl beside the model by default, MODEL-export.wrl for a VRML model), then
    // exports; a failure shows a message box and leaves any existing file as it was.
    void chooseAndExport();

    // Writes the model to `path` (gzip-compressed when it ends in .gz or .wrz). False, with `error` set, when
    // there is no model or the file cannot be written; what the file cannot carry goes to the messages panel.
    bool exportTo(const QString& path, QString* error);

    static QString suggestedPath(const QString& modelPath);

signals:
    void exported(const QString& path);

private:
    Document* m_document;
    MessagesPanel* m_messages;
    QWidget* m_window;
};

}  // namespace fdp
