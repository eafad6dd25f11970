#pragma once
// Evaluates frames of the open character on a worker thread (core FrameEvaluator: pose, skinning with
// normals, boxes, exact spheres, fraction outside the bind box; with a reduced clip for A/B playback, core
// PoseComparison's joint error), so the GUI thread only uploads and paints.
//
// Requests coalesce: request() overwrites the pending one (latest wins), so scrubbing or a slow frame never
// queues work. Frames are triple-buffered: the worker writes one, the latest finished one waits in a
// second, and the GUI reads the third (frame()) until frameReady() hands it a newer one; no buffer is
// shared between threads and, once sized for a character, none is allocated again.

#include "core/evaluation/frame_evaluator.h"
#include "core/evaluation/pose_comparison.h"
#include "core/session/opened_character.h"

#include <QObject>

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

namespace rigscope::ui {

// One evaluated frame and what it is a frame of.
struct EvaluatedFrame {
    OpenedCharacterPtr character; // keeps the evaluation data alive while the frame is used
    int clip = -1;                // -1: the rest pose
    float time = 0.0f;
    std::uint64_t request = 0; // the request() it answers
    bool reduced = false;      // the pose is of the reduced clip (A/B), not the character's own
    double maxJointError = -1; // metres, world space: the largest joint distance between the character's clip and
                               // its reduction at this time; -1 when no reduction was given
    PosedFrame frame;
};

class PoseWorker final : public QObject {
    Q_OBJECT
public:
    explicit PoseWorker(QObject* parent = nullptr);
    ~PoseWorker() override; // stops and joins the thread

    // Asks for `clip` (-1: rest pose) of `character` at `time`. Returns the request number. With `reduced`
    // (a reduction of that clip, targeting the same nodes) the frame also gets the joint error between the
    // two, and with `playReduced` it poses the reduction instead of the clip.
    std::uint64_t request(OpenedCharacterPtr character, int clip, float time,
                          std::shared_ptr<const Clip> reduced = nullptr, bool playReduced = false);

    // The latest frame handed to the GUI thread, or null before the first. Valid until the next frameReady().
    const EvaluatedFrame* frame() const { return m_front && m_front->character ? m_front.get() : nullptr; }
    // True when the last request() has been evaluated and handed over.
    bool isIdle() const;

Q_SIGNALS:
    void frameReady();

private:
    struct Request {
        OpenedCharacterPtr character;
        int clip = -1;
        float time = 0.0f;
        std::uint64_t number = 0;
        std::shared_ptr<const Clip> reduced;
        bool playReduced = false;
    };
    void run(std::stop_token stop);
    void deliver();

    mutable std::mutex m_mutex;
    std::condition_variable_any m_wake;
    Request m_pending; // guarded by m_mutex
    bool m_hasPending = false;
    std::unique_ptr<EvaluatedFrame> m_ready; // guarded by m_mutex: finished, not yet handed over
    bool m_readyFresh = false;
    std::atomic<bool> m_deliveryQueued{false};
    std::uint64_t m_lastRequest = 0;         // GUI thread
    std::unique_ptr<EvaluatedFrame> m_front; // GUI thread
    std::jthread m_thread;                   // last: started after everything it uses
};

} // namespace rigscope::ui
