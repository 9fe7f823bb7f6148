#include "suggestion_controller.h"

#include "editor_actions.h"

#include "assist/mirror.h"
#include "document/document.h"
#include "document/loaded_model.h"
#include "views/guide_view.h"

#include <QAction>
#include <QCoreApplication>
#include <QElapsedTimer>

namespace fdp {

// An engine for one (guide, target) pair, holding the models its geometry views point into.
struct SuggestionController::Engine {
    std::shared_ptr<const LoadedModel> guideModel;
    std::shared_ptr<const LoadedModel> targetModel;
    assist::GuideFace guide;
    ModelGeometry target;
    std::unique_ptr<assist::SuggestionEngine> engine;

    bool fits(const LoadedModel* g, const LoadedModel* t, const FdpFile& guidePoints) const
    {
        return guideModel.get() == g && targetModel.get() == t && guide.points.points == guidePoints.points;
    }
};

namespace {

std::shared_ptr<SuggestionController::Engine> makeEngine(std::shared_ptr<const LoadedModel> guideModel,
                                                         FdpFile guidePoints,
                                                         std::shared_ptr<const LoadedModel> targetModel)
{
    auto e = std::make_shared<SuggestionController::Engine>();
    e->guideModel = std::move(guideModel);
    e->targetModel = std::move(targetModel);
    e->guide.geometry = geometryOf(e->guideModel->scene);
    e->guide.points = std::move(guidePoints);
    e->target = geometryOf(e->targetModel->scene);
    e->engine = std::make_unique<assist::SuggestionEngine>(e->guide, e->target);
    return e;
}

}  // namespace

FdpFile acceptedPoints(const Document& document)
{
    FdpFile accepted;
    for (const FeaturePoint& p : document.points().points)
        if (!document.needsAttention(p.id()))
            accepted.points.push_back(p);
    return accepted;
}

SuggestionController::SuggestionController(Document* document, GuideView* guide, const EditorActions& actions,
                                           QWidget* window)
    : QObject(window), m_document(document), m_guide(guide), m_actions(actions), m_window(window)
{
    connect(actions.suggest, &QAction::toggled, this, &SuggestionController::request);
    connect(actions.acceptAllSuggestions, &QAction::triggered, this, &SuggestionController::acceptAll);
    connect(actions.acceptGroupSuggestions, &QAction::triggered, this, &SuggestionController::acceptGroup);
    connect(actions.mirrorPoint, &QAction::triggered, this, &SuggestionController::mirrorCurrent);
    connect(actions.mirrorSide, &QAction::triggered, this, &SuggestionController::mirrorSide);
    connect(document, &Document::pointsReset, this, &SuggestionController::request);
    connect(document, &Document::pointChanged, this, &SuggestionController::request);
    connect(document, &Document::currentPointChanged, this, &SuggestionController::offerCandidate);
    connect(document, &Document::candidateChanged, this, [this] {
        const assist::Suggestion* s = m_suggestions.find(m_document->currentPoint());
        const std::optional<VertexRef> c = m_document->candidate();
        if (!c || !s || c->surface != s->vertex.surface || c->vertex != s->vertex.vertex)
            m_candidateFromSuggestion = false;
    });
    connect(guide, &GuideView::guideLoaded, this, &SuggestionController::request);
}

SuggestionController::~SuggestionController()
{
    if (m_worker.joinable())
        m_worker.join();
}

bool SuggestionController::isOn() const { return m_actions.suggest->isChecked(); }

void SuggestionController::request()
{
    const bool ready = isOn() && m_document->model() && m_guide->isReady() && m_guide->document()->model();
    if (!ready) {
        if (!m_suggestions.points.empty()) {
            m_suggestions = {};
            emit suggestionsChanged();
        }
        return;
    }
    if (m_running) {
        m_pending = true;
        return;
    }
    startWorker();
}

void SuggestionController::startWorker()
{
    if (m_worker.joinable())
        m_worker.join();
    m_running = true;
    const unsigned generation = ++m_generation;
    std::shared_ptr<Engine> engine = m_engine;
    std::shared_ptr<const LoadedModel> guideModel = m_guide->document()->sharedModel();
    std::shared_ptr<const LoadedModel> targetModel = m_document->sharedModel();
    FdpFile guidePoints = m_guide->document()->points();
    if (engine && !engine->fits(guideModel.get(), targetModel.get(), guidePoints))
        engine.reset();
    FdpFile accepted = acceptedPoints(*m_document);
    if (m_sourceTarget != targetModel) {
        m_source = {};
        m_sourceTarget.reset();
    }
    m_worker = std::thread([this, engine, guideModel, targetModel, guidePoints = std::move(guidePoints),
                            accepted = std::move(accepted), source = m_source, generation]() mutable {
        if (!engine)
            engine = makeEngine(guideModel, std::move(guidePoints), targetModel);
        assist::Suggestions result = source ? source(*engine->engine, accepted) : engine->engine->suggest(accepted);
        QMetaObject::invokeMethod(
            this,
            [this, engine, result = std::move(result), generation]() mutable {
                onResult(std::move(engine), std::move(result), generation);
            },
            Qt::QueuedConnection);
    });
}

void SuggestionController::onResult(std::shared_ptr<Engine> engine, assist::Suggestions suggestions,
                                    unsigned generation)
{
    m_running = false;
    m_engine = std::move(engine);
    if (generation == m_generation && !m_pending && isOn() && m_document->sharedModel() == m_engine->targetModel) {
        m_suggestions = std::move(suggestions);
        offerCandidate();
        emit suggestionsChanged();
    }
    if (m_pending) {
        m_pending = false;
        request();
    }
}

void SuggestionController::setSource(std::shared_ptr<const LoadedModel> target, Source source)
{
    m_source = std::move(source);
    m_sourceTarget = std::move(target);
    if (isOn())
        request();
    else
        m_actions.suggest->setChecked(true);
}

bool SuggestionController::hasSource() const
{
    return m_source && m_sourceTarget && m_sourceTarget == m_document->sharedModel();
}

QString SuggestionController::describeCandidate() const
{
    const assist::Suggestion* s = isOn() ? m_suggestions.find(m_document->currentPoint()) : nullptr;
    const std::optional<VertexRef> c = m_document->candidate();
    if (!s || !c || c->surface != s->vertex.surface || c->vertex != s->vertex.vertex)
        return {};
    QString text = tr("confidence %1").arg(double(s->confidence), 0, 'f', 2);
    if (s->lowConfidence)
        text += tr(", low: check it");
    if (!s->reason.empty())
        text += QStringLiteral("; ") + QString::fromStdString(s->reason);
    return text;
}

void SuggestionController::waitForIdle()
{
    QElapsedTimer clock;
    clock.start();
    while ((m_running || m_pending) && clock.elapsed() < 30000)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
}

void SuggestionController::offerCandidate()
{
    if (!isOn())
        return;
    const FeaturePointId current = m_document->currentPoint();
    if (m_document->point(current) && !m_document->needsAttention(current))
        return;
    if (m_document->candidate() && !m_candidateFromSuggestion)
        return;  // the artist picked one: theirs wins
    const assist::Suggestion* s = m_suggestions.find(current);
    if (!s)
        return;
    m_document->setCandidate(s->vertex);
    m_candidateFromSuggestion = true;
}

std::vector<render::Marker> SuggestionController::markers() const
{
    std::vector<render::Marker> markers;
    if (!isOn())
        return markers;
    for (const assist::Suggestion& s : m_suggestions.points) {
        if (s.id == m_document->currentPoint() || (m_document->point(s.id) && !m_document->needsAttention(s.id)))
            continue;
        // A low-confidence suggestion is flagged the way every "check this" is.
        markers.push_back({s.position, s.lowConfidence ? render::MarkerKind::Attention : render::MarkerKind::Ghost,
                           formatFeaturePointId(s.id)});
    }
    return markers;
}

void SuggestionController::accept(const std::vector<const assist::Suggestion*>& chosen, const QString& text)
{
    if (chosen.empty())
        return;
    const assist::Suggestion* firstDoubtful = nullptr;
    std::vector<PointDefinition> batch;
    for (const assist::Suggestion* s : chosen) {
        batch.push_back({s->id, s->vertex});
        if (s->lowConfidence && !firstDoubtful)
            firstDoubtful = s;
    }
    m_document->definePoints(batch, text);
    // The artist checks the doubtful ones first.
    if (firstDoubtful)
        m_document->setCurrentPoint(firstDoubtful->id);
    else if (const std::optional<FeaturePointId> next = m_document->nextOpenPoint())
        m_document->setCurrentPoint(*next);
    std::size_t low = 0;
    for (const assist::Suggestion* s : chosen)
        low += s->lowConfidence;
    emit message(low == 0
                     ? tr("Accepted %1 suggested points.").arg(chosen.size())
                     : tr("Accepted %1 suggested points; %2 have low confidence: check them (the first is current).")
                           .arg(chosen.size())
                           .arg(low));
}

void SuggestionController::acceptAll()
{
    std::vector<const assist::Suggestion*> chosen;
    for (const assist::Suggestion& s : m_suggestions.points)
        if (!m_document->point(s.id) || m_document->needsAttention(s.id))
            chosen.push_back(&s);
    accept(chosen, tr("Accept %1 suggestions").arg(chosen.size()));
}

void SuggestionController::acceptGroup()
{
    const int group = m_document->currentPoint().group;
    std::vector<const assist::Suggestion*> chosen;
    for (const assist::Suggestion& s : m_suggestions.points)
        if (s.id.group == group && (!m_document->point(s.id) || m_document->needsAttention(s.id)))
            chosen.push_back(&s);
    accept(chosen, tr("Accept the suggestions of group %1").arg(group));
}

std::shared_ptr<SuggestionController::Engine> SuggestionController::engineFor() const
{
    const std::shared_ptr<const LoadedModel> guideModel = m_guide->document()->sharedModel();
    const std::shared_ptr<const LoadedModel> target = m_document->sharedModel();
    if (!guideModel || !target)
        return nullptr;
    if (m_engine && m_engine->fits(guideModel.get(), target.get(), m_guide->document()->points()))
        return m_engine;
    return makeEngine(guideModel, m_guide->document()->points(), target);
}

void SuggestionController::mirrorCurrent()
{
    const std::shared_ptr<Engine> engine = engineFor();
    const FeaturePointId current = m_document->currentPoint();
    const std::optional<FeaturePointId> partner = mirrorPartner(current);
    if (!engine || !partner) {
        emit message(tr("%1 has no mirror partner.").arg(QString::fromStdString(formatFeaturePointId(current))));
        return;
    }
    // Mirror the defined one of the pair onto the other; the current point when both are defined.
    FeaturePointId from = current, to = *partner;
    if (!m_document->point(current) || m_document->needsAttention(current))
        std::swap(from, to);
    const FeaturePoint* source = m_document->point(from);
    if (!source || m_document->needsAttention(from)) {
        emit message(tr("Define %1 or %2 first.")
                         .arg(QString::fromStdString(formatFeaturePointId(current)),
                              QString::fromStdString(formatFeaturePointId(*partner))));
        return;
    }
    const assist::MirrorPlane plane = assist::estimateMirrorPlane(engine->engine->target(), acceptedPoints(*m_document),
                                                                  engine->guide.points, m_suggestions.alignment);
    std::vector<VertexRef> used;
    for (const FeaturePoint& p : m_document->points().points)
        if (p.id() != to)
            used.push_back({p.surface, p.vertex});
    const std::optional<VertexRef> mirrored =
        assist::mirrorPoint(engine->engine->target(), plane, {source->surface, source->vertex}, used);
    if (!mirrored) {
        emit message(tr("No vertex to mirror %1 onto.").arg(QString::fromStdString(formatFeaturePointId(from))));
        return;
    }
    m_document->definePoint(to, *mirrored);
}

void SuggestionController::mirrorSide()
{
    const std::shared_ptr<Engine> engine = engineFor();
    const FeaturePointInfo* info = findFeaturePoint(m_document->currentPoint());
    if (!engine || !info || (info->side != FaceSide::Left && info->side != FaceSide::Right)) {
        emit message(tr("Make a point of the side to mirror current (a left or a right point)."));
        return;
    }
    const assist::MirrorPlane plane = assist::estimateMirrorPlane(engine->engine->target(), acceptedPoints(*m_document),
                                                                  engine->guide.points, m_suggestions.alignment);
    const std::vector<FeaturePoint> mirrored =
        assist::mirrorSide(engine->engine->target(), plane, acceptedPoints(*m_document), info->side);
    if (mirrored.empty()) {
        emit message(tr("Every point of this side already has its partner."));
        return;
    }
    std::vector<PointDefinition> batch;
    for (const FeaturePoint& p : mirrored)
        batch.push_back({p.id(), {p.surface, p.vertex}});
    m_document->definePoints(batch, tr("Mirror %1 points to the %2 side")
                                        .arg(mirrored.size())
                                        .arg(info->side == FaceSide::Left ? tr("right") : tr("left")));
    emit message(tr("Mirrored %1 points.").arg(mirrored.size()));
}

}  // namespace fdp
