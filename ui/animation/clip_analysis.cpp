#include "ui/animation/clip_analysis.h"

#include "core/animation/sample_times.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QtConcurrent/QtConcurrentRun>

namespace rigscope::ui {

using ResultPtr = std::shared_ptr<const ClipAnalysisResult>;

ClipAnalysis::ClipAnalysis(QObject* parent) : QObject(parent) {}

ClipAnalysis::~ClipAnalysis()
{
    m_stop.request_stop();
}

void ClipAnalysis::request(OpenedCharacterPtr character, int clip)
{
    if (!character || clip < 0 || std::size_t(clip) >= character->character.clips.size()) {
        character.reset();
        clip = -1;
    }
    if (character == m_character && clip == m_clip)
        return;
    m_stop.request_stop();
    m_stop = std::stop_source();
    m_character = character;
    m_clip = clip;
    m_result.reset();
    const std::uint64_t generation = ++m_generation;
    if (!character) {
        m_busy = false;
        Q_EMIT finished();
        return;
    }
    m_busy = true;
    Q_EMIT started();
    auto* watcher = new QFutureWatcher<ResultPtr>(this);
    connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher, generation] {
        watcher->deleteLater();
        if (generation != m_generation)
            return; // superseded: a newer request is running or done
        ResultPtr result = watcher->result();
        m_busy = false;
        m_result = result && !result->bounds.cancelled && !result->series.cancelled ? std::move(result) : nullptr;
        Q_EMIT finished();
    });
    watcher->setFuture(QtConcurrent::run([character, clip, stop = m_stop.get_token()]() -> ResultPtr {
        auto result = std::make_shared<ClipAnalysisResult>();
        result->character = character;
        result->clip = clip;
        const Clip* animation = &character->character.clips[std::size_t(clip)];
        const std::vector<float> times = boundsSampleTimes(animation);
        ClipBoundsOptions options;
        options.stop = stop;
        // Two workers: the GUI's pose worker and the open file's other jobs keep the rest of the machine.
        options.threads = 2;
        result->bounds = computeClipBounds(character->evaluation, {}, animation, times, options);
        if (result->bounds.cancelled)
            return result;
        const std::vector<float> plotted = evenSampleTimes(animation->duration(), kSeriesSamples);
        result->series = computeClipSeries(character->evaluation, {}, animation, plotted, stop);
        return result;
    }));
}

bool ClipAnalysis::waitForResult(int timeoutMs)
{
    QElapsedTimer clock;
    clock.start();
    while (m_busy) {
        if (clock.elapsed() > timeoutMs)
            return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    }
    return true;
}

} // namespace rigscope::ui
