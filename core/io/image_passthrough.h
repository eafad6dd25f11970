#pragma once
// Internal to core/io: images are never decoded. A rig tool needs no pixels, and not decoding removes two
// hazards at once: stb_image receiving an unchecked bufferView range, and decompression bombs.
//
// Convention while a model is in core: for an image stored in a bufferView, Image::image stays empty (the
// bytes are in the buffer); for an image given by an external file it stays empty too (Image::uri names
// the file, which the reader checked like a buffer's: it exists, is a regular file inside the folder and
// within the size limit); for a data: URI image, Image::image holds the ENCODED bytes (not pixels).
// width/height/component stay as the file said (usually 0/-1).
// On export, bufferView images keep their bufferView, external images keep their uri, and data: URI images
// are written back as a data: URI of the same bytes and mimeType.

#include <tiny_gltf.h>

namespace rigscope::io {

bool keepEncodedImage(tinygltf::Image* image, int imageIndex, std::string* err, std::string* warn, int reqWidth,
                      int reqHeight, const unsigned char* bytes, int size, void* user);

bool writeImageAsRead(const std::string* basePath, const std::string* fileName, const tinygltf::Image* image,
                      bool embedImages, std::string* outUri, void* user);

} // namespace rigscope::io
