// libFuzzer target (d): batch output names (core/output/output_naming.h) on fuzzer-chosen strings. The input's
// lines are the output folder, the extension, then the inputs' paths below their folders. Whatever they hold,
// every name that is given lies inside the folder (also after Qt's independent QDir::cleanPath), holds no "."
// or ".." component below it, and two names are never equal; a collision names two inputs that share a name.

#include "core/output/output_naming.h"
#include "tests/fuzz/fuzz_support.h"

#include <QDir>
#include <QString>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

using namespace rigscope;

namespace {

std::vector<std::string> lines(const std::uint8_t* data, std::size_t size)
{
    std::vector<std::string> out(1);
    for (std::size_t i = 0; i < size && out.size() <= 34; ++i) {
        if (data[i] == '\n')
            out.emplace_back();
        else
            out.back().push_back(char(data[i]));
    }
    return out;
}

void checkInside(const std::string& dir, const std::string& path)
{
    std::string used = dir;
    while (used.size() > 1 && used.back() == '/')
        used.pop_back();
    if (used.empty())
        used = ".";
    const std::string prefix = used == "/" ? used : used + "/";
    if (path.compare(0, prefix.size(), prefix) != 0)
        fuzz::defect("'" + path + "' does not start with its folder '" + prefix + "'");
    const std::string below = path.substr(prefix.size());
    std::size_t start = 0;
    for (;;) {
        const std::size_t slash = below.find('/', start);
        const std::string part = below.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
        if (part.empty() || part == "." || part == "..")
            fuzz::defect("'" + path + "' has the component '" + part + "' below its folder");
        if (slash == std::string::npos)
            break;
        start = slash + 1;
    }
    const QString cleanDir = QDir::cleanPath(QString::fromStdString(used));
    const QString cleanPath = QDir::cleanPath(QString::fromStdString(path));
    const bool inside =
        cleanDir == QLatin1String(".")
            ? !cleanPath.startsWith(QLatin1String("../")) && cleanPath != QLatin1String("..") &&
                  !cleanPath.startsWith(QLatin1Char('/')) && cleanPath != QLatin1String(".")
            : cleanPath.startsWith(cleanDir == QLatin1String("/") ? cleanDir : cleanDir + QLatin1Char('/'));
    if (!inside)
        fuzz::defect("'" + path + "' cleans to '" + cleanPath.toStdString() + "', outside '" + cleanDir.toStdString() +
                     "'");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    std::vector<std::string> parts = lines(data, size);
    if (parts.size() < 3)
        return 0;
    const std::string dir = parts[0];
    const std::string extension = parts[1];
    std::vector<PlannedOutput> outputs;
    for (std::size_t i = 2; i < parts.size(); ++i)
        outputs.push_back({"input" + std::to_string(i - 2), parts[i], extension});

    for (const PlannedOutput& output : outputs) {
        const Result<std::string> path = outputPathInFolder(dir, output.below, extension);
        if (path)
            checkInside(dir, *path);
        else if (path.error().message.empty())
            fuzz::defect("refused without a message");
    }
    const Result<std::vector<std::string>> planned = planOutputPaths(dir, outputs);
    if (!planned)
        return 0;
    for (std::size_t a = 0; a < planned->size(); ++a)
        for (std::size_t b = a + 1; b < planned->size(); ++b)
            if ((*planned)[a] == (*planned)[b])
                fuzz::defect("two inputs got one output: " + (*planned)[a]);
    return 0;
}
