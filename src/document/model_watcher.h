#pragma once

#include "file_stamp.h"

#include <QElapsedTimer>
#include <QObject>
#include <QStringList>
#include <QTimer>

#include <vector>

class QFileSystemWatcher;

namespace fdp {

// Watches the files a model was read from and says when they have changed and then stopped changing, so an
// exporter that rewrites a model in place, or writes another file and renames it over, is seen once, after its
// last write. Change notices come from the file system (QFileSystemWatcher on the files and their folders, so a
// file renamed over is seen too) and, for shares where notices do not arrive, from a slow poll of the stamps.
// What counts as a change is a stamp that differs from the baseline, so a save of the .fdp beside the model, or
// a file touched back to what was read, starts nothing.
class ModelWatcher : public QObject {
    Q_OBJECT
public:
    explicit ModelWatcher(QObject* parent = nullptr);
    ~ModelWatcher() override;

    // Watches these files, taking `baseline` as the state the model on screen was read from (LoadedModel::inputs;
    // the model file first). An empty list stops watching.
    void watch(std::vector<FileStamp> baseline);
    // Takes `baseline` as read without changing which files are watched: after a reload that failed, so the same
    // broken file is not read again until it changes again.
    void setBaseline(std::vector<FileStamp> baseline);
    const std::vector<FileStamp>& baseline() const { return m_baseline; }
    void setEnabled(bool enabled);
    bool isEnabled() const { return m_enabled; }
    // How long the files must stay the same before changed() (400 ms by default: long enough for an exporter's
    // burst of writes, short enough to feel immediate).
    void setSettleTime(int milliseconds) { m_settle = milliseconds; }
    // How long the model file may be gone (deleted before the new one is renamed in) before missing() (3 s).
    void setMissingTime(int milliseconds) { m_missingAfter = milliseconds; }

signals:
    // The watched files differ from the baseline and have not changed for the settle time; `files` are those
    // that differ. The model file exists then (a rename in progress is waited for).
    void changed(const QStringList& files);
    // The model file has been gone for the missing time (deleted, or renamed away). Once per disappearance;
    // changed() follows when it comes back.
    void missing(const QString& modelFile);

private:
    void onNotice();
    void poll();
    void rearm();

    QFileSystemWatcher* m_system;
    QTimer m_settleTimer;  // fast polling while the files are changing
    QTimer m_heartbeat;    // slow polling for file systems without change notices
    std::vector<FileStamp> m_baseline;
    std::vector<FileStamp> m_lastSeen;
    QElapsedTimer m_unchangedFor;
    int m_settle = 400;
    int m_missingAfter = 3000;
    bool m_enabled = true;
    bool m_reportedMissing = false;  // missing() said for this disappearance
};

}  // namespace fdp
