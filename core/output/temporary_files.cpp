#include "core/output/temporary_files.h"

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

namespace rigscope {

namespace {

constexpr int kSlots = 2048;
constexpr char kMarker[] = ".rigscope-XXXXXX";

enum SlotState : int { Free = 0, Claimed = 1, Listed = 2 };

// Untouched entries cost no memory: the table is zero pages until a write uses one.
struct Slot {
    std::atomic<int> state{Free};
    char path[PATH_MAX];
};
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<bool>::is_always_lock_free,
              "the signal handler may only use lock-free atomics");

Slot g_slots[kSlots];
// A write between creating its file and listing it (g_creating), and a handler that has begun (g_exiting):
// the handler waits until no creation is half done, and a creation that sees the handler started gives up, so
// every file created is either listed before the handler reads the table or never created.
std::atomic<int> g_creating{0};
std::atomic<bool> g_exiting{false};

void removeListedFilesAndExit(int)
{
    g_exiting.store(true);
    const timespec pause{0, 1000000};
    for (int i = 0; i < 2000 && g_creating.load() > 0; ++i)
        ::nanosleep(&pause, nullptr);
    for (Slot& slot : g_slots)
        if (slot.state.load() == Listed)
            ::unlink(slot.path);
    ::_exit(1);
}

sigset_t interruptSignals()
{
    sigset_t set;
    sigemptyset(&set);
    for (int signal : {SIGINT, SIGTERM, SIGHUP, SIGPIPE})
        sigaddset(&set, signal);
    return set;
}

Error systemError(const std::string& path, int error)
{
    return Error{path, {}, std::string("cannot write: ") + std::strerror(error)};
}

} // namespace

std::string temporaryNameTemplate(const std::string& destination)
{
    const std::size_t slash = destination.rfind('/');
    const std::string folder = slash == std::string::npos ? std::string() : destination.substr(0, slash + 1);
    std::string name = slash == std::string::npos ? destination : destination.substr(slash + 1);
    const std::size_t room = NAME_MAX - 1 - (sizeof(kMarker) - 1); // the leading dot and the marker
    if (name.size() > room)
        name.resize(room);
    return folder + "." + name + kMarker;
}

Result<TemporaryFile> TemporaryFile::create(const std::string& destination)
{
    std::string path = temporaryNameTemplate(destination);
    if (path.size() >= PATH_MAX)
        return systemError(destination, ENAMETOOLONG);

    // The handler must not run on this thread while it waits for this very creation.
    const sigset_t block = interruptSignals();
    sigset_t previous;
    ::pthread_sigmask(SIG_BLOCK, &block, &previous);
    g_creating.fetch_add(1);
    int slot = -1;
    int fd = -1;
    int error = 0;
    if (g_exiting.load()) {
        error = EINTR;
    } else {
        for (int i = 0; i < kSlots && slot < 0; ++i) {
            int expected = Free;
            if (g_slots[i].state.compare_exchange_strong(expected, Claimed))
                slot = i;
        }
        if (slot < 0) {
            error = EMFILE;
        } else {
            fd = ::mkostemp(path.data(), O_CLOEXEC);
            if (fd < 0) {
                error = errno;
                g_slots[slot].state.store(Free);
                slot = -1;
            } else {
                std::memcpy(g_slots[slot].path, path.c_str(), path.size() + 1);
                g_slots[slot].state.store(Listed);
            }
        }
    }
    g_creating.fetch_sub(1);
    ::pthread_sigmask(SIG_SETMASK, &previous, nullptr);
    if (error == EMFILE)
        return Error{destination, {}, "cannot write: too many files being written at once"};
    if (error != 0)
        return systemError(destination, error);
    return TemporaryFile(fd, std::move(path), slot);
}

TemporaryFile::TemporaryFile(TemporaryFile&& other) noexcept
    : m_fd(other.m_fd), m_path(std::move(other.m_path)), m_slot(other.m_slot), m_kept(other.m_kept)
{
    other.m_fd = -1;
    other.m_slot = -1;
}

TemporaryFile::~TemporaryFile()
{
    if (m_fd >= 0)
        ::close(m_fd);
    if (m_slot < 0)
        return;
    if (!m_kept)
        ::unlink(m_path.c_str());
    g_slots[m_slot].state.store(Free);
}

void TemporaryFile::keep()
{
    m_kept = true;
}

int TemporaryFile::closeFd()
{
    const int fd = m_fd;
    m_fd = -1;
    return ::close(fd) == 0 ? 0 : errno;
}

void installInterruptCleanup(PipeSignal pipe)
{
    struct sigaction action {};
    action.sa_handler = &removeListedFilesAndExit;
    action.sa_mask = interruptSignals(); // one handler at a time on a thread
    for (int signal : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) {
        if (signal == SIGPIPE && pipe != PipeSignal::ExitQuietly)
            continue;
        struct sigaction current {};
        if (signal != SIGPIPE && ::sigaction(signal, nullptr, &current) == 0 && current.sa_handler == SIG_IGN)
            continue;
        ::sigaction(signal, &action, nullptr);
    }
}

} // namespace rigscope
