#include "core/io/special_file.h"

#include <sys/stat.h>

namespace rigscope::io {

std::string specialFileReason(const std::string& path)
{
    struct stat status {};
    if (::stat(path.c_str(), &status) != 0 || S_ISREG(status.st_mode))
        return {};
    if (S_ISDIR(status.st_mode))
        return "is a directory, not a file";
    if (S_ISFIFO(status.st_mode))
        return "is a FIFO, not a regular file";
    if (S_ISSOCK(status.st_mode))
        return "is a socket, not a regular file";
    return "is a device or other special file, not a regular file";
}

} // namespace rigscope::io
