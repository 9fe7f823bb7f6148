#pragma once

#include <QObject>
#include <QString>

class QWidget;

namespace fdp {

class Document;
class MessagesPanel;

// The points file as the artist handles it: open (with the re-match report), save, save as, and the question
// before unsaved points would be lost. Dialogs are parented to `window`; reports go to the messages panel.
class PointsFileController : public QObject {
    Q_OBJECT
public:
    PointsFileController(Document* document, MessagesPanel* messages, QWidget* window);

    // Opens `path` against the document's model and reports what the reader and re-matching found: each line
    // in the messages panel, and a summary box when re-matching changed or flagged anything.
    bool openPoints(const QString& path);
    // After a model was opened: its .fdp beside it, when there is one (thesis 4.3.2).
    void openBesideModel();
    void choosePointsFile();

    // Save writes to the points path, or asks for one (beside the model by default) when there is none.
    bool save();
    bool saveAs();
    // Before the points would be dropped (closing, opening another model or points file): when they are
    // modified, asks Save / Discard / Cancel. True: go on.
    bool maybeSave();

signals:
    void pointsOpened(const QString& path);
    void pointsSaved(const QString& path);

private:
    bool saveTo(const QString& path);
    void report(const QString& path);

    Document* m_document;
    MessagesPanel* m_messages;
    QWidget* m_window;
};

}  // namespace fdp
