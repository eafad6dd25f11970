#include "core/io/parse_failure.h"

#include "core/common/printable_text.h"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace rigscope::io {

namespace {

using Json = nlohmann::json;

// tinygltf's parse order (LoadFromString), with the sizes it reached.
struct ParsedArray {
    const char* name;
    std::size_t parsed;
};

std::string failingPlace(const Json& root, const tinygltf::Model& m)
{
    const ParsedArray arrays[] = {{"buffers", m.buffers.size()},     {"bufferViews", m.bufferViews.size()},
                                  {"accessors", m.accessors.size()}, {"meshes", m.meshes.size()},
                                  {"nodes", m.nodes.size()},         {"scenes", m.scenes.size()},
                                  {"materials", m.materials.size()}, {"images", m.images.size()},
                                  {"textures", m.textures.size()},   {"animations", m.animations.size()},
                                  {"skins", m.skins.size()},         {"samplers", m.samplers.size()},
                                  {"cameras", m.cameras.size()}};
    for (const ParsedArray& array : arrays) {
        const auto it = root.find(array.name);
        if (it != root.end() && it->is_array() && array.parsed < it->size())
            return std::string(array.name) + "[" + std::to_string(array.parsed) + "]";
    }
    return {};
}

int base64Value(char c)
{
    if (c >= 'A' && c <= 'Z')
        return c - 'A';
    if (c >= 'a' && c <= 'z')
        return c - 'a' + 26;
    if (c >= '0' && c <= '9')
        return c - '0' + 52;
    if (c == '+' || c == '/')
        return 62;
    return -1;
}

// Why a buffer's data URI did not decode, as far as can be told without tinygltf's internals.
std::string dataUriProblem(const Json& buffer)
{
    const auto uri = buffer.find("uri");
    if (uri == buffer.end() || !uri->is_string())
        return "data URI does not decode";
    const std::string& text = uri->get_ref<const std::string&>();
    const std::size_t comma = text.find(',');
    static const char* const kPrefixes[] = {"data:application/octet-stream;base64,",
                                            "data:application/gltf-buffer;base64,"};
    bool knownPrefix = false;
    for (const char* prefix : kPrefixes)
        knownPrefix = knownPrefix || text.compare(0, std::string_view(prefix).size(), prefix) == 0;
    if (comma == std::string::npos || !knownPrefix)
        return "data URI is not 'data:application/octet-stream;base64,' or 'data:application/gltf-buffer;base64,'";
    std::size_t symbols = 0, padding = 0;
    for (std::size_t i = comma + 1; i < text.size(); ++i) {
        if (text[i] == '=' && padding < 2) {
            ++padding;
            continue;
        }
        if (padding > 0 || base64Value(text[i]) < 0)
            return "data URI has a character that is not base64 at offset " + std::to_string(i);
        ++symbols;
    }
    const std::uint64_t decoded = symbols * 3 / 4;
    const auto length = buffer.find("byteLength");
    if (length != buffer.end() && length->is_number_unsigned() && length->get<std::uint64_t>() != decoded)
        return "data URI decodes to " + std::to_string(decoded) + " bytes, byteLength says " +
               std::to_string(length->get<std::uint64_t>());
    return "data URI does not decode as base64";
}

// tinygltf's first line, without data URIs (a buffer's can be megabytes) and bounded.
std::string tidyFirstLine(const std::string& err)
{
    std::string line = err.substr(0, err.find('\n'));
    for (std::size_t at = line.find("data:"); at != std::string::npos; at = line.find("data:", at + 7)) {
        const std::size_t end = line.find_first_of(" \"'", at);
        line.replace(at, (end == std::string::npos ? line.size() : end) - at, "data:...");
    }
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '.'))
        line.pop_back();
    if (line.empty())
        return "tinygltf could not parse the file";
    return printableText(line, 300);
}

} // namespace

Error explainParseFailure(std::string_view json, const tinygltf::Model& partial, const std::string& err,
                          const SafeFsContext& fs)
{
    const Json root = Json::parse(json.begin(), json.end(), nullptr, /*allow_exceptions=*/false);
    // Before any array tinygltf checks the asset and the top level; those messages start with the quoted
    // property (or the root), and no element is to blame.
    std::string place;
    if (err.rfind("\"asset\"", 0) == 0 || err.find(" in Asset") != std::string::npos)
        place = "asset";
    else if (root.is_object() && err.rfind("\"", 0) != 0 && err.rfind("Root element", 0) != 0)
        place = failingPlace(root, partial);
    const bool external = err.rfind("File not found", 0) == 0 || err.rfind("File read error", 0) == 0;
    if (external && !fs.refusedUri.empty())
        return makeError(place, "uri '" + printableText(fs.refusedUri) + "' " + fs.lastRefusal);
    if (err.rfind("Failed to decode 'uri'", 0) == 0 && place.rfind("buffers[", 0) == 0) {
        const std::size_t index = partial.buffers.size();
        return makeError(place, dataUriProblem(root["buffers"][index]));
    }
    return makeError(place, tidyFirstLine(err));
}

std::vector<std::string> explainLoadWarnings(std::vector<std::string> warnings, const SafeFsContext& fs)
{
    static constexpr std::string_view kNotFound = "File not found : ";
    static constexpr std::string_view kImage = "Failed to load external 'uri' for image[";
    std::vector<std::string> explained;
    explained.reserve(warnings.size());
    for (std::size_t i = 0; i < warnings.size(); ++i) {
        const std::string& line = warnings[i];
        const auto refusal =
            line.rfind(kNotFound, 0) == 0 ? fs.refusals.find(line.substr(kNotFound.size())) : fs.refusals.end();
        if (refusal == fs.refusals.end()) {
            explained.push_back(std::move(warnings[i]));
            continue;
        }
        std::string place = "uri";
        if (i + 1 < warnings.size() && warnings[i + 1].rfind(kImage, 0) == 0) {
            const std::string& next = warnings[i + 1];
            const std::size_t end = next.find(']', kImage.size());
            if (end != std::string::npos)
                place = "images[" + next.substr(kImage.size(), end - kImage.size()) + "]: uri";
            ++i;
        }
        explained.push_back(place + " '" + printableText(refusal->first) + "' " + refusal->second +
                            "; the image is kept as a reference");
    }
    return explained;
}

} // namespace rigscope::io
