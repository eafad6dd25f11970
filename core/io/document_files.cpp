#include "core/io/document_files.h"

#include <algorithm>
#include <optional>

namespace rigscope::io {

namespace {

int hexDigit(char c)
{
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'a' && c <= 'f')
        return c - 'a' + 10;
    if (c >= 'A' && c <= 'F')
        return c - 'A' + 10;
    return 0;
}

// A URI decoded as tinygltf 2.7 decodes it before opening the file ('+' is a space; an invalid hex digit
// counts as 0), so that the path found here is the path it opened.
std::string decodedAsTinygltf(const std::string& uri)
{
    std::string out;
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '+') {
            out += ' ';
        } else if (uri[i] == '%' && uri.size() > i + 2) {
            out += char((hexDigit(uri[i + 1]) << 4) | hexDigit(uri[i + 2]));
            i += 2;
        } else {
            out += uri[i];
        }
    }
    return out;
}

struct Reference {
    std::optional<FileIdentity> identity;
    InputFileRole role;
    std::string uri;
};

void addReference(std::vector<Reference>& references, const std::string& folder, const std::string& uri,
                  InputFileRole role)
{
    if (uri.empty() || uri.rfind("data:", 0) == 0)
        return;
    references.push_back({identityOf(folder + "/" + decodedAsTinygltf(uri)), role, uri});
}

} // namespace

ProtectedInputPtr protectDocumentFiles(const std::string& path, bool modelRead, const tinygltf::Model& model,
                                       const std::string& folder, const std::vector<std::string>& filesRead)
{
    auto input = std::make_shared<ProtectedInput>(path);
    if (modelRead)
        input->add(InputFileRole::Model, path);
    std::vector<Reference> references;
    for (const tinygltf::Buffer& buffer : model.buffers)
        addReference(references, folder, buffer.uri, InputFileRole::Buffer);
    for (const tinygltf::Image& image : model.images)
        addReference(references, folder, image.uri, InputFileRole::Image);
    const std::string prefix = folder + "/";
    for (const std::string& file : filesRead) {
        const std::optional<FileIdentity> identity = identityOf(file);
        const auto named = std::find_if(references.begin(), references.end(), [&](const Reference& reference) {
            return identity && reference.identity == identity;
        });
        if (named != references.end())
            input->add(named->role, file, named->uri);
        else
            input->add(InputFileRole::Referenced, file, file.rfind(prefix, 0) == 0 ? file.substr(prefix.size()) : file);
    }
    return input;
}

} // namespace rigscope::io
