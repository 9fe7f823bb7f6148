#include "live_reload_controller.h"

#include "rematch_messages.h"

#include "document/document.h"
#include "document/model_reloader.h"
#include "views/messages_panel.h"

#include <QFileInfo>
#include <QStatusBar>

namespace fdp {

namespace {

constexpr int kStatusTime = 12000;  // ms: long enough to read a summary that names points

}  // namespace

LiveReloadController::LiveReloadController(Document* document, MessagesPanel* messages, QStatusBar* status,
                                           QObject* parent)
    : QObject(parent), m_document(document), m_messages(messages), m_status(status),
      m_reloader(new ModelReloader(document, this))
{
    connect(m_reloader, &ModelReloader::reloadStarted, this, [this](const QString& path) {
        m_status->showMessage(tr("%1 changed on disk: reading it again...").arg(QFileInfo(path).fileName()));
    });
    connect(m_reloader, &ModelReloader::modelMissing, this, [this](const QString& path) {
        const QString name = QFileInfo(path).fileName();
        m_messages->addMessage(tr("%1 is no longer on disk (deleted or renamed). The model read before stays on "
                                  "screen; it is read again if the file comes back.")
                                   .arg(name),
                               MessagesPanel::Kind::Warning);
        m_status->showMessage(tr("%1 is no longer on disk; the model read before stays.").arg(name), kStatusTime);
        emit showMessages();
    });
    connect(m_reloader, &ModelReloader::reloaded, this, &LiveReloadController::onReloaded);
    connect(m_reloader, &ModelReloader::reloadFailed, this, &LiveReloadController::onFailed);
}

void LiveReloadController::setEnabled(bool enabled) { m_reloader->setEnabled(enabled); }

void LiveReloadController::onReloaded(const QString& path, const RematchReport& report)
{
    const QString name = QFileInfo(path).fileName();
    const LoadedModel* model = m_document->model();
    m_messages->setDiagnostics(model ? model->diagnostics : vrml::Diagnostics{});
    QString summary;
    if (report.points.empty() && report.lips.empty())
        summary = tr("no points to re-match");
    else if (!report.anyChanged())
        summary = tr("every point and lip vertex kept");
    else
        summary = QString::fromStdString(report.summary());
    const QString undo = report.anyChanged() ? tr(" Undo gives back the points as they were.") : QString();
    m_messages->addMessage(tr("%1 changed on disk and was read again: %2.").arg(name, summary),
                           MessagesPanel::Kind::Note);
    QListWidgetItem* summaryLine = m_messages->item(m_messages->count() - 1);
    addRematchMessages(*m_messages, name, report);
    // The summary and the flagged points under it in view, not the last of a hundred re-indexed lines.
    m_messages->scrollToItem(summaryLine, QAbstractItemView::PositionAtTop);
    m_status->showMessage(tr("Reloaded %1: %2.%3").arg(name, summary, undo), kStatusTime);
    if (report.anyChanged() || (model && !model->diagnostics.empty()))
        emit showMessages();
    emit modelReloaded(path);
}

void LiveReloadController::onFailed(const QString& path, const QString& message)
{
    const QString name = QFileInfo(path).fileName();
    m_messages->addMessage(tr("%1 changed on disk but cannot be read (%2). The model read before stays on screen; "
                              "it is read again at its next change.")
                               .arg(name, message),
                           MessagesPanel::Kind::Warning);
    m_status->showMessage(
        tr("%1 changed but cannot be read yet; the model read before stays (see Messages).").arg(name), kStatusTime);
    emit showMessages();
    emit reloadFailed(path, message);
}

}  // namespace fdp
