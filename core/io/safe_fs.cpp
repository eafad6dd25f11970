#include "core/io/safe_fs.h"

#include <QFile>
#include <QFileInfo>

#include <new>

#include <sys/stat.h>

namespace rigscope::io {

namespace {

void recordRefusal(SafeFsContext& context, const std::string& path, const std::string& reason)
{
    const std::string prefix = context.folder + "/";
    if (path.compare(0, prefix.size(), prefix) != 0)
        return;
    context.refusedUri = path.substr(prefix.size());
    context.lastRefusal = reason;
}

bool fileExists(const std::string& path, void* user)
{
    auto* context = static_cast<SafeFsContext*>(user);
    const std::string reason = refuseReason(*context, path);
    if (!reason.empty())
        recordRefusal(*context, path, reason);
    return reason.empty();
}

std::string expandFilePath(const std::string& path, void*)
{
    return path; // no ~ or $VAR expansion: URIs are file names, not shell words
}

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user)
{
    auto* context = static_cast<SafeFsContext*>(user);
    const std::string reason = refuseReason(*context, path);
    if (!reason.empty()) {
        recordRefusal(*context, path, reason);
        if (err)
            *err += reason;
        return false;
    }
    QFile file(QString::fromStdString(path));
    if (!file.open(QIODevice::ReadOnly)) {
        if (err)
            *err += "cannot open: " + file.errorString().toStdString();
        return false;
    }
    try {
        out->resize(std::size_t(file.size()));
    } catch (const std::bad_alloc&) {
        if (err)
            *err += "out of memory";
        return false;
    }
    const qint64 got = out->empty() ? 0 : file.read(reinterpret_cast<char*>(out->data()), qint64(out->size()));
    if (got != qint64(out->size())) {
        if (err)
            *err += "short read";
        return false;
    }
    context->filesRead.push_back(path);
    return true;
}

bool writeWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&, void*)
{
    if (err)
        *err += "tinygltf may not write files";
    return false;
}

} // namespace

std::string refuseReason(const SafeFsContext& context, const std::string& path)
{
    if (path.find('\0') != std::string::npos)
        return "file name contains a NUL byte";
    const QFileInfo info(QString::fromStdString(path));
    if (!info.exists())
        return info.isSymLink() ? "is a symbolic link to nothing" : "does not exist";
    if (info.isDir())
        return "is a directory, not a file";
    if (!info.isFile()) {
        struct stat status {};
        if (::stat(path.c_str(), &status) == 0 && S_ISFIFO(status.st_mode))
            return "is a FIFO, not a regular file";
        if (::stat(path.c_str(), &status) == 0 && S_ISSOCK(status.st_mode))
            return "is a socket, not a regular file";
        return "is a device or other special file, not a regular file";
    }
    const std::string canonical = info.canonicalFilePath().toStdString();
    if (!context.allowOutside && canonical.compare(0, context.folder.size() + 1, context.folder + "/") != 0)
        return info.isSymLink() ? "resolves outside the model's folder (a symbolic link)"
                                : "is outside the model's folder";
    if (std::uint64_t(info.size()) > context.maxBytes)
        return "is larger than the limit of " + std::to_string(context.maxBytes) + " bytes (" +
               std::to_string(info.size()) + " bytes)";
    return {};
}

tinygltf::FsCallbacks makeSafeFsCallbacks(SafeFsContext* context)
{
    tinygltf::FsCallbacks callbacks{};
    callbacks.FileExists = &fileExists;
    callbacks.ExpandFilePath = &expandFilePath;
    callbacks.ReadWholeFile = &readWholeFile;
    callbacks.WriteWholeFile = &writeWholeFile;
    callbacks.user_data = context;
    return callbacks;
}

} // namespace rigscope::io
