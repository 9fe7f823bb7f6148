#include "recent_files_menu.h"

#include <QFileInfo>
#include <QSettings>

namespace fdp {

namespace {
constexpr int kMaxRecent = 10;
}  // namespace

RecentFilesMenu::RecentFilesMenu(QWidget* parent) : QMenu(tr("Open &recent"), parent) { rebuild(); }

void RecentFilesMenu::add(const QString& path)
{
    QSettings settings;
    QStringList recent = settings.value("files/recent").toStringList();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    recent.removeAll(absolute);
    recent.prepend(absolute);
    while (recent.size() > kMaxRecent)
        recent.removeLast();
    settings.setValue("files/recent", recent);
    rebuild();
}

void RecentFilesMenu::rebuild()
{
    clear();
    const QStringList recent = QSettings().value("files/recent").toStringList();
    for (const QString& path : recent) {
        QAction* a = addAction(QFileInfo(path).fileName(), this, [this, path] { emit openRequested(path); });
        a->setToolTip(path);
        a->setStatusTip(path);
    }
    setEnabled(!recent.isEmpty());
}

}  // namespace fdp
