#include "autosave.h"

#include "document.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLockFile>
#include <QSaveFile>
#include <QStandardPaths>
#include <QUuid>

#include <algorithm>

namespace fdp {

namespace {

const char* const kFormat = "fdpedit-recovery";
constexpr int kVersion = 1;
const char* const kSuffix = ".fdprecovery";
// A recovery file is a few KiB; anything far larger is not one, and reading it whole would be a memory risk.
constexpr qint64 kMaxBytes = 16 * 1024 * 1024;

QString lockPathOf(const QString& recoveryPath) { return recoveryPath + QStringLiteral(".lock"); }

std::unique_ptr<QLockFile> makeLock(const QString& recoveryPath)
{
    auto lock = std::make_unique<QLockFile>(lockPathOf(recoveryPath));
    // A live editor keeps its lock for hours: only a dead owner makes a lock stale, never its age.
    lock->setStaleLockTime(0);
    return lock;
}

bool fail(QString* error, const QString& message)
{
    if (error)
        *error = message;
    return false;
}

}  // namespace

std::optional<Recovery> readRecovery(const QString& path, QString* error)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        fail(error, QObject::tr("cannot read %1: %2").arg(path, file.errorString()));
        return std::nullopt;
    }
    if (file.size() > kMaxBytes) {
        fail(error, QObject::tr("%1 is too large for a recovery file").arg(path));
        return std::nullopt;
    }
    QJsonParseError parseError;
    const QJsonDocument json = QJsonDocument::fromJson(file.readAll(), &parseError);
    const QJsonObject o = json.object();
    if (parseError.error != QJsonParseError::NoError || o.value("format").toString() != QLatin1String(kFormat)) {
        fail(error, QObject::tr("%1 is not an fdpedit recovery file").arg(path));
        return std::nullopt;
    }
    if (o.value("version").toInt() > kVersion) {
        fail(error, QObject::tr("%1 was written by a newer fdpedit").arg(path));
        return std::nullopt;
    }
    Recovery r;
    r.file = path;
    r.modelPath = o.value("model").toString();
    r.pointsPath = o.value("points").toString();
    r.time = QDateTime::fromString(o.value("time").toString(), Qt::ISODateWithMs);
    const std::optional<FeaturePointId> current = parseFeaturePointId(o.value("current").toString().toStdString());
    ReadResult read = readFdp(o.value("fdp").toString().toStdString(), path.toStdString());
    if (r.modelPath.isEmpty() || !read.loaded || read.hasErrors()) {
        fail(error, QObject::tr("%1 is damaged").arg(path));
        return std::nullopt;
    }
    r.points = std::move(read.file);
    r.current = current.value_or(standardFeaturePoints().front().id);
    return r;
}

bool writeRecovery(const Recovery& recovery, const QString& path, QString* error)
{
    QJsonObject o;
    o.insert("format", QLatin1String(kFormat));
    o.insert("version", kVersion);
    o.insert("model", recovery.modelPath);
    o.insert("points", recovery.pointsPath);
    o.insert("current", QString::fromStdString(formatFeaturePointId(recovery.current)));
    o.insert("time", recovery.time.toUTC().toString(Qt::ISODateWithMs));
    const std::string name = QFileInfo(recovery.modelPath).completeBaseName().toStdString();
    o.insert("fdp", QString::fromStdString(writeFdp(recovery.points, name)));

    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return fail(error, QObject::tr("cannot write %1: %2").arg(path, file.errorString()));
    const QByteArray bytes = QJsonDocument(o).toJson(QJsonDocument::Indented);
    if (file.write(bytes) != bytes.size()) {
        file.cancelWriting();
        return fail(error, QObject::tr("cannot write %1: %2").arg(path, file.errorString()));
    }
    if (!file.commit())
        return fail(error, QObject::tr("cannot write %1: %2").arg(path, file.errorString()));
    return true;
}

QStringList findOrphanedRecoveries(const QString& directory)
{
    QDir dir(directory);
    // Lock files of editors that died with nothing to recover: taking and dropping the lock deletes them.
    for (const QFileInfo& lock : dir.entryInfoList({QStringLiteral("*") + kSuffix + QStringLiteral(".lock")}))
        if (const QString recovery = lock.filePath().chopped(5); !QFileInfo::exists(recovery))
            claimRecovery(recovery);

    std::vector<QFileInfo> files;
    for (const QFileInfo& info : dir.entryInfoList({QStringLiteral("*") + kSuffix}, QDir::Files))
        if (claimRecovery(info.filePath()))
            files.push_back(info);
    std::sort(files.begin(), files.end(),
              [](const QFileInfo& a, const QFileInfo& b) { return a.lastModified() > b.lastModified(); });
    QStringList out;
    for (const QFileInfo& info : files)
        out << info.filePath();
    return out;
}

std::unique_ptr<QLockFile> claimRecovery(const QString& path)
{
    std::unique_ptr<QLockFile> lock = makeLock(path);
    if (!lock->tryLock(0))
        return nullptr;
    return lock;
}

void removeRecovery(const QString& path) { QFile::remove(path); }

// --- Autosave ----------------------------------------------------------------------------------------------

QString Autosave::defaultDirectory()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/recovery");
}

Autosave::Autosave(Document* document, const QString& directory)
    : QObject(document), m_document(document), m_directory(directory)
{
    m_timer.setSingleShot(true);
    m_timer.setInterval(2000);
    connect(&m_timer, &QTimer::timeout, this, &Autosave::saveNow);

    QDir().mkpath(m_directory);
    m_path = QDir(m_directory).filePath(QUuid::createUuid().toString(QUuid::WithoutBraces) + kSuffix);
    m_lock = claimRecovery(m_path);
    if (!m_lock)
        m_error = tr("cannot create the recovery lock in %1; unsaved points are not autosaved").arg(m_directory);

    connect(document, &Document::pointChanged, this, &Autosave::schedule);
    connect(document, &Document::pointsReset, this, &Autosave::schedule);
    connect(document, &Document::modifiedChanged, this, &Autosave::schedule);
    connect(document, &Document::currentPointChanged, this, &Autosave::schedule);
    connect(document, &Document::pointsPathChanged, this, &Autosave::schedule);
    connect(document, &Document::lipListsChanged, this, &Autosave::schedule);  // lip assignments
}

Autosave::~Autosave() { removeRecovery(m_path); }

bool Autosave::hasSomethingToRecover() const { return m_document->model() && m_document->isModified(); }

void Autosave::schedule()
{
    if (!hasSomethingToRecover()) {
        discard();
        return;
    }
    // Not restarted by later edits: a burst of clicks is saved within one delay of its first click.
    if (m_lock && !m_timer.isActive())
        m_timer.start();
}

bool Autosave::saveNow()
{
    m_timer.stop();
    if (!hasSomethingToRecover()) {
        removeRecovery(m_path);
        return true;
    }
    if (!m_lock) {
        emit failed(m_error);
        return false;
    }
    Recovery r;
    // Absolute: the next start may run in another working folder.
    r.modelPath = QFileInfo(m_document->path()).absoluteFilePath();
    r.pointsPath =
        m_document->pointsPath().isEmpty() ? QString() : QFileInfo(m_document->pointsPath()).absoluteFilePath();
    r.points = m_document->points();
    r.current = m_document->currentPoint();
    r.time = QDateTime::currentDateTimeUtc();
    if (!writeRecovery(r, m_path, &m_error)) {
        emit failed(m_error);
        return false;
    }
    m_error.clear();
    emit saved(m_path);
    return true;
}

void Autosave::discard()
{
    m_timer.stop();
    removeRecovery(m_path);
}

}  // namespace fdp
