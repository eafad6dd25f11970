#pragma once
// Reading and writing glTF 2.0 files (.gltf with external or data-URI buffers, .glb) through tinygltf,
// with every hazard of Debian's tinygltf 2.7.0 handled before or around the call (see gltf_document.cpp).
// A GltfDocument is the file as tinygltf parsed it, kept so that exporters (optimized clips, mapping
// extras) can write back everything they did not change. tinygltf is only forward-declared here so
// that includers do not pay for its JSON headers.

#include "core/common/result.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace rigscope {

class ProtectedInput; // core/output/input_protection.h

struct ReadOptions {
    // External buffer URIs with "../" or absolute paths escape the model's folder; refused unless allowed.
    bool allowPathsOutsideFolder = false;
    // Any single file read (the model, an external buffer or image), in bytes. A file several URIs name is
    // one file: read once, counted once.
    std::uint64_t maxFileBytes = 2ull << 30;
    std::uint32_t maxJsonDepth = 512; // deeper JSON nesting is refused before parsing
    // Called with the path of each external file as it is read from disk (tests count reads); may be empty.
    std::function<void(const std::string& path)> onExternalFileRead;
};

// Owns one tinygltf::Model with value semantics: a copy is a deep copy (editing it never changes the
// original), a move is cheap. Reads through a const handle are const. Null only when default-constructed
// or moved from.
class GltfModel {
public:
    GltfModel();
    explicit GltfModel(const tinygltf::Model& model); // deep copy
    explicit GltfModel(tinygltf::Model&& model);
    GltfModel(const GltfModel& other);
    GltfModel& operator=(const GltfModel& other);
    GltfModel(GltfModel&& other) noexcept;
    GltfModel& operator=(GltfModel&& other) noexcept;
    ~GltfModel();

    tinygltf::Model* get() { return m_model.get(); }
    const tinygltf::Model* get() const { return m_model.get(); }
    tinygltf::Model* operator->() { return get(); }
    const tinygltf::Model* operator->() const { return get(); }
    tinygltf::Model& operator*() { return *m_model; }
    const tinygltf::Model& operator*() const { return *m_model; }
    explicit operator bool() const { return m_model != nullptr; }

private:
    std::unique_ptr<tinygltf::Model> m_model;
};

// The file as read: a value type (copies are independent; see GltfModel).
struct GltfDocument {
    std::string path;                  // as given by the caller
    GltfModel model;                   // never null in a successful Result
    std::vector<std::string> warnings; // what tinygltf warned about (e.g. an external image not found)
    // The files it was read from (the model, its external buffers and images), which no output may replace
    // while any copy of the document lives (core/output/input_protection.h). Null for a document made in memory.
    std::shared_ptr<const ProtectedInput> protection;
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

struct GltfWriteOptions {
    bool binary = false;         // GLB whatever the suffix (a .vrm); otherwise GLB only when `path` ends in .glb
    std::string mayReplaceInput; // WriteOptions::mayReplaceInput (core/output/atomic_write.h)
};

// Writes the document atomically through the one glTF writer (core/io/gltf_writer.h, which states the
// contract): binary when `path` ends in .glb (or options.binary), else JSON .gltf with embedded (data-URI)
// buffers. Written to another folder than document.path's, images referenced by relative URI are embedded
// (core/io/image_embedding.h), and `findings`, when given, gets one line saying which. Refuses a `path` that
// is an input or a file an input references (core/output/input_protection.h).
Result<void> writeGltfDocument(const GltfDocument& document, const std::string& path,
                               const GltfWriteOptions& options = {}, std::vector<std::string>* findings = nullptr);

} // namespace rigscope
