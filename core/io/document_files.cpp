#include "core/io/document_files.h"

#include "core/io/json_preflight.h"

#include <algorithm>
#include <optional>

namespace rigscope::io {

namespace {

// A URI decoded as tinygltf 2.7 decodes it before opening the file, where '+' is a space too, so that the path
// found here is the path it opened.
std::string decodedAsTinygltf(std::string uri)
{
    std::replace(uri.begin(), uri.end(), '+', ' ');
    return decodeUriPercent(uri);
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
