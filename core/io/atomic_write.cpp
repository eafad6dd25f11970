#include "core/io/atomic_write.h"

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace rigscope {

namespace {

Error systemError(const std::string& path, const char* step, int error)
{
    return Error{path, {}, std::string(step) + ": " + std::strerror(error)};
}

// The umask can only be read by setting it; this process does not write files from several threads while
// a new file is created, and the value is restored at once.
mode_t defaultFileMode()
{
    const mode_t mask = ::umask(022);
    ::umask(mask);
    return mode_t(0666) & ~mask;
}

bool writeAll(int fd, std::string_view bytes)
{
    const char* data = bytes.data();
    std::size_t left = bytes.size();
    while (left > 0) {
        // Chunks of at most 1 GiB: Linux writes at most about 2 GiB per call anyway.
        const ssize_t written = ::write(fd, data, left < (std::size_t(1) << 30) ? left : (std::size_t(1) << 30));
        if (written < 0) {
            if (errno == EINTR)
                continue;
            return false;
        }
        if (written == 0) {
            errno = ENOSPC; // a regular file that accepts nothing is full
            return false;
        }
        data += written;
        left -= std::size_t(written);
    }
    return true;
}

std::string folderOf(const std::string& file)
{
    const std::size_t slash = file.rfind('/');
    if (slash == std::string::npos)
        return ".";
    return slash == 0 ? std::string("/") : file.substr(0, slash);
}

} // namespace

Result<void> writeFileAtomically(const std::string& path, std::string_view bytes)
{
    if (path.empty())
        return Error{path, {}, "cannot write: empty file name"};
    if (path.find('\0') != std::string::npos)
        return Error{path, {}, "cannot write: file name contains a NUL byte"};

    // Write through a symbolic link to its target, like QSaveFile: replacing the link itself would
    // silently detach the file the user pointed at.
    std::string target = path;
    mode_t mode = defaultFileMode();
    struct stat status {};
    if (::stat(path.c_str(), &status) == 0) {
        if (S_ISDIR(status.st_mode))
            return Error{path, {}, "cannot write: is a directory"};
        if (!S_ISREG(status.st_mode))
            return Error{path, {}, "cannot write: not a regular file"};
        mode = status.st_mode & 07777;
        struct stat linkStatus {};
        if (::lstat(path.c_str(), &linkStatus) == 0 && S_ISLNK(linkStatus.st_mode)) {
            char resolved[PATH_MAX];
            if (::realpath(path.c_str(), resolved) == nullptr)
                return systemError(path, "cannot write", errno);
            target = resolved;
        }
    } else if (errno != ENOENT) {
        return systemError(path, "cannot write", errno);
    }

    std::string temporary = target + ".XXXXXX";
    const int fd = ::mkstemp(temporary.data());
    if (fd < 0)
        return systemError(path, "cannot write", errno);
    auto fail = [&](const char* step, int error) {
        ::unlink(temporary.c_str());
        return systemError(path, step, error);
    };
    if (::fchmod(fd, mode) != 0) {
        const int error = errno;
        ::close(fd);
        return fail("cannot write", error);
    }
    if (!writeAll(fd, bytes)) {
        const int error = errno;
        ::close(fd);
        return fail("cannot write", error);
    }
    // Delayed allocation: on some filesystems a full disk is only reported by fsync or close.
    if (::fsync(fd) != 0) {
        const int error = errno;
        ::close(fd);
        return fail("cannot write", error);
    }
    if (::close(fd) != 0)
        return fail("cannot write", errno);
    if (::rename(temporary.c_str(), target.c_str()) != 0)
        return fail("cannot write", errno);

    // The rename itself is durable only once the folder is synced; the file is complete either way, so a
    // folder that cannot be synced (some network filesystems) is not an error.
    const int folder = ::open(folderOf(target).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (folder >= 0) {
        ::fsync(folder);
        ::close(folder);
    }
    return {};
}

} // namespace rigscope
