#include "core/io/safe_fs.h"

#include "core/io/json_preflight.h"
#include "core/io/special_file.h"

#include <QFile>
#include <QFileInfo>

#include <nlohmann/json.hpp>

#include <new>

namespace rigscope::io {

namespace {

void recordRefusal(SafeFsContext& context, const std::string& path, const std::string& reason)
{
    const std::string prefix = context.folder + "/";
    if (path.compare(0, prefix.size(), prefix) != 0)
        return;
    context.refusedUri = path.substr(prefix.size());
    context.lastRefusal = reason;
    context.refusals[context.refusedUri] = reason;
}

std::string canonicalPath(const std::string& path)
{
    return QFileInfo(QString::fromStdString(path)).canonicalFilePath().toStdString();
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
    // A file several URIs name (32 images of one texture) is read once; each request gets its bytes.
    const std::string canonical = context->repeatedFiles.empty() ? std::string() : canonicalPath(path);
    const bool repeated = !canonical.empty() && context->repeatedFiles.count(canonical) > 0;
    if (repeated) {
        if (const auto cached = context->readOnce.find(canonical); cached != context->readOnce.end()) {
            try {
                out->assign(cached->second->begin(), cached->second->end());
            } catch (const std::bad_alloc&) {
                if (err)
                    *err += "out of memory";
                return false;
            }
            return true;
        }
    }
    if (context->onDiskRead)
        context->onDiskRead(path);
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
    if (repeated) {
        try {
            context->readOnce[canonical] = std::make_shared<const std::vector<unsigned char>>(*out);
        } catch (const std::bad_alloc&) {
            // Not kept: the next request reads the file again.
        }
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
    if (std::string special = specialFileReason(path); !special.empty())
        return special;
    const std::string canonical = info.canonicalFilePath().toStdString();
    if (!context.allowOutside && canonical.compare(0, context.folder.size() + 1, context.folder + "/") != 0)
        return info.isSymLink() ? "resolves outside the model's folder (a symbolic link)"
                                : "is outside the model's folder";
    if (std::uint64_t(info.size()) > context.maxBytes)
        return "is larger than the limit of " + std::to_string(context.maxBytes) + " bytes (" +
               std::to_string(info.size()) + " bytes)";
    return {};
}

void findRepeatedFiles(SafeFsContext& context, std::string_view json)
{
    const nlohmann::json root = nlohmann::json::parse(json.begin(), json.end(), nullptr, /*allow_exceptions=*/false);
    if (!root.is_object())
        return;
    std::map<std::string, int> named; // canonical path -> URIs naming it
    for (const char* array : {"buffers", "images"}) {
        const auto items = root.find(array);
        if (items == root.end() || !items->is_array())
            continue;
        for (const nlohmann::json& item : *items) {
            const auto uri = item.is_object() ? item.find("uri") : item.end();
            if (uri == item.end() || !uri->is_string())
                continue;
            const std::string& text = uri->get_ref<const std::string&>();
            if (text.rfind("data:", 0) == 0)
                continue;
            const std::string canonical = canonicalPath(context.folder + "/" + decodeUriPercent(text));
            if (!canonical.empty() && ++named[canonical] == 2)
                context.repeatedFiles.insert(canonical);
        }
    }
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
