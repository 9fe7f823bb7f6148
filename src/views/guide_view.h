#pragma once

#include "fdp/feature_points.h"
#include "guide_camera.h"

#include <QWidget>

#include <memory>
#include <optional>

class QLabel;
class QStackedWidget;
class QVariantAnimation;

namespace fdp {

class Document;
class ModelLoader;
class ViewportWidget;
struct LoadedModel;

// The guide (thesis 5.1): a known face with a valid .fdp beside it, showing where the point being placed lies.
// It has its own Document and a ViewportWidget that never picks; the artist can still orbit, pan and zoom it.
// showPoint highlights the point and turns the camera to it (guide_camera.h decides how), with a short
// animation. A caption names the guide and the point: "Guide: standard — 8.3 Left corner of outer lip contour".
class GuideView : public QWidget {
    Q_OBJECT
public:
    explicit GuideView(QWidget* parent = nullptr);
    ~GuideView() override;

    // Loads the face in the background and then reads the .fdp beside it (Document::defaultPointsPath). Emits
    // guideLoaded, or guideFailed with a message that the view also shows in place of the face: the model
    // cannot be read, the .fdp is missing or unreadable, or it defines no point on the model. A load still
    // running is cancelled.
    void setGuideFace(const QString& wrlPath);
    QString guidePath() const { return m_path; }
    // While held, setGuideFace only remembers the face and says it is loading; release starts the load. The main
    // window holds its guide until its own view has shown the model: on a software rasterizer the guide's load,
    // context and first frames would otherwise come first and delay it.
    void holdLoading();
    void releaseLoading();
    // "standard" for standard.wrl.gz.
    QString guideName() const;
    bool isReady() const { return m_ready; }
    bool isLoading() const;

    // Highlights `id` and turns the camera to it; remembered, and shown once a guide is loaded. A point the guide's
    // .fdp lacks is named in the caption as missing and the whole face is shown.
    void showPoint(FeaturePointId id);
    std::optional<FeaturePointId> shownPoint() const { return m_point; }
    // The shot of the last showPoint; nullopt when the point is not on the guide (or no guide is loaded).
    const std::optional<GuideShot>& currentShot() const { return m_shot; }

    // Camera transition length; 0 jumps. 250 ms by default.
    void setAnimationDuration(int milliseconds);
    // Ends a running transition at its end pose.
    void finishAnimation();
    bool isAnimating() const;

    ViewportWidget* viewport() const { return m_view; }
    Document* document() const { return m_document; }
    QString caption() const;
    // What the view shows instead of the face, empty while the face is shown.
    QString message() const;

signals:
    void guideLoaded();
    void guideFailed(const QString& message);

private:
    void onLoaded(std::shared_ptr<LoadedModel> model);
    void fail(const QString& message);
    void showMessage(const QString& message);
    void updateCaption();
    void updateMarkers();
    void aimCamera();

    Document* m_document;
    ModelLoader* m_loader;
    ViewportWidget* m_view;
    QLabel* m_caption;
    QLabel* m_message;
    QStackedWidget* m_stack;
    QVariantAnimation* m_animation;
    QString m_path;
    bool m_ready = false;
    bool m_held = false;
    bool m_loadWaiting = false;  // setGuideFace came while held
    bool m_aimed = false;        // the camera was aimed at a point once (the first shot jumps)
    std::optional<FeaturePointId> m_point;
    std::optional<GuideShot> m_shot;
    CameraPose m_from;
    CameraPose m_to;
};

}  // namespace fdp
