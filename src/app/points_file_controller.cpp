#include "points_file_controller.h"

#include "rematch_messages.h"

#include "document/autosave.h"
#include "document/document.h"
#include "views/messages_panel.h"

#include <QFileDialog>
#include <QFile>
#include <QFileInfo>
#include <QMessageBox>
#include <QSet>
#include <QSettings>

namespace fdp {

namespace {

const char* const kPointsFilter = "Feature points (*.fdp);;All files (*)";

// The files this editor has saved to since it started. The first save to a file in a session keeps the file
// as it was before as `name.fdp~`; later saves leave that backup alone, so it holds the pre-session state.
QSet<QString>& backedUpThisSession()
{
    static QSet<QString> paths;
    return paths;
}

// Copies the existing `path` to `path~` once per session. An empty string on success (or nothing to keep),
// else why the backup could not be made.
QString keepBackup(const QString& path)
{
    const QString absolute = QFileInfo(path).absoluteFilePath();
    if (backedUpThisSession().contains(absolute))
        return {};
    if (!QFileInfo(absolute).isFile()) {
        backedUpThisSession().insert(absolute);  // nothing was there before this session
        return {};
    }
    const QString backup = absolute + QLatin1Char('~');
    QFile::remove(backup);
    QFile source(absolute);
    if (!source.copy(backup))
        return source.errorString();
    backedUpThisSession().insert(absolute);
    return {};
}

}  // namespace

PointsFileController::PointsFileController(Document* document, MessagesPanel* messages, QWidget* window)
    : QObject(window), m_document(document), m_messages(messages), m_window(window)
{}

bool PointsFileController::openPoints(const QString& path)
{
    QString error;
    if (!m_document->openPoints(path, &error)) {
        // Discard at the question before the open removed the recovery file, but the points are still unsaved.
        if (auto* autosave = m_document->findChild<Autosave*>())
            autosave->schedule();
        m_messages->addError(error);
        m_messages->parentWidget()->show();
        QMessageBox::warning(m_window, tr("Open points"), error);
        return false;
    }
    report(path);
    emit pointsOpened(path);
    return true;
}

void PointsFileController::report(const QString& path)
{
    const QString name = QFileInfo(path).fileName();
    bool problems = false;
    for (const FdpDiagnostic& d : m_document->lastReadDiagnostics()) {
        m_messages->addMessage(QString::fromStdString(d.format()), d.severity == FdpDiagnostic::Severity::Error
                                                                       ? MessagesPanel::Kind::Error
                                                                       : MessagesPanel::Kind::Warning);
        problems = true;
    }
    const RematchReport& rematch = m_document->lastRematch();
    addRematchMessages(*m_messages, name, rematch);
    if (!rematch.anyChanged() && !problems)
        return;
    m_messages->parentWidget()->show();
    if (!rematch.anyChanged())
        return;
    // Not modal: the artist reads it while looking at the flagged points; nothing is saved until they save.
    auto* box = new QMessageBox(QMessageBox::Information, tr("Points re-matched"),
                                tr("The model has changed since %1 was saved.").arg(name), QMessageBox::Ok, m_window);
    box->setObjectName("rematchSummary");
    box->setInformativeText(QString::fromStdString(rematch.summary()) + "\n\n" +
                            (rematch.anyFlagged() ? tr("Points that need re-positioning are listed first in the "
                                                       "panel and marked red; the first one is current. ")
                                                  : QString()) +
                            tr("Changed points are marked in the panel. Nothing is written until you save."));
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
}

void PointsFileController::openBesideModel()
{
    const QString beside = Document::defaultPointsPath(m_document->path());
    if (!beside.isEmpty() && QFileInfo(beside).isFile())
        openPoints(beside);
}

void PointsFileController::choosePointsFile()
{
    if (!m_document->model()) {
        QMessageBox::information(m_window, tr("Open points"), tr("Open a model first."));
        return;
    }
    if (!maybeSave())
        return;
    const QString dir = QFileInfo(m_document->path()).absolutePath();
    const QString path = QFileDialog::getOpenFileName(m_window, tr("Open points"), dir, tr(kPointsFilter));
    if (!path.isEmpty())
        openPoints(path);
}

bool PointsFileController::save()
{
    if (m_document->pointsPath().isEmpty())
        return saveAs();
    return saveTo(m_document->pointsPath());
}

bool PointsFileController::saveAs()
{
    if (!m_document->model())
        return false;
    QString suggested = m_document->pointsPath();
    if (suggested.isEmpty())
        suggested = Document::defaultPointsPath(m_document->path());
    const QString path = QFileDialog::getSaveFileName(m_window, tr("Save points"), suggested, tr(kPointsFilter));
    if (path.isEmpty())
        return false;
    return saveTo(path);
}

bool PointsFileController::saveTo(const QString& path)
{
    if (const QString problem = keepBackup(path); !problem.isEmpty())
        m_messages->addMessage(tr("Could not keep the previous %1 as %1~: %2").arg(path, problem),
                               MessagesPanel::Kind::Warning);
    QString error;
    if (!m_document->savePoints(path, &error)) {
        m_messages->addError(tr("Could not save %1: %2").arg(path, error));
        QMessageBox::critical(m_window, tr("Save points"),
                              tr("Could not save %1:\n%2\n\nThe file on disk is unchanged.").arg(path, error));
        return false;
    }
    emit pointsSaved(path);
    return true;
}

bool PointsFileController::maybeSave()
{
    if (!m_document->isModified())
        return true;
    const QString name = m_document->pointsPath().isEmpty() ? tr("the new feature points")
                                                            : QFileInfo(m_document->pointsPath()).fileName();
    QMessageBox box(QMessageBox::Warning, tr("Unsaved points"), tr("Save the changes to %1?").arg(name),
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, m_window);
    box.setObjectName("unsavedPoints");
    box.setInformativeText(tr("%n point(s) changed since the last save.", "", int(m_document->changedPoints().size())));
    box.setDefaultButton(QMessageBox::Save);
    switch (box.exec()) {
        case QMessageBox::Save: return save();
        case QMessageBox::Discard:
            if (auto* autosave = m_document->findChild<Autosave*>())
                autosave->discard();
            return true;
        default: return false;
    }
}

}  // namespace fdp
