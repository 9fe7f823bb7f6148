#include "detection_controller.h"

#include "suggestion_controller.h"

#include "assist/suggest.h"
#include "detect/face_search.h"
#include "detect/landmark_model.h"
#include "detect/placement.h"
#include "document/document.h"
#include "document/loaded_model.h"
#include "fdp/model_geometry.h"
#include "views/guide_view.h"
#include "views/messages_panel.h"

#include <QAction>
#include <QDialog>
#include <QLabel>
#include <QProgressBar>
#include <QStatusBar>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cstring>
#include <optional>

namespace fdp {

struct DetectionController::Run {
    std::shared_ptr<const LoadedModel> target;
    std::shared_ptr<const LoadedModel> guideModel;
    FdpFile guidePoints;
    FdpFile given;
    std::string predictor;
    std::shared_ptr<const detect::LandmarkModel> landmarks;  // the kept one, or null to read it
    std::shared_ptr<std::atomic<bool>> cancel;
};

struct DetectionController::Outcome {
    std::shared_ptr<const LoadedModel> target;
    std::shared_ptr<const detect::LandmarkModel> landmarks;
    std::string predictor;
    std::string error;
    bool cancelled = false;
    std::shared_ptr<const detect::FaceSearch> search;  // null when the predictor could not be read
    std::optional<detect::Placement> placement;        // when a face was found
};

namespace {

constexpr int kStatusTime = 15000;  // ms: a summary that names points takes a while to read
constexpr int kPictureRole = Qt::UserRole + 17;

// The placement as suggestions for what the artist has not given: the SuggestionController shows and accepts
// them as it does the guide face's.
assist::Suggestions toSuggestions(const detect::Placement& placement)
{
    assist::Suggestions out = placement.suggestions;
    out.points.clear();
    for (const detect::PlacedPoint& p : placement.points) {
        if (p.source == detect::PointSource::Given)
            continue;
        assist::Suggestion s;
        s.id = p.point.id();
        s.vertex = {p.point.surface, p.point.vertex};
        s.position = {p.point.position.x, p.point.position.y, p.point.position.z};
        s.predicted = s.position;
        s.confidence = p.confidence;
        s.lowConfidence = p.lowConfidence;
        s.reason = p.reason;
        out.points.push_back(std::move(s));
    }
    return out;
}

// On the worker thread: the predictor (once), the search on the model's renders, the placement.
DetectionController::Outcome detectFace(const DetectionController::Run& run,
                                        const std::function<bool(float, const std::string&)>& progress)
{
    DetectionController::Outcome out;
    out.target = run.target;
    out.predictor = run.predictor;
    out.landmarks = run.landmarks;
    if (!out.landmarks) {
        if (!progress(0.0f, "Reading the landmark predictor (once)")) {
            out.cancelled = true;
            return out;
        }
        out.landmarks = detect::LandmarkModel::load(run.predictor, &out.error);
        if (!out.landmarks)
            return out;
    }
    detect::SearchOptions options;
    options.tilt = detect::frameTilt(run.guidePoints);
    options.progress = progress;
    auto search = std::make_shared<detect::FaceSearch>(
        detect::searchFace(run.target->scene, run.target->textures, *out.landmarks, options, &out.error));
    out.cancelled = search->cancelled || run.cancel->load();
    out.search = search;
    if (!search->found || out.cancelled)
        return out;
    const assist::GuideFace guide{geometryOf(run.guideModel->scene), run.guidePoints};
    const assist::SuggestionEngine engine(guide, geometryOf(run.target->scene));
    out.placement = detect::placePoints(engine, *search, run.given);
    return out;
}

QString pointList(const std::vector<detect::AbsentPoint>& absent)
{
    QStringList items;
    for (const detect::AbsentPoint& a : absent)
        items << QStringLiteral("%1 (%2)").arg(QString::fromStdString(formatFeaturePointId(a.id)),
                                               QString::fromStdString(a.reason));
    return items.join(QStringLiteral(", "));
}

// The points the placement leaves undefined: those it says the model lacks, and any standard point it did not
// place and the artist has not given.
std::vector<detect::AbsentPoint> undefinedPoints(const detect::Placement& placement)
{
    std::vector<detect::AbsentPoint> out = placement.absent;
    for (const FeaturePointInfo& info : standardFeaturePoints()) {
        const bool listed = std::any_of(out.begin(), out.end(), [&](const auto& a) { return a.id == info.id; });
        if (!placement.find(info.id) && !listed)
            out.push_back({info.id, "not placed"});
    }
    return out;
}

}  // namespace

DetectionController::DetectionController(Document* document, GuideView* guide, SuggestionController* suggestions,
                                         MessagesPanel* messages, QStatusBar* status, QAction* action, QWidget* window)
    : QObject(window), m_document(document), m_guide(guide), m_suggestions(suggestions), m_messages(messages),
      m_status(status), m_action(action), m_window(window), m_progress(new QProgressBar(window)),
      m_cancelButton(new QToolButton(window))
{
    m_progress->setObjectName("detectionProgress");
    m_progress->setRange(0, 1000);
    m_progress->setMaximumWidth(220);
    m_progress->setTextVisible(false);
    m_progress->hide();
    m_cancelButton->setObjectName("detectionCancel");
    m_cancelButton->setText(tr("Cancel"));
    m_cancelButton->setToolTip(tr("Stop detecting the points; they stay as they are"));
    m_cancelButton->hide();
    m_status->addPermanentWidget(m_progress);
    m_status->addPermanentWidget(m_cancelButton);
    connect(m_cancelButton, &QToolButton::clicked, this, &DetectionController::cancel);
    connect(m_action, &QAction::triggered, this, &DetectionController::toggle);
    connect(m_document, &Document::sceneReplaced, this, &DetectionController::cancel);
    connect(m_messages, &QListWidget::itemActivated, this, [this](QListWidgetItem* item) {
        if (item->data(kPictureRole).toBool())
            showPicture();
    });
}

DetectionController::~DetectionController()
{
    if (m_cancel)
        m_cancel->store(true);
    if (m_worker.joinable())
        m_worker.join();
}

void DetectionController::toggle()
{
    if (m_running)
        cancel();
    else
        start();
}

void DetectionController::cancel()
{
    if (!m_running)
        return;
    m_cancel->store(true);
    ++m_generation;  // whatever the worker still sends is dropped
    endRun();
    m_status->showMessage(tr("Detection cancelled; the points are as they were."), kStatusTime);
    emit finished(false);
}

void DetectionController::start()
{
    const std::shared_ptr<const LoadedModel> target = m_document->sharedModel();
    if (!target) {
        m_status->showMessage(tr("Open a model first."), kStatusTime);
        return;
    }
    if (!m_guide->isReady() || !m_guide->document()->sharedModel()) {
        m_status->showMessage(tr("Detect points needs the guide face, which is not loaded yet."), kStatusTime);
        return;
    }
    std::string error;
    const std::string predictor = detect::findPredictor(m_predictorPath.toStdString(), &error);
    if (predictor.empty()) {
        reportProblem(tr("Detect points: no landmark predictor (install libdlib-data, or set Edit > Preferences > "
                         "Landmark predictor)."),
                      tr("Detect points: %1. Install Debian's package libdlib-data, or name the file in Edit > "
                         "Preferences > Landmark predictor.")
                          .arg(QString::fromStdString(error)));
        emit finished(false);
        return;
    }
    if (m_worker.joinable())
        m_worker.join();  // a cancelled run: it stops at its next step
    Run run{target,
            m_guide->document()->sharedModel(),
            m_guide->document()->points(),
            acceptedPoints(*m_document),
            predictor,
            predictor == m_landmarksPath ? m_landmarks : nullptr,
            std::make_shared<std::atomic<bool>>(false)};
    m_cancel = run.cancel;
    m_running = true;
    const unsigned generation = ++m_generation;
    m_progress->setValue(0);
    m_progress->show();
    m_cancelButton->show();
    m_status->showMessage(tr("Detecting the face..."));
    m_worker = std::thread([this, run = std::move(run), generation] {
        const auto progress = [this, &run, generation](float fraction, const std::string& step) {
            QMetaObject::invokeMethod(
                this,
                [this, generation, fraction, step = QString::fromStdString(step)] {
                    onProgress(generation, fraction, step);
                },
                Qt::QueuedConnection);
            return !run.cancel->load();
        };
        auto outcome = std::make_shared<Outcome>(detectFace(run, progress));
        QMetaObject::invokeMethod(
            this, [this, generation, outcome] { onOutcome(generation, outcome); }, Qt::QueuedConnection);
    });
}

void DetectionController::onProgress(unsigned generation, float fraction, const QString& step)
{
    if (generation != m_generation || !m_running)
        return;
    m_progress->setValue(int(fraction * 1000.0f));
    m_status->showMessage(tr("Detecting the face: %1...").arg(step.toLower()));
}

void DetectionController::onOutcome(unsigned generation, std::shared_ptr<Outcome> outcome)
{
    // The predictor is kept even from a run whose result is dropped: reading it is the slow part of a first run.
    if (outcome->landmarks) {
        m_landmarks = outcome->landmarks;
        m_landmarksPath = outcome->predictor;
    }
    if (generation != m_generation || !m_running)
        return;
    endRun();
    if (outcome->cancelled || outcome->target != m_document->sharedModel()) {
        m_status->showMessage(tr("Detection cancelled; the points are as they were."), kStatusTime);
        emit finished(false);
        return;
    }
    const QString error = QString::fromStdString(outcome->error);
    if (!outcome->landmarks) {
        reportProblem(tr("Detect points: the landmark predictor cannot be read (see Messages)."),
                      tr("Detect points: %1. Install Debian's package libdlib-data, or name a 68-point dlib shape "
                         "predictor in Edit > Preferences > Landmark predictor.")
                          .arg(error));
    } else if (!outcome->placement) {
        reportProblem(tr("No face found on the model: place three points (3.5, 3.6 and 2.1, say) and use Suggest "
                         "(G)."),
                      tr("Detect points found no face (tried %1)%2. The points are unchanged: place three points "
                         "(3.5, 3.6 and 2.1, say) and use Suggest (G).")
                          .arg(QString::fromStdString(outcome->search->tried),
                               error.isEmpty() ? QString() : QStringLiteral(": ") + error));
    } else {
        reportFound(*outcome);
        const detect::FaceSearch& s = *outcome->search;
        emit faceFound({s.front.x, s.front.y, s.front.z}, {s.up.x, s.up.y, s.up.z});
    }
    emit finished(bool(outcome->placement));
}

void DetectionController::reportFound(const Outcome& outcome)
{
    const detect::FaceSearch& search = *outcome.search;
    const detect::Placement& placement = *outcome.placement;
    m_picture = QImage(search.imageSize, search.imageSize, QImage::Format_RGBA8888);
    const std::vector<std::uint8_t> drawn = detect::drawLandmarks(search);
    for (int row = 0; row < search.imageSize && drawn.size() >= std::size_t(4 * search.imageSize * search.imageSize);
         ++row)
        std::memcpy(m_picture.scanLine(row), drawn.data() + std::size_t(row) * 4 * search.imageSize,
                    std::size_t(4 * search.imageSize));

    // The face and a margin around it: the close-up frames the head, which leaves the landmarks small.
    const detect::FaceLandmarks& box = search.face;
    const float side = 1.6f * std::max(box.right - box.left, box.bottom - box.top);
    const QPointF centre(0.5 * (box.left + box.right), 0.5 * (box.top + box.bottom));
    m_pictureFace =
        QRectF(centre.x() - 0.5 * side, centre.y() - 0.5 * side, side, side).toAlignedRect() & m_picture.rect();

    std::size_t landmarks = 0, guide = 0, geometry = 0, low = 0;
    for (const detect::PlacedPoint& p : placement.points) {
        landmarks += p.source == detect::PointSource::Landmark;
        guide += p.source == detect::PointSource::Guide;
        geometry += p.source == detect::PointSource::Geometry;
        low += p.source != detect::PointSource::Given && p.lowConfidence;
    }
    const std::size_t given = placement.points.size() - landmarks - guide - geometry;
    const std::vector<detect::AbsentPoint> undefined = undefinedPoints(placement);
    QString summary = tr("Detected the face (score %1, %2 views): %3 points from landmarks, %4 from the guide face")
                          .arg(search.face.score, 0, 'f', 2)
                          .arg(search.viewsDrawn)
                          .arg(landmarks)
                          .arg(guide);
    if (geometry > 0)
        summary += tr(", %1 from the model's own geometry").arg(geometry);
    if (given > 0)
        summary += tr(", %1 of yours kept").arg(given);
    summary += tr(", %1 of low confidence").arg(low);
    summary += undefined.empty() ? QStringLiteral(".")
                                 : tr("; %1 undefined: %2.").arg(undefined.size()).arg(pointList(undefined));
    m_messages->addMessage(summary + tr(" Double-click to see what was detected."), MessagesPanel::Kind::Note);
    QListWidgetItem* line = m_messages->item(m_messages->count() - 1);
    line->setData(kPictureRole, true);
    line->setToolTip(tr("Double-click (or Enter) to see the picture the landmarks were found on"));
    m_status->showMessage(tr("Detected %1 points (%2 of low confidence): the ghosts are proposals; Ctrl+Shift+Enter "
                             "accepts all, Shift+Enter the group, Enter the current one.")
                              .arg(landmarks + guide)
                              .arg(low),
                          kStatusTime);
    emit showMessages();

    const std::shared_ptr<const detect::FaceSearch> kept = outcome.search;
    m_suggestions->setSource(outcome.target, [kept](const assist::SuggestionEngine& engine, const FdpFile& accepted) {
        return toSuggestions(detect::placePoints(engine, *kept, accepted));
    });
}

void DetectionController::reportProblem(const QString& status, const QString& message)
{
    m_messages->addMessage(message, MessagesPanel::Kind::Warning);
    m_status->showMessage(status, kStatusTime);
    emit showMessages();
}

void DetectionController::endRun()
{
    m_running = false;
    m_progress->hide();
    m_cancelButton->hide();
}

void DetectionController::showPicture()
{
    if (m_picture.isNull())
        return;
    auto* dialog = new QDialog(m_window);
    dialog->setObjectName("detectionPicture");
    dialog->setWindowTitle(tr("What was detected"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    auto* picture = new QLabel(dialog);
    picture->setPixmap(QPixmap::fromImage(
        m_picture.copy(m_pictureFace).scaled(600, 600, Qt::KeepAspectRatio, Qt::SmoothTransformation)));
    auto* legend = new QLabel(tr("The close-up the landmarks were found on. Green: a landmark that is the point; "
                                 "yellow: near it; orange: on the silhouette (where it lands on the mesh depends on "
                                 "the view); white: the other landmarks."),
                              dialog);
    legend->setWordWrap(true);
    auto* layout = new QVBoxLayout(dialog);
    layout->addWidget(picture);
    layout->addWidget(legend);
    dialog->show();
}

}  // namespace fdp
