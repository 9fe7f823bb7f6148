#include "motion_panel.h"

#include "motion/expressions.h"
#include "motion/fap_table.h"

#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QSlider>
#include <QToolButton>
#include <QVBoxLayout>

#include <cmath>

namespace fdp {

namespace {

constexpr motion::FapGroup kGroups[] = {motion::FapGroup::Jaw,   motion::FapGroup::Lips,   motion::FapGroup::Eyes,
                                        motion::FapGroup::Brows, motion::FapGroup::Cheeks, motion::FapGroup::Tongue,
                                        motion::FapGroup::Head,  motion::FapGroup::Nose,   motion::FapGroup::Ears};

QString qs(std::string_view text) { return QString::fromUtf8(text.data(), qsizetype(text.size())); }

}  // namespace

MotionPanel::MotionPanel(QWidget* parent) : QWidget(parent)
{
    setObjectName("motionPanel");
    m_reason = new QLabel(this);
    m_reason->setObjectName("motionReason");
    m_reason->setWordWrap(true);
    m_reason->setStyleSheet("color: #e0b060;");

    m_controls = new QWidget(this);
    auto* buttons = new QHBoxLayout;
    m_play = new QPushButton(tr("Play"), m_controls);
    m_play->setObjectName("motionPlay");
    m_play->setToolTip(tr("Run the test sequence: open the jaw, smile, blink, raise the brows, a few visemes"));
    m_stop = new QPushButton(tr("Stop"), m_controls);
    m_stop->setObjectName("motionStop");
    m_stop->setEnabled(false);
    m_neutral = new QPushButton(tr("Neutral"), m_controls);
    m_neutral->setObjectName("motionNeutral");
    m_neutral->setToolTip(tr("Every FAP to 0: the face as modelled"));
    for (QPushButton* b : {m_play, m_stop, m_neutral})
        buttons->addWidget(b);
    connect(m_play, &QPushButton::clicked, this, &MotionPanel::play);
    connect(m_stop, &QPushButton::clicked, this, &MotionPanel::stop);
    connect(m_neutral, &QPushButton::clicked, this, [this] {
        stop();
        edit({});
    });

    auto* scroll = new QScrollArea(m_controls);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    auto* inner = new QWidget(scroll);
    auto* innerLayout = new QVBoxLayout(inner);
    innerLayout->setContentsMargins(0, 0, 0, 0);
    innerLayout->addWidget(makePresets());
    innerLayout->addWidget(makeSliders());
    innerLayout->addStretch(1);
    scroll->setWidget(inner);

    auto* controlsLayout = new QVBoxLayout(m_controls);
    controlsLayout->setContentsMargins(0, 0, 0, 0);
    controlsLayout->addLayout(buttons);
    controlsLayout->addWidget(scroll, 1);

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_reason);
    layout->addWidget(m_controls, 1);

    m_timer.setInterval(33);
    connect(&m_timer, &QTimer::timeout, this, [this] { playFrameAt(float(m_clock.elapsed()) * 0.001f); });
    setAvailable(false, tr("No model is open."));
}

QWidget* MotionPanel::makePresets()
{
    auto* box = new QWidget(this);
    auto* grid = new QGridLayout(box);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->setSpacing(2);
    int row = 0;
    const auto addRow = [&](const QString& title, std::span<const motion::Preset> presets, int columns) {
        auto* label = new QLabel(title, box);
        label->setStyleSheet("font-weight: bold;");
        grid->addWidget(label, row++, 0, 1, columns);
        int i = 0;
        for (const motion::Preset& preset : presets) {
            auto* button = new QToolButton(box);
            QString text = qs(preset.name);
            if (text.startsWith(QLatin1String("viseme ")))
                text.remove(0, 7);  // the section says it: "1: p b m"
            button->setText(text);
            button->setObjectName(QStringLiteral("preset ") + qs(preset.name));
            // Squeezed to the column's width rather than widening it; the tooltip has the whole name.
            button->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
            button->setToolTip(qs(preset.name));
            const motion::Pose pose = preset.pose;
            connect(button, &QToolButton::clicked, this, [this, pose] {
                stop();
                edit(pose);
            });
            grid->addWidget(button, row + i / columns, i % columns);
            m_presets.emplace(std::string(preset.name), button);
            ++i;
        }
        row += (i + columns - 1) / columns;
    };
    addRow(tr("Expressions"), motion::expressions(), 3);
    addRow(tr("Visemes"), motion::visemes(), 3);
    return box;
}

QWidget* MotionPanel::makeSliders()
{
    auto* box = new QWidget(this);
    auto* layout = new QVBoxLayout(box);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    for (motion::FapGroup group : kGroups) {
        auto* header = new QToolButton(box);
        const QString name = qs(motion::groupName(group));
        header->setObjectName(QStringLiteral("section ") + name);
        header->setText(name);
        header->setCheckable(true);
        header->setChecked(group == motion::FapGroup::Jaw);  // the jaw open, the rest folded
        header->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
        header->setArrowType(header->isChecked() ? Qt::DownArrow : Qt::RightArrow);
        header->setAutoRaise(true);
        auto* body = new QWidget(box);
        auto* grid = new QGridLayout(body);
        grid->setContentsMargins(12, 0, 0, 4);
        int row = 0;
        for (const motion::FapInfo& fap : motion::lowLevelFaps()) {
            if (fap.group != group)
                continue;
            auto* label = new QLabel(QStringLiteral("%1 %2").arg(fap.number).arg(qs(fap.name)), body);
            label->setToolTip(qs(fap.description) + QStringLiteral(" (") + qs(motion::unitName(fap.unit)) + ")");
            label->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
            label->setMinimumWidth(60);
            auto* slider = new QSlider(Qt::Horizontal, body);
            slider->setObjectName(QStringLiteral("fap %1").arg(fap.number));
            slider->setRange(int(std::lround(fap.minValue)), int(std::lround(fap.maxValue)));
            slider->setValue(0);
            slider->setToolTip(tr("%1; double-click resets it to 0").arg(qs(fap.description)));
            slider->installEventFilter(this);
            slider->setMinimumWidth(50);
            auto* value = new QLabel(QStringLiteral("0"), body);
            value->setMinimumWidth(34);
            value->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
            grid->addWidget(label, row, 0);
            grid->addWidget(slider, row, 1);
            grid->addWidget(value, row, 2);
            grid->setColumnStretch(0, 3);
            grid->setColumnStretch(1, 4);
            ++row;
            const int number = fap.number;
            m_sliders.emplace(number, slider);
            m_values.emplace(number, value);
            connect(slider, &QSlider::valueChanged, this, [this, number](int v) {
                showValue(number);
                if (m_updating)
                    return;
                stop();
                motion::Pose pose = m_pose;
                pose[number] = float(v);
                edit(pose);
            });
        }
        body->setVisible(header->isChecked());
        connect(header, &QToolButton::toggled, body, [header, body](bool open) {
            body->setVisible(open);
            header->setArrowType(open ? Qt::DownArrow : Qt::RightArrow);
        });
        layout->addWidget(header);
        layout->addWidget(body);
        m_sections.emplace(std::string(motion::groupName(group)), header);
    }
    return box;
}

bool MotionPanel::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() == QEvent::MouseButtonDblClick)
        if (auto* slider = qobject_cast<QSlider*>(watched)) {
            slider->setValue(0);
            return true;
        }
    return QWidget::eventFilter(watched, event);
}

void MotionPanel::setAvailable(bool available, const QString& reason)
{
    m_available = available;
    if (!available)
        stop();
    m_controls->setEnabled(available);
    m_reason->setText(available ? QString() : reason);
    m_reason->setVisible(!available);
}

QString MotionPanel::reason() const { return m_available ? QString() : m_reason->text(); }

void MotionPanel::setPose(const motion::Pose& pose)
{
    m_pose = pose;
    m_updating = true;
    for (const auto& [fap, slider] : m_sliders)
        slider->setValue(int(std::lround(pose[fap])));
    m_updating = false;
}

void MotionPanel::edit(const motion::Pose& pose)
{
    setPose(pose);
    emit poseEdited(m_pose);
}

void MotionPanel::showValue(int fap) { m_values.at(fap)->setText(QString::number(m_sliders.at(fap)->value())); }

void MotionPanel::play()
{
    if (!m_available || motion::testSequence().empty())
        return;
    m_clock.start();
    m_timer.start();
    m_play->setEnabled(false);
    m_stop->setEnabled(true);
    emit playingChanged(true);
    playFrameAt(0.0f);
}

void MotionPanel::stop()
{
    if (!m_timer.isActive())
        return;
    m_timer.stop();
    m_play->setEnabled(true);
    m_stop->setEnabled(false);
    emit playingChanged(false);
}

void MotionPanel::playFrameAt(float seconds)
{
    if (!isPlaying())
        return;
    const float end = motion::testSequenceDuration();
    edit(motion::poseAt(motion::testSequence(), std::min(seconds, end)));
    if (seconds >= end)
        stop();
}

QSlider* MotionPanel::slider(int fap) const
{
    const auto it = m_sliders.find(fap);
    return it == m_sliders.end() ? nullptr : it->second;
}

QToolButton* MotionPanel::section(std::string_view group) const
{
    const auto it = m_sections.find(group);
    return it == m_sections.end() ? nullptr : it->second;
}

QAbstractButton* MotionPanel::presetButton(std::string_view name) const
{
    const auto it = m_presets.find(name);
    return it == m_presets.end() ? nullptr : it->second;
}

}  // namespace fdp
