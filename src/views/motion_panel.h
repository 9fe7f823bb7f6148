#pragma once

#include "motion/motion_set.h"

#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

#include <map>
#include <string_view>

class QAbstractButton;
class QLabel;
class QPushButton;
class QSlider;
class QToolButton;

namespace fdp {

// The Motion panel (issue 18), for a dock: a slider per low-level FAP (3..68) in collapsible sections by group
// (jaw, lips, eyes, brows, cheeks, tongue, head, nose, ears), each over the FAP's range with its value shown
// (double-click resets it to 0); the 6 expressions and 14 visemes as presets; Play runs the test sequence
// (motion/expressions.h) at about 30 frames a second until its end or Stop; Neutral sets every FAP to 0. Disabled
// with a one-line reason while there is no motion. It holds the pose being edited and says when the artist
// changes it; it knows nothing of the model.
class MotionPanel : public QWidget {
    Q_OBJECT
public:
    explicit MotionPanel(QWidget* parent = nullptr);

    // Enables the controls, or disables them and shows `reason` ("Define at least 4 feature points ...").
    void setAvailable(bool available, const QString& reason = {});
    bool isAvailable() const { return m_available; }
    QString reason() const;

    const motion::Pose& pose() const { return m_pose; }
    // Shows `pose` on the sliders without emitting poseEdited.
    void setPose(const motion::Pose& pose);

    // Playback of the test sequence. playFrameAt shows the sequence at `seconds` from its start (the timer calls
    // it with the time since Play) and stops at the end.
    void play();
    void stop();
    bool isPlaying() const { return m_timer.isActive(); }
    void playFrameAt(float seconds);

    QSlider* slider(int fap) const;
    int sliderCount() const { return int(m_sliders.size()); }
    // The section header of a group ("Jaw"), a checkable button that folds the section.
    QToolButton* section(std::string_view group) const;
    QAbstractButton* presetButton(std::string_view name) const;
    QPushButton* playButton() const { return m_play; }
    QPushButton* stopButton() const { return m_stop; }
    QPushButton* neutralButton() const { return m_neutral; }

    // Narrow: the panel shares the left column with the surfaces and must not widen it; its sliders scroll.
    QSize sizeHint() const override { return {240, 480}; }
    QSize minimumSizeHint() const override { return {160, 200}; }

signals:
    // The artist moved a slider, chose a preset or Neutral, or a frame of Play was reached.
    void poseEdited(const fdp::motion::Pose& pose);
    void playingChanged(bool playing);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    QWidget* makeSliders();
    QWidget* makePresets();
    void edit(const motion::Pose& pose);
    void showValue(int fap);

    motion::Pose m_pose;
    bool m_available = false;
    bool m_updating = false;  // setPose is moving the sliders
    std::map<int, QSlider*> m_sliders;
    std::map<int, QLabel*> m_values;
    std::map<std::string, QToolButton*, std::less<>> m_sections;
    std::map<std::string, QAbstractButton*, std::less<>> m_presets;
    QLabel* m_reason;
    QWidget* m_controls;
    QPushButton* m_play;
    QPushButton* m_stop;
    QPushButton* m_neutral;
    QTimer m_timer;
    QElapsedTimer m_clock;
};

}  // namespace fdp
