#include "motion_controller.h"

#include "document/document.h"
#include "document/loaded_model.h"
#include "fdp/model_geometry.h"
#include "motion/fap_table.h"
#include "motion/fap_units.h"
#include "motion/motion_file.h"
#include "views/messages_panel.h"
#include "views/viewport_widget.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QLabel>
#include <QStatusBar>

#include <chrono>

namespace fdp {

namespace {

// Fewer points than this and no FAP unit can be measured, nor the morph fitted: nothing worth cloning.
constexpr std::size_t kMinimumPoints = 4;

}  // namespace

MotionController::MotionController(Document* document, ViewportWidget* view, MessagesPanel* messages,
                                   QStatusBar* status, QObject* parent)
    : QObject(parent), m_document(document), m_view(view), m_messages(messages), m_status(status),
      m_clone([](const motion::CloneInput& input, const std::atomic<bool>* cancel) {
          return motion::cloneMotion(input, {}, cancel);
      })
{
    if (status) {
        m_statusLabel = new QLabel(status);
        m_statusLabel->setObjectName("motionStatus");
        m_statusLabel->hide();
        status->addPermanentWidget(m_statusLabel);
    }
    m_debounce.setSingleShot(true);
    m_debounce.setInterval(300);
    connect(&m_debounce, &QTimer::timeout, this, &MotionController::startClone);
    connect(document, &Document::sceneReplaced, this, [this] {
        if (m_motion) {
            m_motion.reset();
            m_motionModel.reset();
            emit motionChanged();
        }
        request();
    });
    for (auto signal : {&Document::pointsReset, &Document::lipListsChanged})
        connect(document, signal, this, &MotionController::request);
    connect(document, &Document::pointChanged, this, &MotionController::request);
}

MotionController::~MotionController()
{
    if (m_cancel)
        m_cancel->store(true);
    joinWorker();
    if (m_guideWorker.joinable())
        m_guideWorker.join();
}

void MotionController::joinWorker()
{
    if (m_worker.joinable())
        m_worker.join();
}

void MotionController::setGuideFace(const QString& path)
{
    if (path == m_guidePath && (m_guide || m_guideLoading))
        return;
    m_guidePath = path;
    const std::string model = path.toStdString();
    if (motion::motionFileBeside(model).empty()) {
        // Not worth reading the model to find out: say so at once. A guide still being read is superseded: its
        // answer is dropped when it comes (the path no longer matches), so nothing is loading any more.
        m_guideLoading = false;
        const QString base = QFileInfo(path).fileName().section('.', 0, 0);
        setGuide(nullptr, tr("the guide face %1 has no motion file (%2.morphs.json.gz beside it)")
                              .arg(QFileInfo(path).fileName(), base));
        return;
    }
    m_guideLoading = true;
    if (m_guideWorker.joinable())
        m_guideWorker.join();
    m_guideWorker = std::thread([this, model, path] {
        auto loaded = std::make_shared<motion::AnimatedGuideResult>(motion::loadAnimatedGuide(model));
        QMetaObject::invokeMethod(
            this,
            [this, loaded, path] {
                if (path != m_guidePath)
                    return;  // another guide was chosen meanwhile; its own load answers
                m_guideLoading = false;
                if (loaded->guide)
                    setGuide(std::make_shared<const motion::AnimatedGuide>(std::move(*loaded->guide)));
                else
                    setGuide(nullptr, QString::fromStdString(loaded->error));
            },
            Qt::QueuedConnection);
    });
}

void MotionController::setGuide(std::shared_ptr<const motion::AnimatedGuide> guide, const QString& error)
{
    // The guide given supersedes any guide still being read: that read's answer no longer matches the path and is
    // dropped when it comes.
    if (guide)
        m_guidePath = QString::fromStdString(guide->path);
    m_guideLoading = false;
    m_guide = std::move(guide);
    m_guideError = m_guide ? QString() : error;
    if (!m_guide && !error.isEmpty() && m_messages)
        m_messages->addMessage(tr("Motion: %1").arg(error), MessagesPanel::Kind::Note);
    if (m_motion) {
        m_motion.reset();
        emit motionChanged();
    }
    request();
}

void MotionController::setCloneFunction(CloneFunction clone)
{
    m_clone = std::move(clone);
    request();
}

QString MotionController::unavailableReason() const
{
    if (motion())
        return {};
    if (!m_document->model())
        return tr("No model is open.");
    if (m_guideLoading)
        return tr("Reading the guide face's motion...");
    if (!m_guide)
        return m_guideError.isEmpty() ? tr("No guide face with motion is set.") : m_guideError;
    const std::size_t defined = m_document->points().points.size();
    if (defined < kMinimumPoints)
        return tr("Define at least %1 feature points to clone the guide's motion (%2 so far).")
            .arg(kMinimumPoints)
            .arg(defined);
    if (isCloning())
        return tr("Cloning the guide's motion...");
    if (!m_report.warnings.empty())
        return tr("No motion: %1").arg(QString::fromStdString(m_report.warnings.front()));
    return tr("The guide's motion could not be cloned onto this face.");
}

void MotionController::request()
{
    const bool ready = m_document->model() && m_guide && m_document->points().points.size() >= kMinimumPoints;
    if (!ready) {
        m_debounce.stop();
        if (m_cancel)
            m_cancel->store(true);
        if (m_motion) {
            m_motion.reset();
            m_motionModel.reset();
            showPose();
        }
        emit motionChanged();
        return;
    }
    if (m_running) {
        // The points moved on: what is being cloned is already out of date.
        m_pending = true;
        if (m_cancel)
            m_cancel->store(true);
    }
    m_debounce.start();
    emit motionChanged();
}

void MotionController::startClone()
{
    if (m_running) {
        m_pending = true;
        return;
    }
    const std::shared_ptr<const LoadedModel> target = m_document->sharedModel();
    if (!target || !m_guide)
        return;
    joinWorker();
    m_running = true;
    m_pending = false;
    m_cancel = std::make_shared<std::atomic<bool>>(false);
    setStatus(tr("Cloning the motion..."));
    const unsigned generation = ++m_generation;
    // The guide itself open: cloning a face onto itself gives back its own motion (what tests/motion checks of
    // cloneMotion), so it is taken as it is.
    const QString guideFile = QFileInfo(QString::fromStdString(m_guide->path)).canonicalFilePath();
    const bool itself =
        !guideFile.isEmpty() && guideFile == QFileInfo(QString::fromStdString(target->path)).canonicalFilePath();
    m_worker = std::thread([this, target, guide = m_guide, points = m_document->points(), clone = m_clone,
                            cancel = m_cancel, generation, itself] {
        const ModelGeometry source = geometryOf(guide->scene);
        const ModelGeometry model = geometryOf(target->scene);
        auto result = std::make_shared<motion::CloneResult>();
        if (itself && motion::motionMismatch(guide->motion, model).empty()) {
            result->motion = guide->motion;
        } else {
            const motion::CloneInput input{&source, &guide->points, &guide->motion, &model, &points};
            *result = clone(input, cancel.get());
        }
        QMetaObject::invokeMethod(
            this, [this, generation, result] { onCloned(generation, result); }, Qt::QueuedConnection);
    });
    m_motionModel = target;
}

void MotionController::onCloned(unsigned generation, std::shared_ptr<motion::CloneResult> result)
{
    m_running = false;
    if (generation != m_generation)
        return;
    const bool current = !m_pending && !result->report.cancelled && m_document->sharedModel() == m_motionModel;
    if (m_pending) {
        m_pending = false;
        if (!m_debounce.isActive())
            m_debounce.start();
    }
    if (!current) {
        setStatus({});
        return;
    }
    if (m_messages && result->report.warnings != m_report.warnings)
        for (const std::string& warning : result->report.warnings)
            m_messages->addMessage(tr("Motion: %1").arg(QString::fromStdString(warning)), MessagesPanel::Kind::Warning);
    m_report = std::move(result->report);
    m_motion = std::make_shared<const motion::MotionSet>(std::move(result->motion));
    setStatus({});
    showPose();
    emit motionChanged();
}

void MotionController::setStatus(const QString& text)
{
    // A permanent label rather than the status bar's message, which the picker and the point commands use.
    if (!m_statusLabel)
        return;
    m_statusLabel->setText(text);
    m_statusLabel->setVisible(!text.isEmpty());
}

QString MotionController::statusText() const { return m_statusLabel ? m_statusLabel->text() : QString(); }

void MotionController::waitForIdle()
{
    QElapsedTimer clock;
    clock.start();
    while ((m_running || m_guideLoading || m_debounce.isActive() || m_pending) && clock.elapsed() < 60000) {
        if (m_debounce.isActive() && !m_running) {
            m_debounce.stop();
            startClone();
        }
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    QCoreApplication::processEvents();
}

void MotionController::setPose(const motion::Pose& pose)
{
    m_pose = pose;
    showPose();
    emit poseChanged();
}

void MotionController::setFap(int fap, float value)
{
    if (fap < motion::kFirstLowLevelFap || fap > motion::kLastFap || m_pose[fap] == value)
        return;
    m_pose[fap] = value;
    showPose();
    emit poseChanged();
}

void MotionController::setPoseMarkers(PoseMarkers markers)
{
    m_poseMarkers = std::move(markers);
    showPose();
}

std::vector<std::vector<glm::vec3>> MotionController::posedPositions(const motion::Pose& pose) const
{
    std::vector<std::vector<glm::vec3>> positions;
    const vrml::Scene* scene = m_document->scene();
    if (!scene || !motion())
        return positions;
    std::vector<std::span<const glm::vec3>> neutral;
    neutral.reserve(scene->surfaces.size());
    for (const vrml::Surface& s : scene->surfaces)
        neutral.emplace_back(s.positions);
    motion::applyPose(*m_motion, pose, neutral, positions);
    return positions;
}

void MotionController::showPose()
{
    if (!motion() || m_pose.neutral()) {
        m_view->setPosedPositions({});
        return;
    }
    std::vector<std::vector<glm::vec3>> posed = posedPositions(m_pose);
    std::vector<render::Marker> markers = m_poseMarkers ? m_poseMarkers(posed) : std::vector<render::Marker>{};
    m_view->setPosedPositions(std::move(posed), std::move(markers));
}

motion::MotionCheckResult MotionController::checkMotion() const
{
    const vrml::Scene* scene = m_document->scene();
    if (!scene || !motion())
        return {};
    return motion::checkMotion(geometryOf(*scene), m_document->points(), *m_motion);
}

}  // namespace fdp
