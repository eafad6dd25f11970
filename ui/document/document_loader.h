#pragma once
// Opens character files off the GUI thread (Qt Concurrent): read, import, build the evaluation data, map
// the bones. One file at a time: open() cancels the file being opened, whose result is then dropped, so
// the document is only ever replaced by the latest request, whole (never half-loaded). Progress and the
// outcome arrive as signals on the GUI thread.

#include "core/common/result.h"
#include "core/session/opened_character.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <memory>
#include <stop_token>

namespace rigscope::ui {

class DocumentLoader final : public QObject {
    Q_OBJECT
public:
    explicit DocumentLoader(QObject* parent = nullptr);
    ~DocumentLoader() override; // cancels and waits for the worker

    // Starts opening `path`, cancelling any open in progress.
    // `request` maps the opened character (on the worker, like everything else the open computes).
    void open(const QString& path, const MappingRequest& request = {});
    // Cancels the open in progress (cancelled() is emitted when its worker has stopped).
    void cancel();
    bool isBusy() const { return m_job != nullptr; }
    QString pendingPath() const;

Q_SIGNALS:
    void progress(const QString& path, int stage, int stages, const QString& what);
    void opened(const QString& path, std::shared_ptr<rigscope::OpenedFile> file);
    void failed(const QString& path, const rigscope::Error& error);
    void cancelled(const QString& path);

private:
    struct Job;
    void finish(Job* job);

    std::unique_ptr<Job> m_job;                // the request that counts (latest)
    std::vector<std::unique_ptr<Job>> m_stale; // cancelled requests whose workers are still running
};

} // namespace rigscope::ui
