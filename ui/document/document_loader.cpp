#include "ui/document/document_loader.h"

#include <QPointer>
#include <QtConcurrent/QtConcurrentRun>

namespace rigscope::ui {

struct DocumentLoader::Job {
    QString path;
    std::stop_source stop;
    QFutureWatcher<Result<OpenedFile>> watcher;
};

DocumentLoader::DocumentLoader(QObject* parent) : QObject(parent) {}

DocumentLoader::~DocumentLoader()
{
    // Workers must not outlive the watchers they report to.
    for (auto* list : {&m_stale}) {
        for (auto& job : *list) {
            job->stop.request_stop();
            job->watcher.waitForFinished();
        }
    }
    if (m_job) {
        m_job->stop.request_stop();
        m_job->watcher.waitForFinished();
    }
}

QString DocumentLoader::pendingPath() const
{
    return m_job ? m_job->path : QString();
}

void DocumentLoader::open(const QString& path, const MappingRequest& request)
{
    cancel();
    auto job = std::make_unique<Job>();
    job->path = path;
    Job* raw = job.get();
    connect(&raw->watcher, &QFutureWatcherBase::finished, this, [this, raw] { finish(raw); });
    const std::stop_token token = raw->stop.get_token();
    QPointer<DocumentLoader> self(this);
    const std::string file = path.toStdString();
    // Progress is posted to the GUI thread; the job pointer identifies stale reports, which are dropped.
    raw->watcher.setFuture(QtConcurrent::run([file, token, self, raw, path, request] {
        return openCharacterFile(
            file, token,
            [&](int stage, const char* what) {
                const QString text = QString::fromUtf8(what);
                QMetaObject::invokeMethod(
                    self.data(),
                    [self, raw, path, stage, text] {
                        if (self && self->m_job.get() == raw)
                            Q_EMIT self->progress(path, stage, kOpenStages, text);
                    },
                    Qt::QueuedConnection);
            },
            request);
    }));
    m_job = std::move(job);
}

void DocumentLoader::cancel()
{
    if (!m_job)
        return;
    m_job->stop.request_stop();
    m_stale.push_back(std::move(m_job));
}

void DocumentLoader::finish(Job* job)
{
    const auto stale = std::find_if(m_stale.begin(), m_stale.end(), [job](const auto& j) { return j.get() == job; });
    if (stale != m_stale.end()) {
        const QString path = job->path;
        m_stale.erase(stale);
        Q_EMIT cancelled(path);
        return;
    }
    if (m_job.get() != job)
        return;
    std::unique_ptr<Job> done = std::move(m_job);
    Result<OpenedFile> result = done->watcher.result();
    if (result.ok())
        Q_EMIT opened(done->path, std::make_shared<OpenedFile>(std::move(result).value()));
    else
        Q_EMIT failed(done->path, result.error());
}

} // namespace rigscope::ui
