#pragma once
// The streams the subcommands write to. Normally stdout and stderr; while a batch runs one file on a
// worker thread, that thread's writes go to in-memory buffers instead, so files running in parallel never
// interleave their output and each file's output can be reported as one unit.

#include <QByteArray>

#include <cstdio>

namespace rigscope::cli {

// stdout, or the calling thread's capture buffer while a CapturedOutput is alive on it.
std::FILE* commandOut();
// stderr, or the calling thread's capture buffer while a CapturedOutput is alive on it.
std::FILE* commandErr();

// Redirects commandOut() and commandErr() of the constructing thread until destroyed (not nestable, not
// movable). If the in-memory stream cannot be created the thread keeps writing to the real streams.
class CapturedOutput {
public:
    CapturedOutput();
    ~CapturedOutput();
    CapturedOutput(const CapturedOutput&) = delete;
    CapturedOutput& operator=(const CapturedOutput&) = delete;

    // Everything written so far.
    QByteArray out() const;
    QByteArray err() const;

private:
    struct Buffer {
        std::FILE* stream = nullptr;
        char* data = nullptr;
        std::size_t size = 0;
    };
    static QByteArray contents(const Buffer& buffer);

    Buffer m_out;
    Buffer m_err;
};

} // namespace rigscope::cli
