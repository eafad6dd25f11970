#include "core/io/image_embedding.h"

#include "core/io/json_preflight.h"
#include "core/io/special_file.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <map>
#include <memory>
#include <new>

namespace rigscope::io {

namespace {

bool startsWith(const std::vector<unsigned char>& bytes, std::size_t offset, std::string_view magic)
{
    return bytes.size() >= offset + magic.size() &&
           std::equal(magic.begin(), magic.end(), bytes.begin() + std::ptrdiff_t(offset),
                      [](char a, unsigned char b) { return static_cast<unsigned char>(a) == b; });
}

std::string mimeTypeOf(const tinygltf::Image& image)
{
    const std::vector<unsigned char>& bytes = image.image;
    if (startsWith(bytes, 0, "\x89PNG"))
        return "image/png";
    if (startsWith(bytes, 0, "\xFF\xD8\xFF"))
        return "image/jpeg";
    if (startsWith(bytes, 0, "RIFF") && startsWith(bytes, 8, "WEBP"))
        return "image/webp";
    if (startsWith(bytes, 0, "\xABKTX 20\xBB"))
        return "image/ktx2";
    const QString suffix = QFileInfo(QString::fromStdString(image.uri)).suffix().toLower();
    if (suffix == QLatin1String("png"))
        return "image/png";
    if (suffix == QLatin1String("jpg") || suffix == QLatin1String("jpeg"))
        return "image/jpeg";
    if (suffix == QLatin1String("webp"))
        return "image/webp";
    if (suffix == QLatin1String("ktx2"))
        return "image/ktx2";
    return image.mimeType.empty() ? std::string("application/octet-stream") : image.mimeType;
}

QString canonicalFolderOf(const std::string& path)
{
    return QFileInfo(QFileInfo(QString::fromStdString(path)).absolutePath()).canonicalFilePath();
}

std::string joined(const std::vector<std::string>& uris)
{
    std::string names;
    for (const std::string& uri : uris)
        names += (names.empty() ? "'" : ", '") + uri + "'";
    return names;
}

} // namespace

bool writtenToAnotherFolder(const std::string& source, const std::string& output)
{
    if (source.empty())
        return false;
    const QString from = canonicalFolderOf(source);
    return from.isEmpty() || from != canonicalFolderOf(output);
}

namespace {

struct ReadImage {
    std::shared_ptr<const std::vector<unsigned char>> bytes; // null when the file could not be read
    int bufferView = -1;                                      // .glb: the view holding them, once made
};

// The bytes of `uri` below `folder` (canonical), or null when the reader would not have read it either.
std::shared_ptr<const std::vector<unsigned char>> readBelow(const QString& folder, const std::string& uri,
                                                            std::uint64_t maxFileBytes, QString& canonical)
{
    const QFileInfo info(QDir(folder), QString::fromStdString(decodeUriPercent(uri)));
    canonical = info.canonicalFilePath();
    if (canonical.isEmpty() || !specialFileReason(canonical.toStdString()).empty() ||
        !(canonical.startsWith(folder + QLatin1Char('/'))) || std::uint64_t(info.size()) > maxFileBytes)
        return nullptr;
    QFile file(canonical);
    if (!file.open(QIODevice::ReadOnly))
        return nullptr;
    try {
        auto bytes = std::make_shared<std::vector<unsigned char>>(std::size_t(file.size()));
        if (!bytes->empty() && file.read(reinterpret_cast<char*>(bytes->data()), qint64(bytes->size())) != file.size())
            return nullptr;
        return bytes;
    } catch (const std::bad_alloc&) {
        return nullptr;
    }
}

} // namespace

ImageEmbedding embedExternalImages(tinygltf::Model& model, bool binary, const std::string& sourcePath,
                                   std::uint64_t maxFileBytes)
{
    ImageEmbedding embedding;
    const QString folder = canonicalFolderOf(sourcePath);
    std::map<QString, ReadImage> files; // by canonical path: each file read once
    for (tinygltf::Image& image : model.images) {
        if (image.uri.empty() || image.uri.rfind("data:", 0) == 0 || image.bufferView >= 0)
            continue;
        ReadImage* read = nullptr;
        ReadImage held;
        if (image.image.empty()) {
            QString canonical;
            std::shared_ptr<const std::vector<unsigned char>> bytes =
                folder.isEmpty() ? nullptr : readBelow(folder, image.uri, maxFileBytes, canonical);
            if (!canonical.isEmpty()) {
                auto found = files.find(canonical);
                if (found == files.end())
                    found = files.emplace(canonical, ReadImage{std::move(bytes), -1}).first;
                read = &found->second;
            }
        } else {
            held.bytes = std::make_shared<const std::vector<unsigned char>>(std::move(image.image));
            image.image.clear();
            read = &held;
        }
        if (!read || !read->bytes) {
            embedding.missing.push_back(image.uri);
            continue;
        }
        embedding.embedded.push_back(image.uri);
        image.image = *read->bytes; // for the mimeType, and in a .gltf for its data: URI (image_passthrough.h)
        image.mimeType = mimeTypeOf(image);
        image.uri.clear();
        if (!binary)
            continue;
        if (read->bufferView < 0) {
            if (model.buffers.empty())
                model.buffers.emplace_back();
            std::vector<unsigned char>& data = model.buffers[0].data;
            data.resize((data.size() + 3) & ~std::size_t(3), 0);
            tinygltf::BufferView view;
            view.buffer = 0;
            view.byteOffset = data.size();
            view.byteLength = read->bytes->size();
            data.insert(data.end(), read->bytes->begin(), read->bytes->end());
            read->bufferView = int(model.bufferViews.size());
            model.bufferViews.push_back(std::move(view));
        }
        image.bufferView = read->bufferView;
        image.image.clear();
    }
    return embedding;
}

std::vector<std::string> describeImageEmbedding(const ImageEmbedding& embedding)
{
    std::vector<std::string> findings;
    const std::size_t embedded = embedding.embedded.size();
    if (embedded > 0)
        findings.push_back("embedded " + std::to_string(embedded) + (embedded == 1 ? " image" : " images") +
                           " referenced by relative URI, as the output is in another folder than the input: " +
                           joined(embedding.embedded));
    if (!embedding.missing.empty())
        findings.push_back("not embedded, as not found when the input was read (the output refers to them and they "
                           "will not resolve beside it): " +
                           joined(embedding.missing));
    return findings;
}

} // namespace rigscope::io
