#include "core/io/image_embedding.h"

#include <QDir>
#include <QFileInfo>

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

ImageEmbedding embedExternalImages(tinygltf::Model& model, bool binary)
{
    ImageEmbedding embedding;
    for (tinygltf::Image& image : model.images) {
        if (image.uri.empty() || image.uri.rfind("data:", 0) == 0 || image.bufferView >= 0)
            continue;
        if (image.image.empty()) {
            embedding.missing.push_back(image.uri);
            continue;
        }
        embedding.embedded.push_back(image.uri);
        image.mimeType = mimeTypeOf(image);
        image.uri.clear();
        if (!binary)
            continue; // written back as a data: URI of the same bytes (image_passthrough.h)
        if (model.buffers.empty())
            model.buffers.emplace_back();
        std::vector<unsigned char>& data = model.buffers[0].data;
        data.resize((data.size() + 3) & ~std::size_t(3), 0);
        tinygltf::BufferView view;
        view.buffer = 0;
        view.byteOffset = data.size();
        view.byteLength = image.image.size();
        data.insert(data.end(), image.image.begin(), image.image.end());
        image.bufferView = int(model.bufferViews.size());
        model.bufferViews.push_back(std::move(view));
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
