#pragma once

#include <QMenu>

namespace fdp {

// File > Open recent: the last ten models opened, newest first, kept in the settings ("files/recent").
// Choosing one emits openRequested; the menu is disabled while the list is empty.
class RecentFilesMenu : public QMenu {
    Q_OBJECT
public:
    explicit RecentFilesMenu(QWidget* parent = nullptr);

    // Puts `path` (made absolute) first, dropping an older entry for it and the oldest beyond ten.
    void add(const QString& path);

signals:
    void openRequested(const QString& path);

private:
    void rebuild();
};

}  // namespace fdp
