#include "core/output/output_naming.h"

#include <unordered_map>

namespace rigscope {

namespace {

std::vector<std::string_view> components(std::string_view path)
{
    std::vector<std::string_view> parts;
    std::size_t start = 0;
    while (start <= path.size()) {
        const std::size_t slash = std::min(path.find('/', start), path.size());
        const std::string_view part = path.substr(start, slash - start);
        if (!part.empty() && part != ".")
            parts.push_back(part);
        start = slash + 1;
    }
    return parts;
}

} // namespace

Result<std::string> outputPathInFolder(std::string_view dir, std::string_view below, std::string_view extension)
{
    const std::string file(below);
    if (extension.empty() || extension.find('/') != std::string_view::npos)
        return Error{file, {}, "the output's extension '" + std::string(extension) + "' is not a file extension"};
    if (below.empty() || below.front() == '/')
        return Error{file, {}, "does not name a file below its folder"};
    std::vector<std::string_view> parts = components(below);
    for (std::string_view part : parts)
        if (part == "..")
            return Error{file, {}, "leaves its folder ('..'), so its output would leave the output folder"};
    if (parts.empty())
        return Error{file, {}, "does not name a file below its folder"};

    // The extension replaces the last one; a name that is only an extension (".glb") keeps it as its stem.
    const std::string_view name = parts.back();
    const std::size_t dot = name.rfind('.');
    std::string renamed(dot == std::string_view::npos || dot == 0 ? name : name.substr(0, dot));
    renamed.push_back('.');
    renamed.append(extension);

    while (dir.size() > 1 && dir.back() == '/')
        dir.remove_suffix(1);
    std::string out(dir.empty() ? std::string_view(".") : dir);
    parts.back() = renamed;
    for (std::string_view part : parts) {
        if (out != "/")
            out.push_back('/');
        out.append(part);
    }
    return out;
}

Result<std::vector<std::string>> planOutputPaths(std::string_view dir, const std::vector<PlannedOutput>& outputs)
{
    std::vector<std::string> paths;
    std::unordered_map<std::string, std::size_t> writer; // path -> index of the output that writes it
    for (const PlannedOutput& output : outputs) {
        Result<std::string> path = outputPathInFolder(dir, output.below, output.extension);
        if (!path)
            return Error{output.input, {}, path.error().message};
        const auto [it, inserted] = writer.emplace(*path, paths.size());
        if (!inserted)
            return Error{{}, {}, outputs[it->second].input + " and " + output.input + " would both write " + *path};
        paths.push_back(std::move(*path));
    }
    return paths;
}

} // namespace rigscope
