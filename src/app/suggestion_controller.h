#pragma once

#include "assist/suggest.h"
#include "render/render_settings.h"

#include <QObject>

#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

class QWidget;

namespace fdp {

class Document;
class GuideView;
struct EditorActions;
struct LoadedModel;

// The points the artist has accepted: defined and on a vertex of the model (flagged ones are not accepted). The
// suggestions and the detection start from them.
FdpFile acceptedPoints(const Document& document);

// Assisted placement in the window (issue 6): while "Suggest points" is on, every undefined point has a
// suggestion from the guide face and the points accepted so far, shown as a ghost marker; the current point's
// suggestion is its candidate, so Enter accepts it. Suggestions are recomputed on a worker thread after every
// change of the points (the engine keeps what depends only on the two models). Accept all, accept the current
// group (one undo step each), mirror the current point, mirror every point of its side. Something else than the
// guide face alone can make the suggestions (setSource: a detection), with all of that unchanged.
class SuggestionController : public QObject {
    Q_OBJECT
public:
    SuggestionController(Document* document, GuideView* guide, const EditorActions& actions, QWidget* window);
    ~SuggestionController() override;

    bool isOn() const;
    // The newest suggestions (empty while off or before the first result).
    const assist::Suggestions& suggestions() const { return m_suggestions; }
    // Ghost markers for the suggested points other than the current one (that one is the candidate).
    std::vector<render::Marker> markers() const;
    // Blocks until the worker is idle and its result applied (tests).
    void waitForIdle();

    // What makes the suggestions in place of engine.suggest(accepted): called on the worker thread with the engine
    // (the guide and the target) and the points accepted so far, after every change of the points.
    using Source = std::function<assist::Suggestions(const assist::SuggestionEngine& engine, const FdpFile& accepted)>;
    // From now on the suggestions come from `source` while the document shows `target`; turns Suggest on and asks
    // for them. Another model (opened or reloaded) returns to the guide face alone. GUI thread only.
    void setSource(std::shared_ptr<const LoadedModel> target, Source source);
    bool hasSource() const;
    // The current point's suggestion when it is the candidate: "confidence 0.42, low: check it; landmark on the
    // silhouette". Empty otherwise.
    QString describeCandidate() const;

    void acceptAll();
    void acceptGroup();
    void mirrorCurrent();
    void mirrorSide();

    // An engine for one (guide, target) pair with the models it reads (defined in the .cpp).
    struct Engine;

signals:
    void suggestionsChanged();
    void message(const QString& text);

private:
    void request();
    void startWorker();
    void onResult(std::shared_ptr<Engine> engine, assist::Suggestions suggestions, unsigned generation);
    void offerCandidate();
    void accept(const std::vector<const assist::Suggestion*>& chosen, const QString& text);
    std::shared_ptr<Engine> engineFor() const;

    Document* m_document;
    GuideView* m_guide;
    const EditorActions& m_actions;
    QWidget* m_window;

    assist::Suggestions m_suggestions;
    std::shared_ptr<Engine> m_engine;  // for the current guide and target
    bool m_candidateFromSuggestion = false;
    Source m_source;
    std::shared_ptr<const LoadedModel> m_sourceTarget;  // what m_source was made for

    std::thread m_worker;
    bool m_running = false;
    bool m_pending = false;
    unsigned m_generation = 0;
};

}  // namespace fdp
