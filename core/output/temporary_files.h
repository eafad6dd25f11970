#pragma once
// The temporary files of writes in flight, and their removal when the process is told to stop.
//
// writeFileAtomically writes into `.NAME.rigscope-XXXXXX` beside the destination NAME (the name is cut short
// when it would not fit in a file name) and renames it over NAME at the end. While it exists, the temporary
// file's path sits in a fixed table that a signal handler can read: installInterruptCleanup's handler removes
// every listed file and ends the process with exit code 1 (unlink and _exit only, both async-signal-safe).
// A file left by SIGKILL or the out-of-memory killer keeps that recognisable name, documented in the README.
//
// The table has room for more writes than the CLI's 1024 batch jobs; a write finding no free entry fails
// ("too many files being written at once") rather than leave a file nothing would remove.

#include "core/common/result.h"

#include <string>

namespace rigscope {

// A temporary file created beside a destination and listed in the table until it is released.
class TemporaryFile {
public:
    // Creates the file (mode 0600 until the caller changes it) for `destination`; the Error names
    // `destination` and says "cannot write: " and the system's reason.
    static Result<TemporaryFile> create(const std::string& destination);

    TemporaryFile(TemporaryFile&& other) noexcept;
    TemporaryFile& operator=(TemporaryFile&&) = delete;
    TemporaryFile(const TemporaryFile&) = delete;
    ~TemporaryFile(); // removes the file unless it was renamed into place (keep()), and leaves the table

    int fd() const { return m_fd; }
    const std::string& path() const { return m_path; }
    // Closes the descriptor; 0 or the errno of close().
    int closeFd();
    // The file was renamed over its destination: nothing to remove any more.
    void keep();

private:
    TemporaryFile(int fd, std::string path, int slot) : m_fd(fd), m_path(std::move(path)), m_slot(slot) {}
    int m_fd = -1; // open until closeFd() or destruction
    std::string m_path;
    int m_slot = -1;
    bool m_kept = false;
};

// The temporary name writeFileAtomically uses for `destination`, with XXXXXX for mkstemp.
std::string temporaryNameTemplate(const std::string& destination);

enum class PipeSignal : bool { Default, ExitQuietly };

// Installs handlers for SIGINT, SIGTERM and SIGHUP (and SIGPIPE with PipeSignal::ExitQuietly: a closed stdout
// pipe then ends the process with exit code 1 and no message) that remove the temporary files of the writes
// in flight and exit with code 1. SIGINT, SIGTERM or SIGHUP ignored when the process
// started (nohup, a background job) stays ignored. Call once,
// early in main().
void installInterruptCleanup(PipeSignal pipe);

} // namespace rigscope
