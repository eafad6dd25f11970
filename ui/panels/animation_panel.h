#pragma once
// Clip list and transport: pick a clip (or the rest pose), play/pause, loop, scrub. Drives an
// AnimationController and follows it (the slider moves while playing).

#include <QWidget>

class QCheckBox;
class QLabel;
class QPushButton;
class QSlider;
class QTableView;

namespace rigscope::ui {

class AnimationController;
class CharacterDocument;
class ClipListModel;

class AnimationPanel final : public QWidget {
    Q_OBJECT
public:
    // `document` and `controller` must outlive the panel.
    AnimationPanel(CharacterDocument& document, AnimationController& controller, QWidget* parent = nullptr);

    QTableView* clipView() const { return m_clips; }
    QSlider* timeSlider() const { return m_slider; }
    QPushButton* playButton() const { return m_play; }

private:
    void updateTime(float seconds);
    void updateClip(int clip);

    static constexpr int kSliderSteps = 1000;

    CharacterDocument& m_document;
    AnimationController& m_controller;
    ClipListModel* m_model;
    QTableView* m_clips;
    QPushButton* m_restPose;
    QPushButton* m_play;
    QCheckBox* m_loop;
    QSlider* m_slider;
    QLabel* m_timeLabel;
};

} // namespace rigscope::ui
