#include "ui/panels/animation_panel.h"

#include "ui/animation/animation_controller.h"
#include "ui/document/character_document.h"
#include "core/animation/sample_times.h"
#include "ui/models/clip_list_model.h"
#include "ui/widgets/key_tick_slider.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QTableView>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace rigscope::ui {

AnimationPanel::AnimationPanel(CharacterDocument& document, AnimationController& controller, QWidget* parent)
    : QWidget(parent), m_document(document), m_controller(controller)
{
    m_model = new ClipListModel(document, this);
    m_clips = new QTableView(this);
    m_clips->setModel(m_model);
    m_clips->setSelectionMode(QAbstractItemView::SingleSelection);
    m_clips->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_clips->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_clips->verticalHeader()->hide();
    m_clips->horizontalHeader()->setSectionResizeMode(ClipListModel::NameColumn, QHeaderView::Stretch);

    m_restPose = new QPushButton(tr("Rest pose"), this);
    m_play = new QPushButton(tr("Play"), this);
    m_play->setToolTip(tr("Play / pause (Space)"));
    m_loop = new QCheckBox(tr("Loop"), this);
    m_loop->setChecked(controller.isLooping());
    m_slider = new KeyTickSlider(this);
    m_slider->setRange(0, kSliderSteps);
    m_slider->setToolTip(
        tr("Scrub; ticks mark key times (the selected bone's, else the clip's). , and . step a frame"));
    // Fixed sizes: a label whose size can change asks the whole window to lay out again at every new
    // text, which during playback cost the GUI thread 36-42 ms a frame (bench_gui_stalls, "play").
    m_timeLabel = new QLabel(this);
    m_timeLabel->setFixedSize(
        std::max(110, m_timeLabel->fontMetrics().horizontalAdvance(QStringLiteral("0000.00 / 0000.00 s")) + 8),
        m_timeLabel->sizeHint().height());
    m_frameLabel = new QLabel(this);
    m_frameLabel->setFixedSize(
        m_frameLabel->fontMetrics().horizontalAdvance(QStringLiteral("frame 00000 / 00000 at 000.00 fps")) + 8,
        m_frameLabel->sizeHint().height());
    m_speed = new QComboBox(this);
    m_speed->setToolTip(tr("Playback speed"));
    for (const double speed : {0.25, 0.5, 1.0, 2.0})
        m_speed->addItem(QStringLiteral("%1x").arg(speed), speed);
    m_speed->setCurrentIndex(m_speed->findData(controller.speed()));

    auto* transport = new QHBoxLayout;
    transport->addWidget(m_restPose);
    transport->addWidget(m_play);
    transport->addWidget(m_loop);
    transport->addWidget(m_speed);
    transport->addWidget(m_slider, 1);
    transport->addWidget(m_timeLabel);
    transport->addWidget(m_frameLabel);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(m_clips, 1);
    layout->addLayout(transport);

    connect(m_clips->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex& current) { m_controller.setClip(current.isValid() ? current.row() : -1); });
    connect(m_restPose, &QPushButton::clicked, this, [this] { m_controller.setClip(-1); });
    connect(m_play, &QPushButton::clicked, &m_controller, &AnimationController::togglePlaying);
    connect(m_loop, &QCheckBox::toggled, &m_controller, &AnimationController::setLooping);
    connect(m_slider, &QSlider::valueChanged, this,
            [this](int value) { m_controller.setTime(m_controller.duration() * float(value) / float(kSliderSteps)); });
    connect(&m_controller, &AnimationController::timeChanged, this, &AnimationPanel::updateTime);
    connect(&m_controller, &AnimationController::clipChanged, this, &AnimationPanel::updateClip);
    connect(m_speed, &QComboBox::currentIndexChanged, this,
            [this](int index) { m_controller.setSpeed(m_speed->itemData(index).toDouble()); });
    connect(&m_controller, &AnimationController::speedChanged, this, [this](double speed) {
        const QSignalBlocker blocker(m_speed);
        m_speed->setCurrentIndex(m_speed->findData(speed));
    });
    connect(&m_document, &CharacterDocument::selectedJointChanged, this, &AnimationPanel::updateKeyTicks);
    connect(&m_controller, &AnimationController::playingChanged, this,
            [this](bool playing) { m_play->setText(playing ? tr("Pause") : tr("Play")); });
    updateClip(m_controller.clip());
}

void AnimationPanel::updateTime(float seconds)
{
    const float duration = m_controller.duration();
    {
        const QSignalBlocker blocker(m_slider); // the controller is already at this time
        m_slider->setValue(duration > 0.0f ? int(std::lround(seconds / duration * kSliderSteps)) : 0);
    }
    m_timeLabel->setText(tr("%1 / %2 s").arg(double(seconds), 0, 'f', 2).arg(double(duration), 0, 'f', 2));
    if (!m_controller.currentClip()) {
        m_frameLabel->clear();
        return;
    }
    const ClipFrameRate& rate = m_controller.frameRate();
    m_frameLabel->setText(tr("frame %1 / %2 at %3 fps")
                              .arg(m_controller.currentFrame())
                              .arg(m_controller.lastFrame())
                              .arg(rate.fps, 0, 'g', 4));
}

QSlider* AnimationPanel::timeSlider() const
{
    return m_slider;
}

void AnimationPanel::updateKeyTicks()
{
    const Clip* clip = m_controller.currentClip();
    const float duration = m_controller.duration();
    std::vector<float> fractions;
    if (clip && duration > 0.0f) {
        std::vector<float> times = nodeKeyTimes(*clip, m_document.nodeOfJoint(m_document.selectedJoint()));
        if (times.empty())
            times = clipKeyTimes(*clip);
        fractions.reserve(times.size());
        for (const float t : times)
            fractions.push_back(t / duration);
    }
    m_slider->setKeyFractions(std::move(fractions));
}

void AnimationPanel::updateClip(int clip)
{
    const bool hasClip = clip >= 0;
    m_play->setEnabled(hasClip);
    m_slider->setEnabled(hasClip);
    m_restPose->setEnabled(hasClip);
    // Follow clip changes made elsewhere (tests, a new character) without re-entering the controller.
    const QModelIndex row = hasClip ? m_model->index(clip, 0) : QModelIndex();
    if (m_clips->selectionModel()->currentIndex().row() != row.row() || !row.isValid()) {
        const QSignalBlocker blocker(m_clips->selectionModel());
        if (row.isValid())
            m_clips->selectionModel()->setCurrentIndex(row,
                                                       QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
        else
            m_clips->selectionModel()->clear();
        m_clips->viewport()->update();
    }
    const ClipFrameRate& rate = m_controller.frameRate();
    m_frameLabel->setToolTip(
        !hasClip ? QString()
        : rate.derived
            ? tr("%1 fps, from the spacing of the clip's keys (%2 % of its key intervals); glTF stores "
                 "no frame rate")
                  .arg(rate.fps, 0, 'g', 4)
                  .arg(rate.dominantShare * 100.0, 0, 'f', 0)
            : tr("glTF stores no frame rate and this clip's keys show none: %1 fps assumed").arg(rate.fps, 0, 'g', 4));
    updateKeyTicks();
    updateTime(m_controller.time());
}

} // namespace rigscope::ui
