#pragma once

#include <QImage>
#include <QObject>
#include <QVector3D>
#include <QString>

#include <atomic>
#include <memory>
#include <thread>

class QAction;
class QProgressBar;
class QStatusBar;
class QToolButton;
class QWidget;

namespace fdp {

namespace detect {
class LandmarkModel;
}

class Document;
class GuideView;
class MessagesPanel;
class SuggestionController;

// Points > Detect points in the window (issue 17): the face is found on the model's own off-screen renders and
// every point placed from its landmarks and the guide face (src/detect/), on a worker thread with progress and a
// Cancel button in the status bar. The result becomes the suggestions the SuggestionController shows (ghosts;
// nothing is defined until the artist accepts), re-placed after every accepted point; the Messages panel says
// what was found, and its summary line (double-click) shows the picture the landmarks were found on. The points
// already defined are kept and anchor the detection. The predictor is read once, on the first run, and kept.
class DetectionController : public QObject {
    Q_OBJECT
public:
    DetectionController(Document* document, GuideView* guide, SuggestionController* suggestions,
                        MessagesPanel* messages, QStatusBar* status, QAction* action, QWidget* window);
    // Cancels a run and waits for its thread (at most the few seconds of reading the predictor).
    ~DetectionController() override;

    // The predictor file from the preferences; empty: detect::findPredictor's default search.
    void setPredictorPath(const QString& path) { m_predictorPath = path; }
    bool isRunning() const { return m_running; }
    // Starts a run; while one runs, cancels it (the action's second press).
    void toggle();
    // Asks the running detection to stop; its result, if it still comes, is dropped. Points are left as they were.
    void cancel();
    // The last detection's close-up with its landmarks drawn (null before the first face found).
    const QImage& picture() const { return m_picture; }
    // Opens the picture, cropped to the face and a margin, in a small window of its own.
    void showPicture();

signals:
    // A run ended: found a face (its points are the suggestions now), or not, or failed, or was cancelled.
    void finished(bool found);
    // The Messages panel has something the artist should see.
    void showMessages();
    // A face was found looking along `front`, with `up` (world).
    void faceFound(const QVector3D& front, const QVector3D& up);

public:
    // What a run reads and what it brings back (defined in the .cpp).
    struct Run;
    struct Outcome;

private:
    void start();
    void onProgress(unsigned generation, float fraction, const QString& step);
    void onOutcome(unsigned generation, std::shared_ptr<Outcome> outcome);
    void reportFound(const Outcome& outcome);
    void reportProblem(const QString& status, const QString& message);
    void endRun();

    Document* m_document;
    GuideView* m_guide;
    SuggestionController* m_suggestions;
    MessagesPanel* m_messages;
    QStatusBar* m_status;
    QAction* m_action;
    QWidget* m_window;
    QProgressBar* m_progress;
    QToolButton* m_cancelButton;

    QString m_predictorPath;
    std::shared_ptr<const detect::LandmarkModel> m_landmarks;  // read once, kept
    std::string m_landmarksPath;                               // the file it was read from
    QImage m_picture;
    QRect m_pictureFace;  // the part of it the dialog shows

    std::thread m_worker;
    std::shared_ptr<std::atomic<bool>> m_cancel;
    bool m_running = false;
    unsigned m_generation = 0;
};

}  // namespace fdp
