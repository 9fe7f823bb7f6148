#pragma once

#include <QColor>
#include <QWidget>

class QAction;
class QLabel;

namespace fdp {

class LipSession;

// Lip mode's controls for a dock: how many region vertices are on each lip, how many are doubtful and still
// undecided, what is selected, the assign and framing buttons (the caller's actions), and how to select.
class LipPanel : public QWidget {
    Q_OBJECT
public:
    explicit LipPanel(LipSession* session, QWidget* parent = nullptr);

    // Buttons for these actions, in this order: assign upper, assign lower, select undecided, clear selection,
    // frame the mouth, isolate the lip surface, leave lip mode.
    void setActions(const QList<QAction*>& actions);

    // The marker colours, for the swatches next to the counts.
    void setColors(const QColor& upper, const QColor& lower, const QColor& doubtful);

    QLabel* countsLabel() const { return m_counts; }
    QLabel* selectionLabel() const { return m_selection; }

private:
    void update();

    LipSession* m_session;
    QLabel* m_counts;
    QLabel* m_selection;
    QWidget* m_buttons;
    QColor m_upper{64, 153, 255}, m_lower{255, 115, 51}, m_doubtful{255, 38, 191};
};

}  // namespace fdp
