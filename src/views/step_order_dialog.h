#pragma once

#include "fdp/feature_points.h"

#include <QDialog>

#include <optional>
#include <vector>

class QListWidget;
class QPushButton;

namespace fdp {

// Edits the artist's own step order (thesis 8.3): the order Next and Previous walk through the points. A list of
// the points, drag to reorder (several at once with Ctrl or Shift), Move up / Move down (Ctrl+Up, Ctrl+Down),
// "Reset to standard order", OK / Cancel.
class StepOrderDialog : public QDialog {
    Q_OBJECT
public:
    explicit StepOrderDialog(const std::vector<FeaturePointId>& current, QWidget* parent = nullptr);

    // Shows the dialog modally. The new order, or nullopt when the artist cancelled.
    static std::optional<std::vector<FeaturePointId>> edit(const std::vector<FeaturePointId>& current, QWidget* parent);

    // What the list holds now.
    std::vector<FeaturePointId> order() const;
    // Ids not in the catalogue and repeats are dropped; standard points missing from `order` are appended in
    // catalogue order, so the list always holds every standard point once.
    void setOrder(const std::vector<FeaturePointId>& order);
    void resetToStandardOrder();
    // Moves the selected rows up (delta -1) or down (+1) one place, keeping them selected; a block at the top
    // or bottom stays.
    void moveSelection(int delta);
    // Selects these points (for tests and for keyboard use).
    void selectPoints(const std::vector<FeaturePointId>& ids);
    QListWidget* list() const { return m_list; }

    // The normalisation setOrder applies, as a pure function.
    static std::vector<FeaturePointId> normalizedOrder(const std::vector<FeaturePointId>& order);

private:
    void updateButtons();

    QListWidget* m_list;
    QPushButton* m_up;
    QPushButton* m_down;
    QPushButton* m_reset;
};

}  // namespace fdp
