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

}  // namespace fdp
