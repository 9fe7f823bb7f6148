#pragma once

// Autosave and crash recovery. A few seconds after each edit the document state (which model, which points
// file, the points and lip lists as .fdp text, the current point, the time) is written atomically to a
// recovery file in QStandardPaths::AppDataLocation/recovery/. Each running editor owns its file through a lock
// file beside it (QLockFile), so a second editor never offers or deletes a file that a live one is writing; a
// file whose owner died (a crash, a kill) is an orphan that the next start offers to restore. QtCore only.

#include "fdp/fdp_file.h"

#include <QDateTime>
#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>

#include <memory>
#include <optional>

class QLockFile;

namespace fdp {

class Document;

// What a recovery file holds.
struct Recovery {
    QString file;        // the recovery file itself (set by readRecovery)
    QString modelPath;   // never empty
    QString pointsPath;  // the .fdp the points belong to; empty for a new set
    FdpFile points;      // points and lip lists, as they were
    FeaturePointId current;
    QDateTime time;  // when it was written (UTC)
};

// Reads a recovery file. Returns nullopt and sets `error` when it cannot be read or is not a recovery file.
std::optional<Recovery> readRecovery(const QString& path, QString* error = nullptr);
// Writes atomically (QSaveFile: a failed write leaves an existing file as it was). False with `error` on failure.
bool writeRecovery(const Recovery& recovery, const QString& path, QString* error = nullptr);

// Recovery files in `directory` that no running editor owns, newest first. Stale lock files of editors that
// died with nothing to recover are removed on the way.
QStringList findOrphanedRecoveries(const QString& directory);
// Takes the lock of the recovery file `path` (so no other editor offers it meanwhile); null when a running
// editor owns it. The lock is released when the returned object is destroyed.
std::unique_ptr<QLockFile> claimRecovery(const QString& path);
// Deletes a recovery file (its lock goes with the claim).
void removeRecovery(const QString& path);

// Watches a document and keeps its recovery file: written `delay()` ms after an edit (at most that long after
// the first of a burst of edits, so steady clicking is saved too), removed as soon as the document is no
// longer modified (saved, undone to the saved state, another model opened), on discard() and on destruction
// (a clean exit; a crash never gets there). The Autosave is a child of the document, so whoever holds the
// document finds it with document->findChild<Autosave*>().
class Autosave : public QObject {
    Q_OBJECT
public:
    // AppDataLocation/recovery.
    static QString defaultDirectory();

    explicit Autosave(Document* document, const QString& directory = defaultDirectory());
    ~Autosave() override;

    QString directory() const { return m_directory; }
    // This editor's recovery file; it exists only while there is something to recover.
    QString filePath() const { return m_path; }
    // False when the lock could not be taken (the folder is not writable): then nothing is ever written.
    bool isActive() const { return m_lock != nullptr; }

    int delay() const { return m_timer.interval(); }
    void setDelay(int milliseconds) { m_timer.setInterval(milliseconds); }

    // Writes the recovery file now when the document has a model and is modified, else removes it. False
    // (with the reason in lastError() and failed() emitted) when it cannot be written.
    bool saveNow();
    // Removes the recovery file and cancels a pending write (the artist chose to discard the changes).
    void discard();
    QString lastError() const { return m_error; }

public slots:
    // Something about the points changed: write soon, or remove at once when there is nothing to recover.
    void schedule();

signals:
    void saved(const QString& path);
    void failed(const QString& message);

private:
    bool hasSomethingToRecover() const;

    Document* m_document;
    QString m_directory;
    QString m_path;
    std::unique_ptr<QLockFile> m_lock;
    QTimer m_timer;
    QString m_error;
};

}  // namespace fdp
