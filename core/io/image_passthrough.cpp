#include "core/io/image_passthrough.h"

#include <QByteArray>

namespace rigscope::io {

bool keepEncodedImage(tinygltf::Image* image, int, std::string*, std::string*, int, int, const unsigned char* bytes,
                      int size, void*)
{
    // A bufferView image: `bytes` points into the buffer at a range tinygltf did not check (our preflight
    // did); nothing is copied, the bufferView itself is the image.
    if (image->bufferView >= 0)
        return true;
    // An external file: the uri is the image, written back as it was. Its bytes are not kept, so that 32
    // images naming one texture do not hold 32 copies of it (a writer that needs them reads the file).
    if (!image->uri.empty())
        return true;
    if (bytes != nullptr && size > 0)
        image->image.assign(bytes, bytes + size);
    return true;
}

bool writeImageAsRead(const std::string*, const std::string*, const tinygltf::Image* image, bool, std::string* outUri,
                      void*)
{
    if (!image->uri.empty()) {
        *outUri = image->uri; // external file: the reference is kept as it was, the file is not touched
        return true;
    }
    if (image->bufferView >= 0 || image->image.empty())
        return false; // tinygltf then writes bufferView + mimeType (or the empty uri) itself
    const QByteArray encoded =
        QByteArray::fromRawData(reinterpret_cast<const char*>(image->image.data()), qsizetype(image->image.size()))
            .toBase64();
    const std::string mime = image->mimeType.empty() ? std::string("application/octet-stream") : image->mimeType;
    *outUri = "data:" + mime + ";base64," + encoded.toStdString();
    return true;
}

} // namespace rigscope::io
