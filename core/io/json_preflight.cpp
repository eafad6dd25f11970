#include "core/io/json_preflight.h"

#include "core/common/printable_text.h"
#include "core/io/json_failure_place.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <climits>
#include <cstdint>
#include <string>

namespace rigscope::io {

namespace {

using Json = nlohmann::json;

// Properties that tinygltf reads into an int: glTF ids and enums. All are >= 0 in the spec.
bool isIntProperty(std::string_view key)
{
    static constexpr std::string_view kKeys[] = {"bufferView", "buffer",        "indices",
                                                 "material",   "mesh",          "skin",
                                                 "camera",     "skeleton",      "inverseBindMatrices",
                                                 "sampler",    "input",         "output",
                                                 "node",       "source",        "index",
                                                 "texCoord",   "scene",         "byteStride",
                                                 "mode",       "componentType", "magFilter",
                                                 "minFilter",  "wrapS",         "wrapT",
                                                 "width",      "height",        "target"};
    for (std::string_view k : kKeys)
        if (k == key)
            return true;
    return false;
}

// Arrays whose elements are glTF ids.
bool isIdArray(std::string_view key)
{
    return key == "children" || key == "joints" || key == "nodes";
}

// A place in the JSON ("meshes[0].primitives[0].indices"), spelled out only when a check fails: the walk
// visits every value of the file, and building each one's place as a string was most of its cost.
struct Place {
    const Place* parent = nullptr; // null: the top level
    std::string_view key;          // a member's name, or empty for an array element
    std::size_t index = 0;         // an array element's index

    Place member(std::string_view name) const { return {this, name, 0}; }
    Place element(std::size_t i) const { return {this, {}, i}; }

    std::string text() const
    {
        if (!parent)
            return {};
        std::string s = parent->text();
        if (key.empty())
            return s + "[" + std::to_string(index) + "]";
        return s.empty() ? std::string(key) : s + "." + std::string(key);
    }
};

struct Walker {
    std::string error; // empty while everything is fine
    std::string place;

    bool fail(const Place& at, std::string message)
    {
        place = at.text();
        error = std::move(message);
        return false;
    }

    // Checks one number that must be an integer in [0, limit].
    bool checkInteger(const Json& v, const Place& at, std::uint64_t limit, const char* limitName)
    {
        if (v.is_number_unsigned()) {
            const std::uint64_t u = v.get<std::uint64_t>();
            if (u > limit)
                return fail(at, "value " + std::to_string(u) + " exceeds " + limitName);
            return true;
        }
        if (v.is_number_integer()) {
            const std::int64_t i = v.get<std::int64_t>();
            if (i < 0)
                return fail(at, "value " + std::to_string(i) + " is negative");
            if (std::uint64_t(i) > limit)
                return fail(at, "value " + std::to_string(i) + " exceeds " + limitName);
            return true;
        }
        if (v.is_number_float())
            return fail(at, "value " + v.dump() + " is not an integer");
        return true; // other types are tinygltf's to reject
    }

    bool walk(const Json& v, const Place& at, bool inSparse, bool idValues)
    {
        if (v.is_object()) {
            for (auto it = v.begin(); it != v.end(); ++it) {
                const std::string& key = it.key();
                if (key == "extras" || key == "extensions")
                    continue; // free-form data: depth is bounded already, values are not ours to judge
                const Place child = at.member(key);
                const Json& value = it.value();
                if (value.is_number()) {
                    bool ok = true;
                    if (idValues || isIntProperty(key))
                        ok = checkInteger(value, child, INT_MAX, "INT_MAX");
                    else if (key == "count" || key == "byteOffset")
                        ok = inSparse ? checkInteger(value, child, INT_MAX, "INT_MAX")
                                      : checkInteger(value, child, std::uint64_t(1) << 53, "2^53");
                    else if (key == "byteLength")
                        ok = checkInteger(value, child, std::uint64_t(1) << 53, "2^53");
                    if (!ok)
                        return false;
                    continue;
                }
                const bool attributeMap = key == "attributes";
                const bool targetsArray = key == "targets" && value.is_array();
                if (!walk(value, child, inSparse || key == "sparse", attributeMap))
                    return false;
                if (targetsArray) {
                    // morph targets: an array of attribute maps
                    for (std::size_t i = 0; i < value.size(); ++i)
                        if (!walk(value[i], child.element(i), inSparse, true))
                            return false;
                }
                if (isIdArray(key) && value.is_array()) {
                    for (std::size_t i = 0; i < value.size(); ++i)
                        if (value[i].is_number() && !checkInteger(value[i], child.element(i), INT_MAX, "INT_MAX"))
                            return false;
                }
            }
        } else if (v.is_array()) {
            for (std::size_t i = 0; i < v.size(); ++i)
                if (!walk(v[i], at.element(i), inSparse, false))
                    return false;
        }
        return true;
    }
};

int hexValue(char c)
{
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'a' && c <= 'f')
        return c - 'a' + 10;
    if (c >= 'A' && c <= 'F')
        return c - 'A' + 10;
    return -1;
}

bool isDataUri(std::string_view uri)
{
    return uri.substr(0, 5) == "data:";
}

// Why an external URI is refused, or empty when it may be opened.
std::string uriProblem(std::string_view uri, const PreflightOptions& options)
{
    const std::string decoded = decodeUriPercent(uri);
    for (unsigned char c : decoded)
        if (c < 0x20 || c == 0x7f)
            return "uri '" + printableText(uri) + "' decodes to a control byte";
    if (decoded.empty())
        return "uri is empty";
    const std::size_t colon = decoded.find(':');
    const std::size_t slash = decoded.find_first_of("/\\");
    if (colon != std::string::npos && (slash == std::string::npos || colon < slash))
        return "uri '" + printableText(uri) + "' has a scheme; only relative file names and data: URIs are read";
    if (options.allowPathsOutsideFolder)
        return {};
    if (decoded.front() == '/' || decoded.front() == '\\')
        return "uri '" + printableText(uri) + "' is an absolute path outside the model's folder";
    std::size_t start = 0;
    while (start <= decoded.size()) {
        const std::size_t end = std::min(decoded.find_first_of("/\\", start), decoded.size());
        if (decoded.compare(start, end - start, "..") == 0 && end - start == 2)
            return "uri '" + printableText(uri) + "' leaves the model's folder";
        start = end + 1;
    }
    return {};
}

std::uint64_t unsignedOr(const Json& object, const char* key, std::uint64_t fallback)
{
    const auto it = object.find(key);
    if (it == object.end() || !it->is_number_unsigned())
        return fallback;
    return it->get<std::uint64_t>();
}

Result<void> checkUris(const Json& root, const char* arrayName, const PreflightOptions& options)
{
    const auto array = root.find(arrayName);
    if (array == root.end() || !array->is_array())
        return {};
    for (std::size_t i = 0; i < array->size(); ++i) {
        const Json& item = (*array)[i];
        if (!item.is_object())
            continue;
        const auto uri = item.find("uri");
        if (uri == item.end() || !uri->is_string())
            continue;
        const std::string& text = uri->get_ref<const std::string&>();
        if (isDataUri(text))
            continue;
        const std::string problem = uriProblem(text, options);
        if (!problem.empty())
            return makeError(std::string(arrayName) + "[" + std::to_string(i) + "].uri", problem);
    }
    return {};
}

Result<void> checkImageBufferViews(const Json& root)
{
    const auto images = root.find("images");
    if (images == root.end() || !images->is_array())
        return {};
    const auto views = root.find("bufferViews");
    const auto buffers = root.find("buffers");
    for (std::size_t i = 0; i < images->size(); ++i) {
        const Json& image = (*images)[i];
        if (!image.is_object() || !image.contains("bufferView"))
            continue;
        const std::string place = "images[" + std::to_string(i) + "]";
        const std::uint64_t viewIndex = unsignedOr(image, "bufferView", UINT64_MAX);
        if (views == root.end() || !views->is_array() || viewIndex >= views->size())
            return makeError(place, "bufferView is not a valid bufferViews index");
        const Json& view = (*views)[viewIndex];
        const std::string viewName = "bufferViews[" + std::to_string(viewIndex) + "]";
        if (!view.is_object())
            return makeError(place, viewName + " is not an object");
        const std::uint64_t bufferIndex = unsignedOr(view, "buffer", UINT64_MAX);
        if (buffers == root.end() || !buffers->is_array() || bufferIndex >= buffers->size())
            return makeError(viewName, "buffer is not a valid buffers index");
        // byteLength, not the GLB BIN chunk's length, even where core/io/lenient_rules.h accepts a longer
        // chunk: tinygltf hands the image decoder a pointer into its copy of byteLength bytes.
        const std::uint64_t bufferLength = unsignedOr((*buffers)[bufferIndex], "byteLength", 0);
        const std::uint64_t offset = unsignedOr(view, "byteOffset", 0);
        const std::uint64_t length = unsignedOr(view, "byteLength", UINT64_MAX);
        // Both are below 2^53 after the walk, so the sum cannot wrap.
        if (length == UINT64_MAX || offset + length > bufferLength)
            return makeError(place, viewName + " range (offset " + std::to_string(offset) + ", length " +
                                        std::to_string(length) + ") ends past buffers[" + std::to_string(bufferIndex) +
                                        "] (" + std::to_string(bufferLength) + " bytes)");
    }
    return {};
}

std::string place(const char* array, std::size_t index)
{
    return std::string(array) + "[" + std::to_string(index) + "]";
}

const Json* arrayMember(const Json& root, const char* name)
{
    const auto it = root.find(name);
    return it != root.end() && it->is_array() ? &*it : nullptr;
}

// The checks tinygltf makes with messages that do not say where; same rules, with a place.
Result<void> checkWhatTinygltfWouldReport(const Json& root, const PreflightOptions& options)
{
    if (const Json* views = arrayMember(root, "bufferViews"))
        for (std::size_t i = 0; i < views->size(); ++i) {
            const Json& view = (*views)[i];
            if (!view.is_object() || !view.contains("byteStride"))
                continue;
            const std::uint64_t stride = unsignedOr(view, "byteStride", 1);
            if (stride < 4 || stride > 252 || stride % 4 != 0)
                return makeError(place("bufferViews", i),
                                 "byteStride " + view["byteStride"].dump() + " is not a multiple of 4 in 4..252");
        }
    std::size_t accessorCount = 0;
    if (const Json* accessors = arrayMember(root, "accessors")) {
        accessorCount = accessors->size();
        static constexpr std::string_view kTypes[] = {"SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4"};
        for (std::size_t i = 0; i < accessors->size(); ++i) {
            const Json& a = (*accessors)[i];
            if (!a.is_object())
                continue;
            const auto type = a.find("type");
            if (type == a.end() || !type->is_string())
                return makeError(place("accessors", i), "type is missing or not a string");
            const std::string& t = type->get_ref<const std::string&>();
            if (std::find(std::begin(kTypes), std::end(kTypes), t) == std::end(kTypes))
                return makeError(place("accessors", i), "type '" + t + "' is not SCALAR, VEC2-4 or MAT2-4");
        }
    }
    if (const Json* meshes = arrayMember(root, "meshes"))
        for (std::size_t m = 0; m < meshes->size(); ++m) {
            const Json& mesh = (*meshes)[m];
            if (!mesh.is_object() || !arrayMember(mesh, "primitives"))
                continue;
            const Json& primitives = mesh["primitives"];
            for (std::size_t p = 0; p < primitives.size(); ++p) {
                const Json& prim = primitives[p];
                if (!prim.is_object() || !prim.contains("indices"))
                    continue;
                const std::uint64_t indices = unsignedOr(prim, "indices", UINT64_MAX);
                if (indices >= accessorCount)
                    return makeError(place("meshes", m) + "." + place("primitives", p),
                                     "indices " + prim["indices"].dump() + " is not a valid accessors index");
            }
        }
    if (options.glbBinLength >= 0)
        if (const Json* buffers = arrayMember(root, "buffers"))
            if (!buffers->empty() && (*buffers)[0].is_object() && !(*buffers)[0].contains("uri")) {
                const std::uint64_t length = unsignedOr((*buffers)[0], "byteLength", 0);
                if (length > std::uint64_t(options.glbBinLength))
                    return makeError("buffers[0]", "byteLength " + std::to_string(length) +
                                                       " is larger than the GLB BIN chunk (" +
                                                       std::to_string(options.glbBinLength) + " bytes)");
            }
    return {};
}

// One humanBones entry's "node": an index into nodes. The walk skips extensions, and tinygltf would cast
// 4294967316 to node 20 and 2147483648 to -2147483648, so VRM's indices are checked here, as written.
Result<void> checkVrmNode(const Json& entry, const std::string& at, std::size_t nodeCount)
{
    const auto node = entry.is_object() ? entry.find("node") : entry.end();
    if (!entry.is_object() || node == entry.end() || !node->is_number())
        return {}; // a missing or non-numeric index is core/profile/vrm_humanoid.cpp's to report
    const std::string written = printableText(node->dump(), 40);
    if (node->is_number_float())
        return makeError(at + ".node", "node " + written + " is not a node index (not an integer)");
    if (!node->is_number_unsigned())
        return makeError(at + ".node", "node " + written + " is not a node index (negative)");
    if (node->get<std::uint64_t>() >= nodeCount)
        return makeError(at + ".node",
                         "node " + written + " is not in the file (" + std::to_string(nodeCount) + " nodes)");
    return {};
}

Result<void> checkVrmHumanBoneNodes(const Json& root)
{
    const auto extensions = root.find("extensions");
    if (extensions == root.end() || !extensions->is_object())
        return {};
    const Json* nodes = arrayMember(root, "nodes");
    const std::size_t nodeCount = nodes ? nodes->size() : 0;
    for (const char* name : {"VRMC_vrm", "VRM"}) {
        const auto block = extensions->find(name);
        if (block == extensions->end() || !block->is_object())
            continue;
        const auto humanoid = block->find("humanoid");
        if (humanoid == block->end() || !humanoid->is_object())
            continue;
        const auto bones = humanoid->find("humanBones");
        if (bones == humanoid->end())
            continue;
        const std::string place = std::string("extensions.") + name + ".humanoid.humanBones";
        if (bones->is_object()) { // VRM 1.0: {"hips": {"node": 3}, ...}
            for (auto it = bones->begin(); it != bones->end(); ++it)
                if (Result<void> r = checkVrmNode(it.value(), place + "." + printableText(it.key(), 100), nodeCount);
                    !r)
                    return r;
        } else if (bones->is_array()) { // VRM 0.x: [{"bone": "hips", "node": 3}, ...]
            for (std::size_t i = 0; i < bones->size(); ++i)
                if (Result<void> r = checkVrmNode((*bones)[i], place + "[" + std::to_string(i) + "]", nodeCount); !r)
                    return r;
        }
    }
    return {};
}

} // namespace

std::string textPosition(std::string_view text, std::size_t byte)
{
    // nlohmann counts bytes from 1 and points at the character it could not use.
    const std::size_t at = std::min(byte > 0 ? byte - 1 : 0, text.size());
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < at; ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
            ++column; // UTF-8 continuation bytes do not start a column
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(column) + " (byte " + std::to_string(at) + ")";
}

std::string decodeUriPercent(std::string_view uri)
{
    std::string out;
    out.reserve(uri.size());
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size()) {
            const int hi = hexValue(uri[i + 1]);
            const int lo = hexValue(uri[i + 2]);
            if (hi >= 0 && lo >= 0) {
                out.push_back(char(hi * 16 + lo));
                i += 2;
                continue;
            }
        }
        out.push_back(uri[i]);
    }
    return out;
}

Result<void> preflightGltfJson(std::string_view json, const PreflightOptions& options)
{
    Json root;
    try {
        root = Json::parse(json.begin(), json.end());
    } catch (const Json::parse_error& e) {
        return makeError("JSON", "not valid JSON at " + textPosition(json, e.byte));
    } catch (const Json::exception&) {
        const JsonFailurePlace failure = locateJsonFailure(json);
        const std::string place = failure.place.empty() ? "JSON" : failure.place;
        if (failure.numberOutOfRange)
            return makeError(place, "number " + printableText(failure.token, 40) +
                                        " out of range (beyond a double) at " + textPosition(json, failure.byte));
        return makeError(place, "not valid JSON at " + textPosition(json, failure.byte));
    }
    if (!root.is_object())
        return makeError("JSON", "top level is not an object");

    Walker walker;
    if (!walker.walk(root, Place{}, false, false))
        return makeError(walker.place, walker.error);
    if (Result<void> r = checkWhatTinygltfWouldReport(root, options); !r)
        return r;
    if (Result<void> r = checkVrmHumanBoneNodes(root); !r)
        return r;
    if (Result<void> r = checkUris(root, "buffers", options); !r)
        return r;
    if (Result<void> r = checkUris(root, "images", options); !r)
        return r;
    return checkImageBufferViews(root);
}

} // namespace rigscope::io
