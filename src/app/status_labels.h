#pragma once

#include <QObject>
#include <QString>

#include <functional>

class QLabel;
class QProgressBar;
class QStatusBar;
class QToolButton;

namespace fdp {

class Document;
class ModelLoader;
struct HoverInfo;

// The window's status bar widgets: the current point with a hint on what to do with it, the vertex under the
// cursor, the model with its size, and the loading progress with its Cancel button. They follow the document
// and the loader by themselves; the window tells them only about hovering and loads.
class StatusLabels : public QObject {
    Q_OBJECT
public:
    StatusLabels(Document* document, ModelLoader* loader, QStatusBar* statusBar);

    // Describes the candidate when it is a suggestion ("confidence 0.42"); empty otherwise.
    void setCandidateDescription(std::function<QString()> describe) { m_describeCandidate = std::move(describe); }

    void showHover(const HoverInfo& hover);
    void updatePointLabel();
    void updateModelLabel();

    void loadStarted(const QString& path);
    void loadFinished();
    void loadFailed(bool cancelled);

private:
    QString pointHint() const;

    Document* m_document;
    std::function<QString()> m_describeCandidate;
    QLabel* m_hoverLabel;
    QLabel* m_pointLabel;  // the current point, visible even with the points panel closed
    QLabel* m_modelLabel;
    QProgressBar* m_progress;
    QToolButton* m_cancel;
};

}  // namespace fdp
