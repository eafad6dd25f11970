#include "ui/animation/pose_worker.h"

#include <QMetaObject>

#include <optional>

namespace rigscope::ui {

PoseWorker::PoseWorker(QObject* parent)
    : QObject(parent), m_ready(std::make_unique<EvaluatedFrame>()), m_front(std::make_unique<EvaluatedFrame>()),
      m_thread([this](std::stop_token stop) { run(stop); })
{
}

PoseWorker::~PoseWorker()
{
    m_thread.request_stop();
    m_wake.notify_all();
    m_thread.join();
}

std::uint64_t PoseWorker::request(OpenedCharacterPtr character, int clip, float time,
                                  std::shared_ptr<const Clip> reduced, bool playReduced)
{
    {
        const std::lock_guard lock(m_mutex);
        m_pending = Request{std::move(character), clip, time, ++m_lastRequest, std::move(reduced), playReduced};
        m_hasPending = true;
    }
    m_wake.notify_one();
    return m_lastRequest;
}

bool PoseWorker::isIdle() const
{
    const std::lock_guard lock(m_mutex);
    return !m_hasPending && !m_readyFresh && m_front->request == m_lastRequest;
}

void PoseWorker::run(std::stop_token stop)
{
    // Worker-owned: the back buffer and the evaluator of the character it was built for.
    auto back = std::make_unique<EvaluatedFrame>();
    OpenedCharacterPtr evaluatorCharacter;
    std::optional<FrameEvaluator> evaluator;
    std::optional<PoseComparison> comparison;
    for (;;) {
        Request next;
        {
            std::unique_lock lock(m_mutex);
            if (!m_wake.wait(lock, stop, [this] { return m_hasPending; }))
                return;
            next = std::move(m_pending);
            m_hasPending = false;
        }
        if (!next.character)
            continue;
        if (next.character != evaluatorCharacter) {
            FrameEvaluatorOptions options;
            options.normals = true;
            evaluator.emplace(next.character->evaluation, options);
            comparison.emplace(next.character->evaluation);
            evaluatorCharacter = next.character;
        }
        // A buffer last used for another character (or never) is sized again: the only allocation.
        if (back->character != next.character)
            back->frame = evaluator->makeFrame();
        const Character& character = next.character->character;
        const Clip* clip = next.clip >= 0 && std::size_t(next.clip) < character.clips.size()
                               ? &character.clips[std::size_t(next.clip)]
                               : nullptr;
        const Clip* reduced = clip ? next.reduced.get() : nullptr;
        back->reduced = reduced && next.playReduced;
        evaluator->evaluate(back->reduced ? reduced : clip, next.time, back->frame);
        back->maxJointError = reduced ? comparison->maxJointError(*clip, *reduced, next.time) : -1.0;
        back->character = next.character;
        back->clip = clip ? next.clip : -1;
        back->time = clip ? next.time : 0.0f;
        back->request = next.number;
        {
            const std::lock_guard lock(m_mutex);
            std::swap(back, m_ready);
            m_readyFresh = true;
        }
        if (!m_deliveryQueued.exchange(true))
            QMetaObject::invokeMethod(this, &PoseWorker::deliver, Qt::QueuedConnection);
    }
}

void PoseWorker::deliver()
{
    m_deliveryQueued = false;
    {
        const std::lock_guard lock(m_mutex);
        if (!m_readyFresh)
            return;
        std::swap(m_front, m_ready);
        m_readyFresh = false;
    }
    Q_EMIT frameReady();
}

} // namespace rigscope::ui
