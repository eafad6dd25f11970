#include "core/output/input_protection.h"

#include <QFileInfo>

#include <algorithm>
#include <mutex>

#include <sys/stat.h>

namespace rigscope {

namespace {

struct Registry {
    std::mutex mutex;
    std::vector<const ProtectedInput*> inputs;
};

Registry& registry()
{
    static Registry instance; // never destroyed before the documents of static lifetime that unregister
    return instance;
}

std::string describe(const InputFile& file, const std::string& input)
{
    switch (file.role) {
    case InputFileRole::Buffer: return "the buffer '" + file.name + "' of the input '" + input + "'";
    case InputFileRole::Image: return "the image '" + file.name + "' of the input '" + input + "'";
    case InputFileRole::Referenced: return "the file '" + file.name + "' read for the input '" + input + "'";
    case InputFileRole::Model:
    case InputFileRole::Mapping: break;
    }
    return "the input '" + input + "'";
}

} // namespace

std::optional<FileIdentity> identityOf(const std::string& path)
{
    struct stat status {};
    if (path.empty() || ::stat(path.c_str(), &status) != 0)
        return std::nullopt;
    return FileIdentity{std::uint64_t(status.st_dev), std::uint64_t(status.st_ino)};
}

ProtectedInput::ProtectedInput(std::string input) : m_input(std::move(input))
{
    Registry& all = registry();
    const std::lock_guard lock(all.mutex);
    all.inputs.push_back(this);
}

ProtectedInput::~ProtectedInput()
{
    Registry& all = registry();
    const std::lock_guard lock(all.mutex);
    all.inputs.erase(std::find(all.inputs.begin(), all.inputs.end(), this));
}

void ProtectedInput::add(InputFileRole role, const std::string& path, std::string name)
{
    const std::optional<FileIdentity> identity = identityOf(path);
    if (!identity)
        return;
    Registry& all = registry();
    const std::lock_guard lock(all.mutex);
    m_files.push_back({*identity, role, name.empty() ? path : std::move(name)});
}

ProtectedInputPtr protectInputFile(const std::string& path, InputFileRole role)
{
    auto input = std::make_shared<ProtectedInput>(path);
    input->add(role, path);
    return input;
}

Result<void> checkOutputDestination(const std::string& destination, const std::string& mayReplace)
{
    struct stat entry {};
    if (destination.empty() || ::lstat(destination.c_str(), &entry) != 0)
        return {};
    // A symbolic link itself is replaced, never written through; it matters only when it leads to an input.
    const std::optional<FileIdentity> identity = identityOf(destination);
    if (!identity)
        return {};
    const std::optional<FileIdentity> allowed = mayReplace.empty() ? std::nullopt : identityOf(mayReplace);
    const char* through = S_ISLNK(entry.st_mode) ? " (a symbolic link to it)" : "";

    Registry& all = registry();
    const std::lock_guard lock(all.mutex);
    for (const ProtectedInput* input : all.inputs) {
        for (const InputFile& file : input->m_files) {
            if (file.identity != *identity)
                continue;
            if (allowed && *allowed == file.identity && file.role == InputFileRole::Model)
                continue;
            return Error{destination, {}, "refusing to write: it is " + describe(file, input->input()) + through};
        }
    }
    return {};
}

bool sameDestination(const std::string& a, const std::string& b)
{
    auto entry = [](const std::string& path) {
        const QFileInfo info(QString::fromStdString(path));
        const QString folder = QFileInfo(info.absolutePath()).canonicalFilePath();
        return (folder.isEmpty() ? info.absolutePath() : folder) + QLatin1Char('/') + info.fileName();
    };
    return entry(a) == entry(b);
}

} // namespace rigscope
