#pragma once

#include "motion/animated_guide.h"
#include "motion/clone.h"
#include "motion/fap_table.h"
#include "motion/motion_check.h"
#include "motion/motion_set.h"
#include "render/render_settings.h"

#include <QObject>
#include <QString>
#include <QTimer>

#include <atomic>
#include <functional>
#include <memory>
#include <thread>
#include <vector>

class QLabel;
class QStatusBar;

namespace fdp {

class Document;
class MessagesPanel;
class ViewportWidget;
struct LoadedModel;

// The motion of the open face (issue 18): the guide face's morph targets (motion/animated_guide.h) cloned onto the
// document's model through both faces' points and lip lists (motion/clone.h) on a worker thread, again ~300 ms
// after each change of the points or lip lists (a clone still running is cancelled), and the current pose applied
// to the main view (ViewportWidget::setPosedPositions). The status bar says while it clones; the clone report's
// warnings go to the Messages panel. The pose is not an edit: not undoable, not saved.
class MotionController : public QObject {
    Q_OBJECT
public:
    MotionController(Document* document, ViewportWidget* view, MessagesPanel* messages, QStatusBar* status,
                     QObject* parent = nullptr);
    ~MotionController() override;

    // The animated source: the guide face at `path` with its .fdp and motion file beside it, read on a worker
    // thread; a failure (no motion file beside it) is what unavailableReason() says. Asks for a clone when read.
    void setGuideFace(const QString& path);
    // A guide already read (tests, or a caller that has one); null with `error` says why there is none.
    void setGuide(std::shared_ptr<const motion::AnimatedGuide> guide, const QString& error = {});
    const motion::AnimatedGuide* guide() const { return m_guide.get(); }
    QString guidePath() const { return m_guidePath; }

    // What clones (motion::cloneMotion by default); called on the worker thread.
    using CloneFunction =
        std::function<motion::CloneResult(const motion::CloneInput& input, const std::atomic<bool>* cancel)>;
    void setCloneFunction(CloneFunction clone);
    // The wait after a change of the points before cloning (300 ms); 0 clones at the next event loop turn.
    void setDebounce(int milliseconds) { m_debounce.setInterval(milliseconds); }

    // The cloned motion for the document's model; null while there is none (then unavailableReason says why).
    const motion::MotionSet* motion() const { return m_motion && !m_motion->empty() ? m_motion.get() : nullptr; }
    // One line for the Motion panel when there is no motion: no model, no guide motion, too few points, cloning.
    QString unavailableReason() const;
    const motion::CloneReport& lastReport() const { return m_report; }
    bool isCloning() const { return m_running || m_debounce.isActive(); }
    // The status bar's "Cloning the motion..." while a clone runs; empty otherwise.
    QString statusText() const;
    // Blocks until no clone is waiting or running and the last result is applied (tests).
    void waitForIdle();

    // The pose shown; the neutral pose shows the model as it is.
    const motion::Pose& pose() const { return m_pose; }
    void setPose(const motion::Pose& pose);
    void setFap(int fap, float value);
    void setNeutral() { setPose({}); }
    // The model's positions in `pose` (per surface); empty without a model or a motion.
    std::vector<std::vector<glm::vec3>> posedPositions(const motion::Pose& pose) const;
    // Markers drawn over the posed face (lip mode's tears), made from the posed positions at each pose.
    using PoseMarkers = std::function<std::vector<render::Marker>(const std::vector<std::vector<glm::vec3>>& posed)>;
    void setPoseMarkers(PoseMarkers markers);

    // Validation's motion check over the cloned motion (motion::checkMotion); empty without a motion.
    motion::MotionCheckResult checkMotion() const;

signals:
    // The motion became available, was cloned again, or went away (unavailableReason says why).
    void motionChanged();
    void poseChanged();

private:
    void request();
    void startClone();
    void onCloned(unsigned generation, std::shared_ptr<motion::CloneResult> result);
    void joinWorker();
    void showPose();
    void setStatus(const QString& text);

    Document* m_document;
    ViewportWidget* m_view;
    MessagesPanel* m_messages;
    QStatusBar* m_status;
    QLabel* m_statusLabel = nullptr;
    QTimer m_debounce;
    CloneFunction m_clone;
    PoseMarkers m_poseMarkers;

    QString m_guidePath;
    QString m_guideError;
    bool m_guideLoading = false;
    std::shared_ptr<const motion::AnimatedGuide> m_guide;
    std::thread m_guideWorker;

    std::shared_ptr<const motion::MotionSet> m_motion;
    std::shared_ptr<const LoadedModel> m_motionModel;  // the model m_motion was cloned for
    motion::CloneReport m_report;
    motion::Pose m_pose;

    std::thread m_worker;
    std::shared_ptr<std::atomic<bool>> m_cancel;
    bool m_running = false;
    bool m_pending = false;  // a change came while a clone was running
    unsigned m_generation = 0;
};

}  // namespace fdp
