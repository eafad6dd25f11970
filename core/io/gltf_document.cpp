#include "core/io/gltf_document.h"

#include "core/common/printable_text.h"
#include "core/output/atomic_write.h"
#include "core/io/document_files.h"
#include "core/io/empty_objects.h"
#include "core/io/empty_values.h"
#include "core/io/glb_container.h"
#include "core/io/image_passthrough.h"
#include "core/io/json_guard.h"
#include "core/io/json_preflight.h"
#include "core/io/lenient_rules.h"
#include "core/io/parse_failure.h"
#include "core/io/safe_fs.h"
#include "core/io/special_file.h"
#include "core/io/structural_validation.h"
#include "core/io/untargeted_channels.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <tiny_gltf.h>

#include <memory>
#include <new>
#include <span>
#include <sstream>

namespace rigscope {

namespace {

Error fileError(const std::string& path, std::string place, std::string message)
{
    return Error{path, std::move(place), std::move(message)};
}

std::vector<std::string> splitLines(const std::string& text)
{
    std::vector<std::string> lines;
    std::istringstream stream(text);
    for (std::string line; std::getline(stream, line);)
        if (!line.empty())
            lines.push_back(line);
    return lines;
}

// A file's bytes, left uninitialised before the read: zeroing them first would touch every page twice.
struct FileBytes {
    std::unique_ptr<unsigned char[]> data;
    std::size_t size = 0;
    std::span<const unsigned char> span() const { return {data.get(), size}; }
};

Result<FileBytes> readModelFile(const std::string& path, const ReadOptions& options)
{
    const QFileInfo info(QString::fromStdString(path));
    if (path.find('\0') != std::string::npos)
        return fileError(path, {}, "file name contains a NUL byte");
    if (!info.exists())
        return fileError(path, {}, "no such file");
    if (std::string special = io::specialFileReason(path); !special.empty())
        return fileError(path, {}, std::move(special));
    if (std::uint64_t(info.size()) > options.maxFileBytes)
        return fileError(path, {},
                         "file of " + std::to_string(info.size()) + " bytes is larger than the limit of " +
                             std::to_string(options.maxFileBytes));
    if (info.size() == 0)
        return fileError(path, {}, "file is empty");
    QFile file(info.filePath());
    if (!file.open(QIODevice::ReadOnly))
        return fileError(path, {}, "cannot open: " + file.errorString().toStdString());
    FileBytes bytes{std::unique_ptr<unsigned char[]>(new unsigned char[std::size_t(info.size())]),
                    std::size_t(info.size())};
    if (file.read(reinterpret_cast<char*>(bytes.data.get()), qint64(bytes.size)) != qint64(bytes.size))
        return fileError(path, {}, "cannot read: " + file.errorString().toStdString());
    return bytes;
}

bool startsLikeJson(const unsigned char* data, std::size_t size)
{
    for (std::size_t i = 0; i < size; ++i) {
        const unsigned char c = data[i];
        if (c == ' ' || c == '\t' || c == '\r' || c == '\n')
            continue;
        if (i + 2 < size && c == 0xEF && data[i + 1] == 0xBB && data[i + 2] == 0xBF) {
            i += 2; // UTF-8 byte order mark
            continue;
        }
        return c == '{';
    }
    return false;
}

Result<GltfDocument> parse(const std::string& path, std::span<const unsigned char> bytes, const ReadOptions& options,
                           bool modelRead)
{
    const bool binary = io::hasGlbMagic(bytes.data(), bytes.size());
    std::string_view json;
    std::uint32_t glbLength = 0;
    long long binLength = -1;
    const unsigned char* binData = nullptr;
    if (binary) {
        Result<io::GlbLayout> layout = io::parseGlbLayout(bytes.data(), bytes.size());
        if (!layout)
            return fileError(path, layout.error().place, layout.error().message);
        glbLength = layout->declaredLength;
        binLength = layout->hasBin ? layout->binLength : 0;
        binData = layout->hasBin ? bytes.data() + layout->binOffset : nullptr;
        json = std::string_view(reinterpret_cast<const char*>(bytes.data()) + layout->jsonOffset, layout->jsonLength);
    } else {
        if (!startsLikeJson(bytes.data(), bytes.size()))
            return fileError(path, {}, "not a glTF file (neither GLB nor JSON)");
        if (bytes.size() > 0xFFFFFFFFull)
            return fileError(path, {}, "JSON text larger than 4 GiB");
        json = std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    }

    if (Result<void> r = io::checkJsonNesting(json, options.maxJsonDepth); !r)
        return fileError(path, r.error().place, r.error().message);
    if (Result<void> r = io::preflightGltfJson(json, {options.allowPathsOutsideFolder, binLength}); !r)
        return fileError(path, r.error().place, r.error().message);

    const QFileInfo info(QString::fromStdString(path));
    io::SafeFsContext fs;
    fs.folder = info.absoluteDir().canonicalPath().toStdString();
    fs.allowOutside = options.allowPathsOutsideFolder;
    fs.maxBytes = options.maxFileBytes;
    fs.onDiskRead = options.onExternalFileRead;
    io::findRepeatedFiles(fs, json);

    tinygltf::TinyGLTF loader;
    loader.SetFsCallbacks(io::makeSafeFsCallbacks(&fs));
    loader.SetImageLoader(&io::keepEncodedImage, nullptr);
    loader.SetStoreOriginalJSONForExtrasAndExtensions(true); // for io::restoreDroppedValues

    GltfDocument document;
    document.path = path;
    document.model = GltfModel(tinygltf::Model{});
    std::string err, warn;
    bool ok = false;
    try {
        if (binary)
            ok = loader.LoadBinaryFromMemory(document.model.get(), &err, &warn, bytes.data(), glbLength, fs.folder);
        else
            ok = loader.LoadASCIIFromString(document.model.get(), &err, &warn, json.data(),
                                            static_cast<unsigned int>(json.size()), fs.folder);
    } catch (const std::bad_alloc&) {
        return fileError(path, {}, "out of memory while parsing");
    } catch (const std::exception& e) {
        return fileError(path, {}, "parser failed: " + printableText(std::string_view(e.what())));
    } catch (...) {
        return fileError(path, {}, "parser failed");
    }
    if (!ok) {
        Error failure = io::explainParseFailure(json, *document.model, err, fs);
        failure.file = path;
        return failure;
    }
    if (io::droppedUntargetedChannels(err))
        io::restoreUntargetedChannels(*document.model, json);
    io::restoreDroppedValues(*document.model);
    document.warnings = io::explainLoadWarnings(splitLines(warn), fs);
    if (binary)
        io::acceptShortGlbBuffer(*document.model, binData, std::size_t(binLength > 0 ? binLength : 0),
                                 document.warnings);
    if (Result<void> r = io::validateGltfStructure(*document.model); !r)
        return fileError(path, r.error().place, r.error().message);
    document.protection = io::protectDocumentFiles(path, modelRead, *document.model, fs.folder, fs.filesRead);
    return document;
}

} // namespace

Result<GltfDocument> readGltfDocument(const std::string& path, const ReadOptions& options)
{
    try {
        Result<FileBytes> bytes = readModelFile(path, options);
        if (!bytes)
            return bytes.error();
        return parse(path, bytes->span(), options, true);
    } catch (const std::bad_alloc&) {
        return fileError(path, {}, "out of memory");
    } catch (const std::exception& e) {
        return fileError(path, {}, "unexpected failure: " + printableText(std::string_view(e.what())));
    }
}

Result<GltfDocument> parseGltfDocument(const std::string& path, const std::vector<unsigned char>& bytes,
                                       const ReadOptions& options)
{
    try {
        return parse(path, bytes, options, false);
    } catch (const std::bad_alloc&) {
        return fileError(path, {}, "out of memory");
    } catch (const std::exception& e) {
        return fileError(path, {}, "unexpected failure: " + printableText(std::string_view(e.what())));
    }
}

GltfModel::GltfModel() = default;
GltfModel::GltfModel(const tinygltf::Model& model) : m_model(std::make_unique<tinygltf::Model>(model)) {}
GltfModel::GltfModel(tinygltf::Model&& model) : m_model(std::make_unique<tinygltf::Model>(std::move(model))) {}
GltfModel::GltfModel(const GltfModel& other)
    : m_model(other.m_model ? std::make_unique<tinygltf::Model>(*other.m_model) : nullptr)
{
}
GltfModel& GltfModel::operator=(const GltfModel& other)
{
    if (this != &other)
        m_model = other.m_model ? std::make_unique<tinygltf::Model>(*other.m_model) : nullptr;
    return *this;
}
GltfModel::GltfModel(GltfModel&& other) noexcept = default;
GltfModel& GltfModel::operator=(GltfModel&& other) noexcept = default;
GltfModel::~GltfModel() = default;

} // namespace rigscope
