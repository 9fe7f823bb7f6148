#pragma once

#include <QDialog>
#include <QList>

class QAction;

namespace fdp {

// Help > Keyboard shortcuts: every action of the window with its shortcut and what it does, built from the
// actions themselves so it can never go out of date.
class ShortcutSheet : public QDialog {
    Q_OBJECT
public:
    ShortcutSheet(const QList<QAction*>& actions, QWidget* parent = nullptr);
};

}  // namespace fdp
