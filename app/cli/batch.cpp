#include "app/cli/batch.h"

#include "app/cli/batch_request.h"
#include "app/cli/cli_command.h"
#include "app/cli/cli_output.h"
#include "app/cli/command_streams.h"

#include "core/common/bundled_sample.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSet>
#include <QThread>

#include <algorithm>
#include <cerrno>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <new>
#include <thread>
#include <unistd.h>
#include <vector>

namespace rigscope::cli {

namespace {

const char* const kBatchHelp =
    "\n"
    "Batch options (several FILEs or folders, searched recursively for .gltf and .glb):\n"
    "  --jobs <N>          Run N files at a time (default: one per core).\n"
    "  --output-dir <DIR>  Write each file's outputs to DIR under the input's name; an output\n"
    "                      option then gives only the extension (e.g. .glb, .json).\n"
    "  --sample            Add the sample character installed with RigScope to the inputs.\n"
    "With --json a batch prints one JSON object per line, each with \"file\"; a file that fails\n"
    "gets \"error\" and \"exitCode\". The exit code is the highest of all files.\n";

struct FileResult {
    int exitCode = ExitOk;
    QByteArray out; // what the command printed; with --json, the file's JSON Lines line

    QByteArray err;
    bool done = false;
};

// A bar on stderr, redrawn in place; only on a terminal, so piped or redirected stderr stays clean.
class ProgressBar {
public:
    explicit ProgressBar(qsizetype total) : m_total(total), m_enabled(isatty(STDERR_FILENO) == 1 && total > 1) {}

    void show(qsizetype done)
    {
        if (!m_enabled)
            return;
        constexpr qsizetype width = 30;
        const qsizetype filled = done * width / m_total;
        std::fprintf(stderr, "\r[%s%s] %lld/%lld files", QByteArray(filled, '#').constData(),
                     QByteArray(width - filled, '.').constData(), static_cast<long long>(done),
                     static_cast<long long>(m_total));
        std::fflush(stderr);
        m_shown = true;
    }
    void clear()
    {
        if (m_shown)
            std::fputs("\r\033[K", stderr);
        m_shown = false;
    }

private:
    qsizetype m_total;
    bool m_enabled;
    bool m_shown = false;
};

// "rigscope-cli: a.glb: problem\n" -> "a.glb: problem"; several lines are joined.
QString errorMessage(const QByteArray& err)
{
    QStringList lines;
    for (QString line : QString::fromUtf8(err).split(QLatin1Char('\n'), Qt::SkipEmptyParts)) {
        if (line.startsWith(QLatin1String("rigscope-cli: ")))
            line.remove(0, 14);
        lines.append(line);
    }
    return lines.join(QStringLiteral("; "));
}

// One line of JSON Lines: the command's document, compacted, or the file's error.
QByteArray jsonLine(const BatchFile& file, const FileResult& result)
{
    QJsonObject object;
    if (result.exitCode == ExitOk) {
        QJsonParseError parseError;
        const QJsonDocument document = QJsonDocument::fromJson(result.out, &parseError);
        object = document.object();
    }
    if (object.isEmpty() || result.exitCode != ExitOk) {
        object = QJsonObject{{QStringLiteral("error"), errorMessage(result.err)},
                             {QStringLiteral("exitCode"), result.exitCode}};
    }
    if (!object.contains(QStringLiteral("file")))
        object.insert(QStringLiteral("file"), file.path);
    return QJsonDocument(object).toJson(QJsonDocument::Compact) + '\n';
}

FileResult runOne(const BatchCommand& command, const BatchFile& file)
{
    FileResult result;
    if (!file.problem.isEmpty()) {
        result.exitCode = ExitInvalidInput;
        result.err = QByteArrayLiteral("rigscope-cli: ") + file.problem.toUtf8() + '\n';
        return result;
    }
    CapturedOutput capture;
    try {
        result.exitCode = command.run(file.arguments);
    } catch (const std::bad_alloc&) {
        // A worker must not take the whole batch down: this file fails, the others go on.
        printError(QStringLiteral("%1: not enough memory to process this file").arg(file.path));
        result.exitCode = ExitInvalidInput;
    }
    result.out = capture.out();
    result.err = capture.err();
    return result;
}

// Runs every file on `jobs` threads and reports each result, in input order, as soon as it and all before
// it are done. Returns the worst exit code.
int runFiles(const BatchCommand& command, const QList<BatchFile>& files, int jobs, bool json)
{
    std::vector<FileResult> results(std::size_t(files.size()));
    std::mutex mutex;
    std::condition_variable finished;
    // Largest files first: with few files per core the batch ends when its longest file does, so
    // starting the long ones early keeps every core busy to the end. Reports stay in input order.
    std::vector<std::size_t> schedule(results.size());
    for (std::size_t i = 0; i < schedule.size(); ++i)
        schedule[i] = i;
    std::vector<qint64> sizes(results.size());
    for (std::size_t i = 0; i < sizes.size(); ++i)
        sizes[i] = QFileInfo(files[qsizetype(i)].path).size();
    std::stable_sort(schedule.begin(), schedule.end(),
                     [&](std::size_t a, std::size_t b) { return sizes[a] > sizes[b]; });
    std::size_t next = 0; // next entry of `schedule` to start, under `mutex`
    qsizetype doneCount = 0;

    auto work = [&] {
        for (;;) {
            std::size_t index;
            {
                const std::lock_guard lock(mutex);
                if (next >= results.size())
                    return;
                index = schedule[next++];
            }
            FileResult result = runOne(command, files[qsizetype(index)]);
            // On the worker: parsing and compacting a file's JSON (337 kB for RobotExpressive's optimize) on
            // the reporting thread serialised it behind the last file to finish.
            if (json)
                result.out = jsonLine(files[qsizetype(index)], result);
            result.done = true;
            {
                const std::lock_guard lock(mutex);
                results[index] = std::move(result);
                ++doneCount;
            }
            finished.notify_one();
        }
    };
    std::vector<std::thread> workers;
    const int threads = std::clamp(jobs, 1, int(files.size()));
    for (int i = 0; i < threads; ++i)
        workers.emplace_back(work);

    ProgressBar bar(files.size());
    QSet<QByteArray> usageErrors;
    int worst = ExitOk;
    std::size_t reported = 0;
    qsizetype shown = 0; // completions the bar shows
    while (reported < results.size()) {
        std::vector<FileResult> ready;
        qsizetype done = 0;
        {
            std::unique_lock lock(mutex);
            finished.wait(lock, [&] { return results[reported].done || doneCount != shown; });
            while (reported + ready.size() < results.size() && results[reported + ready.size()].done)
                ready.push_back(std::move(results[reported + ready.size()]));
            done = doneCount;
        }
        for (const FileResult& result : ready) {
            bar.clear();
            std::fwrite(result.out.constData(), 1, std::size_t(result.out.size()), stdout);
            std::fflush(stdout);
            // A usage error is usually the same for every file (an option the command refuses): once is enough.
            const bool repeated = result.exitCode == ExitUsage && usageErrors.contains(result.err);
            if (result.exitCode == ExitUsage)
                usageErrors.insert(result.err);
            if (!repeated)
                std::fwrite(result.err.constData(), 1, std::size_t(result.err.size()), stderr);
            worst = std::max(worst, result.exitCode);
            ++reported;
        }
        bar.show(done);
        shown = done;
    }
    for (std::thread& worker : workers)
        worker.join();
    bar.clear();
    if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
        printError(
            QStringLiteral("cannot write to standard output: %1").arg(QString::fromLocal8Bit(std::strerror(errno))));
        worst = std::max(worst, int(ExitFailure));
    }
    return worst;
}

} // namespace

int runBatchable(const BatchCommand& command, const QStringList& arguments, const QString& applicationDir,
                 const QString& dataDirFromBin)
{
    BatchRequest request;
    QStringList rest = arguments;
    const bool sample = rest.removeAll(QStringLiteral("--sample")) > 0;
    if (const int code = readBatchRequest(command, rest, request); code >= 0)
        return code;
    if (request.help) {
        const int code = command.run({QStringLiteral("--help")});
        std::fputs(kBatchHelp, stdout);
        return code;
    }
    if (sample) {
        const QString path = findBundledSample(applicationDir, dataDirFromBin);
        if (path.isEmpty()) {
            printError(QStringLiteral("%1: no sample character installed (looked in %2 and beside %3)")
                           .arg(command.name, QDir::cleanPath(applicationDir + QLatin1Char('/') + dataDirFromBin),
                                applicationDir));
            return ExitInvalidInput;
        }
        request.inputs.append(path);
    }
    // One file, nothing to name per file: the command as a single run has always behaved.
    if (request.inputs.size() <= 1 && request.outputDir.isEmpty() &&
        !(request.inputs.size() == 1 && QFileInfo(request.inputs.front()).isDir()))
        return command.run(request.inputs.isEmpty() ? request.commandOptions : singleRunArguments(request));

    QList<BatchFile> files;
    std::vector<ProtectedInputPtr> protectedInputs;
    if (const int code = planBatch(command, request, files, protectedInputs); code >= 0)
        return code;
    const int jobs = request.jobs > 0 ? request.jobs : QThread::idealThreadCount();
    return runFiles(command, files, jobs, request.json);
}

} // namespace rigscope::cli
