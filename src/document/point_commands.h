#pragma once

#include "fdp/fdp_file.h"

#include <QUndoCommand>

#include <optional>

namespace fdp {

class Document;

// Defines, redefines or clears one feature point: the value before and after (nullopt: undefined). Undo and
// redo are the same swap, and both make the point current, so the artist sees what came back.
class SetPointCommand : public QUndoCommand {
public:
    SetPointCommand(Document* document, FeaturePointId id, std::optional<FeaturePoint> before,
                    std::optional<FeaturePoint> after);

    void undo() override;
    void redo() override;

private:
    void apply(const std::optional<FeaturePoint>& value);

    Document* m_document;
    FeaturePointId m_id;
    std::optional<FeaturePoint> m_before;
    std::optional<FeaturePoint> m_after;
};

// Replaces the whole point set, points and lip lists, at once: the re-match after a live reload, so one undo
// gives back the points as they were before it.
class ReplacePointsCommand : public QUndoCommand {
public:
    ReplacePointsCommand(Document* document, FdpFile before, FdpFile after, const QString& text);

    void undo() override;
    void redo() override;

private:
    Document* m_document;
    FdpFile m_before;
    FdpFile m_after;
};

}  // namespace fdp
