#pragma once
// Reading and writing glTF 2.0 files (.gltf with external or data-URI buffers, .glb) through tinygltf,
// with every hazard of Debian's tinygltf 2.7.0 handled before or around the call (see gltf_document.cpp).
// A GltfDocument is the file as tinygltf parsed it, kept so that exporters (optimized clips, mapping
// extras) can write back everything they did not change. tinygltf is only forward-declared here so
// that includers do not pay for its JSON headers.

#include "core/common/result.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace rigscope {

struct ReadOptions {
    // External buffer URIs with "../" or absolute paths escape the model's folder; refused unless allowed.
    bool allowPathsOutsideFolder = false;
    std::uint64_t maxFileBytes = 2ull << 30; // any single file read (the model or an external buffer)
    std::uint32_t maxJsonDepth = 512;        // deeper JSON nesting is refused before parsing
};

struct GltfDocument {
    std::string path;                       // as given by the caller
    std::shared_ptr<tinygltf::Model> model; // never null in a successful Result
    std::vector<std::string> warnings;      // what tinygltf warned about (e.g. an external image not found)
};

// Reads and structurally checks a file (GLB chunk lengths, JSON depth, URIs, accessor/bufferView ranges).
// Never decodes images: see core/io/image_passthrough.h for what Image::image holds. Never throws: every
// tinygltf call is wrapped, and running out of memory is reported as an Error. Errors name the file and the place (e.g.
// "accessors[12]: range ends past bufferViews[3]").
Result<GltfDocument> readGltfDocument(const std::string& path, const ReadOptions& options = {});

// readGltfDocument on bytes already in memory (fuzzers, tests): `path` names the file in errors, and its
// folder is where external buffers are looked up. options.maxFileBytes applies to external files only.
Result<GltfDocument> parseGltfDocument(const std::string& path, const std::vector<unsigned char>& bytes,
                                       const ReadOptions& options = {});

// The bytes of the document as a GLB (binary) or as JSON .gltf with embedded (data-URI) buffers. Images are
// written as they were read (never re-encoded). Errors have no file (the caller names the destination).
Result<std::string> serializeGltfDocument(const GltfDocument& document, bool binary);

// serializeGltfDocument (binary when `path` ends in .glb) written with writeFileAtomically
// (core/io/atomic_write.h): on failure the destination is untouched and the error says the system's reason.
Result<void> writeGltfDocument(const GltfDocument& document, const std::string& path);

} // namespace rigscope
