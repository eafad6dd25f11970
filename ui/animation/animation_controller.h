#pragma once
// Plays the document's clips: the current clip (or the rest pose), the time, play/pause and looping.
// The clip and time live here, on the GUI thread; the frames are evaluated by a PoseWorker on its own
// thread, asked for whenever the clip or the time changes (requests coalesce: latest wins), and
// poseChanged() says a newer frame has arrived. Playback is driven by a QTimer and measured with a
// QElapsedTimer, so a slow frame advances the clip by the time that really passed (times the playback
// speed), not by a fixed step. Frames: the clip's frame rate is core's deriveClipFrameRate (glTF has none);
// stepping moves by whole frames of it.

#include "core/animation/clip_frame_rate.h"
#include "ui/animation/pose_worker.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace rigscope::ui {

class CharacterDocument;

class AnimationController final : public QObject {
    Q_OBJECT
public:
    // `document` must outlive the controller.
    explicit AnimationController(CharacterDocument& document, QObject* parent = nullptr);

    // The latest evaluated frame of the open character, or null (none yet, or still of the previous
    // character). It may trail the requested clip and time by a frame while the worker catches up.
    const EvaluatedFrame* frame() const;
    // The open character's evaluation data, or null.
    const CharacterEvaluation* evaluation() const;
    // Processes events until the frame of the current clip and time has arrived (tests, screenshots).
    // False after `timeoutMs` milliseconds.
    bool waitForFrame(int timeoutMs = 30000);
    int clip() const { return m_clip; }   // -1: the rest pose
    const Clip* currentClip() const;      // nullptr for the rest pose
    float time() const { return m_time; } // seconds
    float duration() const;               // of the current clip; 0 for the rest pose
    bool isPlaying() const { return m_timer.isActive(); }
    bool isLooping() const { return m_looping; }
    // A/B playback: the reduced clips (a keyframe reduction of the open character's clips, same order and
    // targets) and whether the reduction plays instead of the original.
    const std::shared_ptr<const Character>& reducedClips() const { return m_reduced; }
    bool playsReduced() const { return m_playReduced; }

    // The current clip's frame rate (the fallback, not derived, for the rest pose), its frame at time(),
    // and its last frame.
    const ClipFrameRate& frameRate() const { return m_frameRate; }
    int currentFrame() const { return m_frameRate.frameAt(m_time); }
    int lastFrame() const { return m_frameRate.lastFrame(duration()); }
    // Playback speed factor (1: real time).
    double speed() const { return m_speed; }

public Q_SLOTS:
    void setClip(int clip);      // -1 or out of range: the rest pose (and playback stops)
    void setTime(float seconds); // clamped to [0, duration]
    void play();
    void pause();
    void togglePlaying();
    void setLooping(bool looping);
    // Advances the time by `seconds` as playback does (wrapping when looping, stopping at the end otherwise).
    void advance(float seconds);
    // Sets the reduction of `of`'s clips (ignored unless `of` is the open character; null clears it). Each
    // frame then carries the joint error between the clip and its reduction.
    void setReducedClips(OpenedCharacterPtr of, std::shared_ptr<const Character> reduced);
    // Poses the reduced clip instead of the original while one is set.
    void setPlayReduced(bool on);

    // What a playback tick does after `realSeconds` of real time: advance(realSeconds * speed()).
    void advancePlayback(float realSeconds);
    // Pauses and moves `frames` whole frames from the current one (negative: back), clamped to the first and
    // last frame (no wrapping, even when looping).
    void stepFrames(int frames);
    // Playback speed factor, > 0 (non-positive or non-finite values are ignored).
    void setSpeed(double speed);

Q_SIGNALS:
    void poseRebuilt(); // a new character: views rebuild what they keep per character
    void poseChanged(); // a newer frame arrived (frame())
    void clipChanged(int clip);
    void timeChanged(float seconds);
    void playingChanged(bool playing);
    void speedChanged(double speed);

private:
    void characterChanged();
    void evaluate();
    void tick();

    CharacterDocument& m_document;
    PoseWorker* m_worker;
    int m_clip = -1;
    float m_time = 0.0f;
    bool m_looping = true;
    std::shared_ptr<const Character> m_reduced; // of the open character, or null
    bool m_playReduced = false;

    double m_speed = 1.0;
    ClipFrameRate m_frameRate;
    QTimer m_timer;
    QElapsedTimer m_clock;
};

} // namespace rigscope::ui
