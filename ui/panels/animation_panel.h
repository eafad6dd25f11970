#pragma once
// Clip list and transport: pick a clip (or the rest pose), play/pause, loop, playback speed, scrub on a
// timeline with key ticks (the selected bone's keys when it has any in the clip, else every key of the
// clip: core's key times), the time and the frame ("frame 12 / 48 at 30 fps", the rate derived from the
// keys or assumed, said in the tooltip). Drives an AnimationController and follows it (the slider moves
// while playing).

#include <QWidget>

class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;
class QSlider;
class QTableView;

namespace rigscope::ui {

class AnimationController;
class CharacterDocument;
class ClipListModel;
class KeyTickSlider;

class AnimationPanel final : public QWidget {
    Q_OBJECT
public:
    // `document` and `controller` must outlive the panel.
    AnimationPanel(CharacterDocument& document, AnimationController& controller, QWidget* parent = nullptr);

    QTableView* clipView() const { return m_clips; }
    QSlider* timeSlider() const;
    KeyTickSlider* timeline() const { return m_slider; }
    QComboBox* speedBox() const { return m_speed; }
    QLabel* frameLabel() const { return m_frameLabel; }
    QPushButton* playButton() const { return m_play; }

private:
    void updateTime(float seconds);
    void updateClip(int clip);
    void updateKeyTicks();

    static constexpr int kSliderSteps = 1000;

    CharacterDocument& m_document;
    AnimationController& m_controller;
    ClipListModel* m_model;
    QTableView* m_clips;
    QPushButton* m_restPose;
    QPushButton* m_play;
    QCheckBox* m_loop;
    KeyTickSlider* m_slider;
    QLabel* m_timeLabel;
    QLabel* m_frameLabel;
    QComboBox* m_speed;
};

} // namespace rigscope::ui
