#include "lip_panel.h"

#include "document/lip_session.h"

#include <QAction>
#include <QGridLayout>
#include <QLabel>
#include <QToolButton>
#include <QVBoxLayout>

namespace fdp {

namespace {

// A coloured swatch in rich text, matching the markers.
QString swatch(const QColor& color, const char* shape = "&#9679;")
{
    return QStringLiteral("<span style='color:%1;font-size:14px'>%2</span>").arg(color.name(), QLatin1String(shape));
}

}  // namespace

LipPanel::LipPanel(LipSession* session, QWidget* parent) : QWidget(parent), m_session(session)
{
    setObjectName("lipPanel");
    m_counts = new QLabel(this);
    m_counts->setObjectName("lipCounts");
    m_counts->setTextFormat(Qt::RichText);
    m_selection = new QLabel(this);
    m_selection->setObjectName("lipSelection");
    auto* help = new QLabel(tr("Click a vertex to select it, Shift+click to add or remove. Drag a box, Ctrl+drag a "
                               "lasso (Shift adds). Alt+drag, the middle or the right button move the view. "
                               "U and L put the selection on the upper or lower lip."),
                            this);
    help->setWordWrap(true);
    help->setStyleSheet("color: #9a9ca3;");
    m_buttons = new QWidget(this);
    new QGridLayout(m_buttons);
    m_buttons->layout()->setContentsMargins(0, 0, 0, 0);

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_counts);
    layout->addWidget(m_selection);
    layout->addWidget(m_buttons);
    layout->addWidget(help);
    layout->addStretch(1);

    connect(session, &LipSession::assignmentChanged, this, &LipPanel::update);
    connect(session, &LipSession::selectionChanged, this, &LipPanel::update);
    connect(session, &LipSession::activeChanged, this, &LipPanel::update);
    update();
}

void LipPanel::setActions(const QList<QAction*>& actions)
{
    auto* grid = static_cast<QGridLayout*>(m_buttons->layout());
    int i = 0;
    for (QAction* action : actions) {
        auto* button = new QToolButton(m_buttons);
        button->setDefaultAction(action);
        button->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
        button->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
        grid->addWidget(button, i / 2, i % 2);
        ++i;
    }
}

void LipPanel::setColors(const QColor& upper, const QColor& lower, const QColor& doubtful)
{
    m_upper = upper;
    m_lower = lower;
    m_doubtful = doubtful;
    update();
}

void LipPanel::update()
{
    if (!m_session->isActive()) {
        m_counts->setText(tr("Lip mode is off. Points > Check lips opens it once the lip points are defined."));
        m_counts->setWordWrap(true);
        m_selection->clear();
        return;
    }
    m_counts->setText(tr("%1 Upper lip <b>%2</b> &nbsp; %3 Lower lip <b>%4</b><br>%5 Doubtful <b>%6</b> "
                         "(%7 undecided)")
                          .arg(swatch(m_upper))
                          .arg(m_session->count(Lip::Upper))
                          .arg(swatch(m_lower))
                          .arg(m_session->count(Lip::Lower))
                          .arg(swatch(m_doubtful, "&#9670;"))
                          .arg(m_session->doubtfulCount())
                          .arg(m_session->undecidedCount()));
    const int selected = int(m_session->selection().size());
    m_selection->setText(selected == 0 ? tr("Nothing selected") : tr("%1 selected").arg(selected));
}

}  // namespace fdp
