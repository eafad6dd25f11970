#include "ui/animation/animation_controller.h"

#include "ui/document/character_document.h"

#include <QCoreApplication>
#include <QElapsedTimer>

#include <algorithm>
#include <cmath>

namespace rigscope::ui {

AnimationController::AnimationController(CharacterDocument& document, QObject* parent)
    : QObject(parent), m_document(document), m_worker(new PoseWorker(this))
{
    connect(m_worker, &PoseWorker::frameReady, this, [this] {
        if (frame())
            Q_EMIT poseChanged();
    });
    m_timer.setInterval(16);
    m_timer.setTimerType(Qt::PreciseTimer);
    connect(&m_timer, &QTimer::timeout, this, &AnimationController::tick);
    connect(&m_document, &CharacterDocument::characterChanged, this, &AnimationController::characterChanged);
    if (m_document.hasCharacter())
        characterChanged();
}

const Clip* AnimationController::currentClip() const
{
    if (m_clip < 0 || !m_document.hasCharacter())
        return nullptr;
    return &m_document.character().clips[static_cast<std::size_t>(m_clip)];
}

float AnimationController::duration() const
{
    const Clip* clip = currentClip();
    return clip ? clip->duration() : 0.0f;
}

const EvaluatedFrame* AnimationController::frame() const
{
    const EvaluatedFrame* latest = m_worker->frame();
    return latest && latest->character == m_document.opened() ? latest : nullptr;
}

const CharacterEvaluation* AnimationController::evaluation() const
{
    return m_document.opened() ? &m_document.opened()->evaluation : nullptr;
}

bool AnimationController::waitForFrame(int timeoutMs)
{
    QElapsedTimer clock;
    clock.start();
    while (!(m_worker->isIdle() && frame())) {
        if (!m_document.hasCharacter() || clock.elapsed() > timeoutMs)
            return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    }
    return true;
}

void AnimationController::characterChanged()
{
    m_reduced.reset(); // a reduction of the previous character's clips
    pause();
    m_clip = -1;
    m_time = 0.0f;
    m_frameRate = ClipFrameRate{};
    Q_EMIT poseRebuilt();
    Q_EMIT clipChanged(-1);
    Q_EMIT timeChanged(0.0f);
    evaluate();
}

void AnimationController::setClip(int clip)
{
    const int count = m_document.hasCharacter() ? static_cast<int>(m_document.character().clips.size()) : 0;
    if (clip < 0 || clip >= count) {
        clip = -1;
        pause();
    }
    if (clip == m_clip)
        return;
    m_clip = clip;
    m_time = 0.0f;
    m_frameRate = currentClip() ? deriveClipFrameRate(*currentClip()) : ClipFrameRate{};
    evaluate();
    Q_EMIT clipChanged(m_clip);
    Q_EMIT timeChanged(m_time);
}

void AnimationController::setTime(float seconds)
{
    if (!std::isfinite(seconds))
        seconds = 0.0f;
    seconds = std::clamp(seconds, 0.0f, duration());
    if (seconds == m_time)
        return;
    m_time = seconds;
    evaluate();
    Q_EMIT timeChanged(m_time);
}

void AnimationController::play()
{
    if (!currentClip() || isPlaying())
        return;
    if (!m_looping && m_time >= duration())
        setTime(0.0f); // playing a finished clip starts it over
    m_clock.start();
    m_timer.start();
    Q_EMIT playingChanged(true);
}

void AnimationController::pause()
{
    if (!isPlaying())
        return;
    m_timer.stop();
    Q_EMIT playingChanged(false);
}

void AnimationController::togglePlaying()
{
    isPlaying() ? pause() : play();
}

void AnimationController::setLooping(bool looping)
{
    m_looping = looping;
}

void AnimationController::advance(float seconds)
{
    const float length = duration();
    if (!currentClip() || !(seconds > 0.0f))
        return;
    float next = m_time + seconds;
    if (next > length) {
        if (m_looping && length > 0.0f) {
            next = std::fmod(next, length);
        } else {
            next = length;
            pause();
        }
    }
    m_time = next;
    evaluate();
    Q_EMIT timeChanged(m_time);
}

void AnimationController::stepFrames(int frames)
{
    if (!currentClip())
        return;
    pause();
    const int frame = std::clamp(currentFrame() + frames, 0, lastFrame());
    setTime(std::min(m_frameRate.timeOf(frame), duration()));
}

void AnimationController::setSpeed(double speed)
{
    if (!(speed > 0.0) || !std::isfinite(speed) || speed == m_speed)
        return;
    m_speed = speed;
    Q_EMIT speedChanged(m_speed);
}

void AnimationController::advancePlayback(float realSeconds)
{
    advance(float(double(realSeconds) * m_speed));
}

void AnimationController::tick()
{
    advancePlayback(float(double(m_clock.restart()) / 1000.0));
}

void AnimationController::setReducedClips(OpenedCharacterPtr of, std::shared_ptr<const Character> reduced)
{
    if (!of || of != m_document.opened())
        reduced.reset();
    m_reduced = std::move(reduced);
    evaluate();
}

void AnimationController::setPlayReduced(bool on)
{
    if (on == m_playReduced)
        return;
    m_playReduced = on;
    evaluate();
}

void AnimationController::evaluate()
{
    if (!m_document.hasCharacter())
        return;
    std::shared_ptr<const Clip> reduced;
    if (m_reduced && m_clip >= 0 && std::size_t(m_clip) < m_reduced->clips.size())
        reduced = std::shared_ptr<const Clip>(m_reduced, &m_reduced->clips[std::size_t(m_clip)]); // shares ownership
    m_worker->request(m_document.opened(), m_clip, m_time, std::move(reduced), m_playReduced);
}

} // namespace rigscope::ui
