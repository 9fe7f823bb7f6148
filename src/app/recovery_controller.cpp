#include "recovery_controller.h"

#include "document/autosave.h"
#include "document/document.h"
#include "views/messages_panel.h"

#include <QFileInfo>
#include <QLocale>
#include <QLockFile>
#include <QMessageBox>
#include <QPushButton>
#include <QStatusBar>

namespace fdp {

RecoveryController::RecoveryController(Document* document, Autosave* autosave, MessagesPanel* messages,
                                       QStatusBar* statusBar, QWidget* window)
    : QObject(window), m_document(document), m_autosave(autosave), m_messages(messages), m_statusBar(statusBar),
      m_window(window)
{}

RecoveryController::~RecoveryController() = default;

void RecoveryController::offer()
{
    if (claimOrphan())
        ask();
}

// The first orphaned recovery file that can be claimed and read; the others stay for another editor or start.
bool RecoveryController::claimOrphan()
{
    for (const QString& file : findOrphanedRecoveries(m_autosave->directory())) {
        std::unique_ptr<QLockFile> claim = claimRecovery(file);
        QString error;
        std::optional<Recovery> recovery = claim ? readRecovery(file, &error) : std::nullopt;
        if (!recovery) {
            if (!error.isEmpty())
                m_messages->addMessage(tr("Recovery: %1").arg(error), MessagesPanel::Kind::Warning);
            continue;
        }
        m_recoveryClaim = std::move(claim);
        m_recovery = std::make_unique<Recovery>(std::move(*recovery));
        return true;
    }
    return false;
}

void RecoveryController::ask()
{
    const Recovery& r = *m_recovery;
    // Window-modal but not blocking: the window is usable behind it, and nothing waits on it.
    auto* box = new QMessageBox(QMessageBox::Question, tr("Recover unsaved points"),
                                tr("fdpedit did not close properly last time. Its unsaved feature points were kept."),
                                QMessageBox::NoButton, m_window);
    box->setObjectName("recoveryOffer");
    box->setInformativeText(
        tr("Model: %1\nPoints file: %2\nAutosaved: %3\n\nRestore opens the model with these points; you then save "
           "them. Later asks again at the next start.")
            .arg(r.modelPath, r.pointsPath.isEmpty() ? tr("(new points, not saved yet)") : r.pointsPath,
                 QLocale().toString(r.time.toLocalTime(), QLocale::LongFormat)));
    QPushButton* restore = box->addButton(tr("Restore"), QMessageBox::AcceptRole);
    QPushButton* discard = box->addButton(tr("Discard"), QMessageBox::DestructiveRole);
    box->addButton(tr("Later"), QMessageBox::RejectRole);
    box->setDefaultButton(restore);
    box->setAttribute(Qt::WA_DeleteOnClose);
    connect(box, &QMessageBox::finished, this, [this, box, restore, discard] {
        if (box->clickedButton() == restore && m_recovery) {
            emit openModelRequested(m_recovery->modelPath);
            return;
        }
        if (box->clickedButton() == discard && m_recovery)
            removeRecovery(m_recovery->file);
        m_recovery.reset();
        m_recoveryClaim.reset();
    });
    box->open();
}

bool RecoveryController::restoreFor(const QString& modelPath)
{
    if (!m_recovery || QFileInfo(modelPath).absoluteFilePath() != m_recovery->modelPath)
        return false;
    restore();
    return true;
}

void RecoveryController::restore()
{
    const std::unique_ptr<Recovery> r = std::move(m_recovery);
    m_document->restorePoints(r->points, r->pointsPath);
    m_document->setCurrentPoint(r->current);
    // Ours now: written to this editor's recovery file before the old one goes.
    if (m_autosave->saveNow())
        removeRecovery(r->file);
    m_recoveryClaim.reset();
    m_messages->addMessage(tr("Restored the unsaved points autosaved %1; save them to keep them.")
                               .arg(QLocale().toString(r->time.toLocalTime(), QLocale::ShortFormat)),
                           MessagesPanel::Kind::Note);
    m_statusBar->showMessage(tr("Recovered points restored: save to keep them."), 8000);
}

void RecoveryController::loadFailed()
{
    if (!m_recovery)
        return;
    m_messages->addMessage(tr("The recovered points are kept and offered again at the next start."),
                           MessagesPanel::Kind::Warning);
    m_recovery.reset();
    m_recoveryClaim.reset();
}

}  // namespace fdp
