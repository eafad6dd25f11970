#include "core/output/atomic_write.h"

#include "core/output/input_protection.h"
#include "core/output/temporary_files.h"

#include <cerrno>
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

Result<void> writeFileAtomically(const std::string& path, std::string_view bytes, const WriteOptions& options)
{
    if (path.empty())
        return Error{path, {}, "cannot write: empty file name"};
    if (path.find('\0') != std::string::npos)
        return Error{path, {}, "cannot write: file name contains a NUL byte"};
    if (Result<void> allowed = checkOutputDestination(path, options.mayReplaceInput); !allowed)
        return allowed;

    mode_t mode = defaultFileMode();
    struct stat entry {};
    if (::lstat(path.c_str(), &entry) == 0) {
        if (S_ISDIR(entry.st_mode))
            return Error{path, {}, "cannot write: is a directory"};
        if (S_ISREG(entry.st_mode))
            mode = entry.st_mode & 07777;
        else if (!S_ISLNK(entry.st_mode))
            return Error{path, {}, "cannot write: not a regular file"};
        // A symbolic link is replaced, not written through: its target may be anything, even another
        // program's file; the checked guard above already refused a link to an input.
    } else if (errno != ENOENT) {
        return systemError(path, "cannot write", errno);
    }

    Result<TemporaryFile> temporary = TemporaryFile::create(path);
    if (!temporary)
        return temporary.error();
    if (::fchmod(temporary->fd(), mode) != 0 || !writeAll(temporary->fd(), bytes))
        return systemError(path, "cannot write", errno);
    // Delayed allocation: on some filesystems a full disk is only reported by fsync or close.
    if (::fsync(temporary->fd()) != 0)
        return systemError(path, "cannot write", errno);
    if (const int error = temporary->closeFd(); error != 0)
        return systemError(path, "cannot write", error);
    if (::rename(temporary->path().c_str(), path.c_str()) != 0)
        return systemError(path, "cannot write", errno);
    temporary->keep();

    // The rename itself is durable only once the folder is synced; the file is complete either way, so a
    // folder that cannot be synced (some network filesystems) is not an error.
    const int folder = ::open(folderOf(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (folder >= 0) {
        ::fsync(folder);
        ::close(folder);
    }
    return {};
}

} // namespace rigscope
