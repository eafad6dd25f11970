#pragma once
// The files no output may replace: every file an input consists of (a model, the external buffers and images
// it references, a mapping file read with --profile or Import Mapping), held in one process-wide registry that
// writeFileAtomically (core/output/atomic_write.h) consults before it writes anything.
//
// Why a registry and not a "protected files" argument of every writer:
//  - every writer of the CLI and the GUI ends in writeFileAtomically, so one check there guards them all,
//    present and future, and no exporter's signature can forget to pass the set along;
//  - the readers register what they read themselves (readGltfDocument the model and each external file the
//    parser opened, importMappingFile its file), so the set is exactly the files read, including the ones only
//    the parser knows (decoded URIs);
//  - a batch runs many inputs on worker threads, and no single call chain knows the other inputs of the run:
//    the batch registers them all before the first file starts.
// A registration lasts as long as its ProtectedInput object. A GltfDocument shares its own (copies of the
// document keep it alive), so the GUI protects the files of the character it has open, and stops when it is
// closed; the CLI keeps its documents until it exits.
//
// Files are told apart by identity (device and inode, after resolving symbolic links), so a symbolic link or
// a hard link to an input is the input. Thread-safe.

#include "core/common/result.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rigscope {

// Referenced: a file the parser read for the model that is not named by one of its buffer or image URIs.
enum class InputFileRole : std::uint8_t { Model, Buffer, Image, Referenced, Mapping };

struct FileIdentity {
    std::uint64_t device = 0;
    std::uint64_t inode = 0;
    bool operator==(const FileIdentity&) const = default;
};

// The identity of the file `path` names after resolving symbolic links; nothing when it does not exist.
std::optional<FileIdentity> identityOf(const std::string& path);

struct InputFile {
    FileIdentity identity;
    InputFileRole role = InputFileRole::Model;
    std::string name; // buffers and images: the URI as the model writes it; otherwise the path as given
};

Result<void> checkOutputDestination(const std::string& destination, const std::string& mayReplace);

// One input and its files, protected from every output while this object lives.
class ProtectedInput {
public:
    explicit ProtectedInput(std::string input); // `input`: the path as the user gave it, for messages
    ~ProtectedInput();
    ProtectedInput(const ProtectedInput&) = delete;
    ProtectedInput& operator=(const ProtectedInput&) = delete;

    // Adds the file at `path` (a file that does not exist is skipped: creating it replaces nothing). `name`
    // defaults to `path`.
    void add(InputFileRole role, const std::string& path, std::string name = {});

    const std::string& input() const { return m_input; }

private:
    friend Result<void> checkOutputDestination(const std::string& destination, const std::string& mayReplace);
    std::string m_input;
    std::vector<InputFile> m_files; // guarded by the registry's lock
};

using ProtectedInputPtr = std::shared_ptr<const ProtectedInput>;

// Registers `path` as an input of `role` by itself (a batch's inputs before they are read, a mapping file).
ProtectedInputPtr protectInputFile(const std::string& path, InputFileRole role = InputFileRole::Model);

// Whether `destination` may be written: an Error naming `destination` when the file it would replace (the
// destination itself, or what a symbolic link there resolves to) is a protected file, e.g. "refusing to write:
// it is the buffer 'x.bin' of the input 'model.gltf'". A destination that does not exist, or a symbolic link
// to nothing, replaces nothing and may be written. `mayReplace` names one input model the user asked to
// replace (optimize --force over its FILE): that model may be written over, never its buffers or images.
Result<void> checkOutputDestination(const std::string& destination, const std::string& mayReplace = {});

// True when writing `a` and `b` would replace the same directory entry: the same name in the same folder, the
// folders compared after resolving symbolic links (a destination's own link is replaced, not followed).
bool sameDestination(const std::string& a, const std::string& b);

} // namespace rigscope
