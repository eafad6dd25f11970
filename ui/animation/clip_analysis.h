#pragma once
// The clip-wide bounds of the current clip, off the GUI thread: the exact clip bounds (core
// computeClipBounds at the times rigscope-cli bounds samples by default, so the GUI and the CLI give the
// same numbers) and the per-frame series for the plot (core computeClipSeries at kSeriesSamples evenly
// spaced times), for every skinned mesh.
//
// One job per request on the global thread pool (QtConcurrent). A new request supersedes the running one:
// its stop token is requested (it ends within a frame) and its result, if it still arrives, is dropped;
// only the latest request's result is kept (latest wins). The GUI thread only reads the finished result.

#include "core/evaluation/clip_bounds.h"
#include "core/evaluation/clip_series.h"
#include "core/session/opened_character.h"

#include <QObject>

#include <cstdint>
#include <memory>
#include <stop_token>

namespace rigscope::ui {

struct ClipAnalysisResult {
    OpenedCharacterPtr character; // keeps the clip alive while the result is read
    int clip = -1;                // index into character->character.clips; -1: the rest pose
    ClipBounds bounds;            // at boundsSampleTimes(clip)
    ClipSeries series;            // at evenSampleTimes(duration, kSeriesSamples)
};

class ClipAnalysis final : public QObject {
    Q_OBJECT
public:
    static constexpr int kSeriesSamples = 200;

    explicit ClipAnalysis(QObject* parent = nullptr);
    ~ClipAnalysis() override; // requests the running job to stop (it keeps what it uses alive)

    // Starts analysing `clip` of `character` (-1 or null: nothing to analyse, the result is cleared).
    // Supersedes any running job. Asking again for what is running or shown changes nothing.
    void request(OpenedCharacterPtr character, int clip);
    // The latest request's result once finished, else null.
    const ClipAnalysisResult* result() const { return m_result.get(); }
    bool isBusy() const { return m_busy; }
    // What the last request() asked for.
    const OpenedCharacterPtr& requestedCharacter() const { return m_character; }
    int requestedClip() const { return m_clip; }
    // Processes events until the latest request finished (tests). False after `timeoutMs`.
    bool waitForResult(int timeoutMs = 30000);

Q_SIGNALS:
    void started();  // a new request is computing
    void finished(); // result() is the latest request's (or null when there was nothing to analyse)

private:
    OpenedCharacterPtr m_character;
    int m_clip = -1;
    std::uint64_t m_generation = 0;
    std::stop_source m_stop;
    bool m_busy = false;
    std::shared_ptr<const ClipAnalysisResult> m_result;
};

} // namespace rigscope::ui
