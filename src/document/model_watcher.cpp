#include "model_watcher.h"

#include <QDir>
#include <QFileInfo>
#include <QFileSystemWatcher>

namespace fdp {

namespace {

constexpr int kPollInterval = 100;  // ms between stamps while waiting for the files to settle
constexpr int kHeartbeat = 2000;    // ms between stamps when no notice comes

}  // namespace

ModelWatcher::ModelWatcher(QObject* parent) : QObject(parent), m_system(new QFileSystemWatcher(this))
{
    connect(m_system, &QFileSystemWatcher::fileChanged, this, &ModelWatcher::onNotice);
    connect(m_system, &QFileSystemWatcher::directoryChanged, this, &ModelWatcher::onNotice);
    m_settleTimer.setInterval(kPollInterval);
    connect(&m_settleTimer, &QTimer::timeout, this, &ModelWatcher::poll);
    m_heartbeat.setInterval(kHeartbeat);
    connect(&m_heartbeat, &QTimer::timeout, this, [this] {
        if (!m_settleTimer.isActive() && restamp(m_baseline) != m_baseline)
            onNotice();
    });
}

ModelWatcher::~ModelWatcher() = default;

void ModelWatcher::watch(std::vector<FileStamp> baseline)
{
    for (FileStamp& stamp : baseline)
        stamp.path = QFileInfo(QString::fromStdString(stamp.path)).absoluteFilePath().toStdString();
    m_baseline = std::move(baseline);
    m_lastSeen.clear();
    m_reportedMissing = false;
    m_settleTimer.stop();
    if (!m_system->files().isEmpty())
        m_system->removePaths(m_system->files());
    if (!m_system->directories().isEmpty())
        m_system->removePaths(m_system->directories());
    rearm();
    // Written again while it was being read: seen now, not at the next write.
    if (restamp(m_baseline) != m_baseline)
        onNotice();
}

void ModelWatcher::setBaseline(std::vector<FileStamp> baseline)
{
    m_baseline = std::move(baseline);
    m_lastSeen.clear();
}

void ModelWatcher::setEnabled(bool enabled)
{
    if (enabled == m_enabled)
        return;
    m_enabled = enabled;
    if (!m_enabled) {
        m_settleTimer.stop();
        m_heartbeat.stop();
        return;
    }
    rearm();
    // A change made while watching was off is seen now.
    if (restamp(m_baseline) != m_baseline)
        onNotice();
}

// Watches each file and its folder. A file renamed over (a new inode) or deleted and written again drops out of
// the system watcher; its folder's notice brings it back here.
void ModelWatcher::rearm()
{
    if (m_baseline.empty() || !m_enabled) {
        m_heartbeat.stop();
        return;
    }
    QStringList files, folders;
    for (const FileStamp& stamp : m_baseline) {
        const QFileInfo info(QString::fromStdString(stamp.path));
        if (info.isFile() && !m_system->files().contains(info.absoluteFilePath()))
            files << info.absoluteFilePath();
        const QString folder = info.absolutePath();
        if (QFileInfo(folder).isDir() && !m_system->directories().contains(folder) && !folders.contains(folder))
            folders << folder;
    }
    if (!files.isEmpty())
        m_system->addPaths(files);
    if (!folders.isEmpty())
        m_system->addPaths(folders);
    m_heartbeat.start();
}

void ModelWatcher::onNotice()
{
    if (!m_enabled || m_baseline.empty())
        return;
    rearm();
    if (m_settleTimer.isActive())
        return;
    m_lastSeen = restamp(m_baseline);
    m_unchangedFor.start();
    m_settleTimer.start();
}

void ModelWatcher::poll()
{
    std::vector<FileStamp> now = restamp(m_baseline);
    if (now != m_lastSeen) {
        m_lastSeen = std::move(now);
        m_unchangedFor.start();
        rearm();
        return;
    }
    if (now == m_baseline) {
        m_settleTimer.stop();  // written back as it was, or only the folder changed
        return;
    }
    if (!now.front().exists) {
        // Deleted before the new file is renamed in: wait for it, but not for ever (the folder's notice, or the
        // slow poll, wakes us when it is back).
        if (m_reportedMissing) {
            m_settleTimer.stop();
        } else if (m_unchangedFor.elapsed() > m_missingAfter) {
            m_settleTimer.stop();
            m_reportedMissing = true;
            emit missing(QString::fromStdString(now.front().path));
        }
        return;
    }
    m_reportedMissing = false;
    if (m_unchangedFor.elapsed() < m_settle)
        return;
    m_settleTimer.stop();
    QStringList differing;
    for (std::size_t i = 0; i < now.size(); ++i)
        if (now[i] != m_baseline[i])
            differing << QString::fromStdString(now[i].path);
    rearm();
    emit changed(differing);
}

}  // namespace fdp
