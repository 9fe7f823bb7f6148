#pragma once

#include "fdp/fdp_file.h"

#include <QUndoCommand>

#include <optional>
#include <vector>

namespace fdp {

class Document;

// One point's value before and after an edit (nullopt: undefined).
struct PointChange {
    FeaturePointId id;
    std::optional<FeaturePoint> before;
    std::optional<FeaturePoint> after;
};

// Defines, redefines or clears a batch of points as one step (accept all suggestions, mirror a side). Redo
// applies the changes in order, undo takes them back in reverse; each change makes its point current, so the
// artist sees what came back (the last point touched after a redo, the first after an undo).
class SetPointsCommand : public QUndoCommand {
public:
    SetPointsCommand(Document* document, std::vector<PointChange> changes, const QString& text);

    void undo() override;
    void redo() override;

private:
    void apply(FeaturePointId id, const std::optional<FeaturePoint>& value);

    Document* m_document;
    std::vector<PointChange> m_changes;
};

// One point defined, redefined or cleared, named after what it did: "Define 8.3 on 0.5", "Move 2.1 to 1.2",
// "Clear 2.1".
class SetPointCommand : public SetPointsCommand {
public:
    SetPointCommand(Document* document, const PointChange& change);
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
