#pragma once

#include "loaded_model.h"

#include <QObject>
#include <QString>

#include <memory>
#include <vector>

namespace fdp {

// The one place where the model being edited lives: the loaded scene with its textures, and which surfaces
// are shown. Views ask it and listen to it; they never keep their own copy of the model. (The feature
// points, lip sets and the undo stack join it with the feature point work.)
class Document : public QObject {
    Q_OBJECT
public:
    explicit Document(QObject* parent = nullptr);

    // Replaces the model (null: no model). Emits sceneReplaced.
    void setModel(std::shared_ptr<const LoadedModel> model);
    const LoadedModel* model() const { return m_model.get(); }
    std::shared_ptr<const LoadedModel> sharedModel() const { return m_model; }
    const vrml::Scene* scene() const { return m_model ? &m_model->scene : nullptr; }
    QString path() const;
    int surfaceCount() const;

    // Which surfaces are drawn and pickable. Isolating one shows only it (the tongue behind the lips);
    // isolating -1 returns to the hidden set. Not an edit: not undoable, not saved.
    int isolatedSurface() const { return m_isolated; }
    void setIsolatedSurface(int surface);
    bool isSurfaceHidden(int surface) const;
    void setSurfaceHidden(int surface, bool hidden);
    void showAllSurfaces();
    const std::vector<bool>& hiddenSurfaces() const { return m_hidden; }
    // Whether the surface is drawn with the current isolation and hidden set.
    bool isSurfaceVisible(int surface) const;

signals:
    void sceneReplaced();
    void visibilityChanged();

private:
    std::shared_ptr<const LoadedModel> m_model;
    std::vector<bool> m_hidden;
    int m_isolated = -1;
};

}  // namespace fdp
