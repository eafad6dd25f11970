#include "tests/support/test_support.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>

#include <cstring>
#include <sstream>
#include <tiny_gltf.h>

namespace rigscope::test {

QString assetsDir()
{
    QString dir = qEnvironmentVariable("RIGSCOPE_TEST_ASSETS");
    if (dir.isEmpty())
        dir = QStringLiteral(RIGSCOPE_DEFAULT_TEST_ASSETS);
    return QFileInfo(dir).isDir() ? dir : QString();
}

QString assetPath(const QString& fileName)
{
    const QString dir = assetsDir();
    if (dir.isEmpty())
        return {};
    const QString path = QDir(dir).filePath(fileName);
    return QFileInfo(path).isFile() ? path : QString();
}

QString samplePath()
{
    return QStringLiteral(RIGSCOPE_SAMPLE);
}

CliRun runCli(const QStringList& arguments, int timeoutMs, const QString& workingFolder)
{
    CliRun run;
    QProcess process;
    process.setWorkingDirectory(workingFolder);
    process.setProgram(QStringLiteral(RIGSCOPE_CLI));
    process.setArguments(arguments);
    process.setStandardInputFile(QProcess::nullDevice());
    process.start();
    if (!process.waitForStarted(10000))
        return run;
    if (!process.waitForFinished(timeoutMs)) {
        process.kill();
        process.waitForFinished();
        return run;
    }
    run.finished = process.exitStatus() == QProcess::NormalExit;
    run.exitCode = process.exitCode();
    run.out = process.readAllStandardOutput();
    run.err = process.readAllStandardError();
    return run;
}

static void appendU32(QByteArray& out, std::uint32_t v)
{
    char b[4];
    std::memcpy(b, &v, 4); // GLB is little-endian, as is every machine we build for
    out.append(b, 4);
}

QByteArray makeGlb(const QByteArray& json, const QByteArray& bin)
{
    QByteArray paddedJson = json;
    while (paddedJson.size() % 4 != 0)
        paddedJson.append(' ');
    QByteArray paddedBin = bin;
    while (paddedBin.size() % 4 != 0)
        paddedBin.append('\0');
    const std::uint32_t total = 12 + 8 + std::uint32_t(paddedJson.size()) + (bin.isEmpty() ? 0 : 8 + std::uint32_t(paddedBin.size()));
    QByteArray out;
    appendU32(out, 0x46546C67); // "glTF"
    appendU32(out, 2);
    appendU32(out, total);
    appendU32(out, std::uint32_t(paddedJson.size()));
    appendU32(out, 0x4E4F534A); // "JSON"
    out.append(paddedJson);
    if (!bin.isEmpty()) {
        appendU32(out, std::uint32_t(paddedBin.size()));
        appendU32(out, 0x004E4942); // "BIN\0"
        out.append(paddedBin);
    }
    return out;
}

bool writeFile(const QString& path, const QByteArray& bytes)
{
    QDir().mkpath(QFileInfo(path).absolutePath());
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate))
        return false;
    return file.write(bytes) == bytes.size();
}

FixtureBuilder::FixtureBuilder() : m_model(std::make_unique<tinygltf::Model>())
{
    m_model->asset.version = "2.0";
    m_model->asset.generator = "rigscope tests";
    m_model->buffers.emplace_back();
    m_model->scenes.emplace_back();
    m_model->defaultScene = 0;
}

FixtureBuilder::~FixtureBuilder() = default;

tinygltf::Model& FixtureBuilder::model()
{
    return *m_model;
}

int FixtureBuilder::addBufferView(const void* data, std::size_t bytes, int byteStride, int target)
{
    std::vector<unsigned char>& buffer = m_model->buffers[0].data;
    while (buffer.size() % 4 != 0)
        buffer.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buffer.size();
    view.byteLength = bytes;
    view.byteStride = static_cast<std::size_t>(byteStride);
    view.target = target;
    const auto* begin = static_cast<const unsigned char*>(data);
    buffer.insert(buffer.end(), begin, begin + bytes);
    m_model->bufferViews.push_back(view);
    return static_cast<int>(m_model->bufferViews.size() - 1);
}

int FixtureBuilder::addAccessor(const void* data, std::size_t count, int componentType, int type, bool normalized,
                                int byteStride)
{
    const int elementBytes = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(componentType)) *
                             tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(type));
    const std::size_t stride = byteStride > 0 ? static_cast<std::size_t>(byteStride) : std::size_t(elementBytes);
    const std::size_t bytes = count == 0 ? 0 : stride * (count - 1) + std::size_t(elementBytes);
    tinygltf::Accessor accessor;
    accessor.bufferView = addBufferView(data, bytes, byteStride);
    accessor.byteOffset = 0;
    accessor.componentType = componentType;
    accessor.type = type;
    accessor.count = count;
    accessor.normalized = normalized;
    m_model->accessors.push_back(accessor);
    return static_cast<int>(m_model->accessors.size() - 1);
}

int FixtureBuilder::addFloats(const std::vector<float>& values, int type)
{
    const int components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(type));
    const int index = addAccessor(values.data(), values.size() / std::size_t(components),
                                  TINYGLTF_COMPONENT_TYPE_FLOAT, type);
    if (type == TINYGLTF_TYPE_SCALAR && !values.empty()) {
        double lo = values[0], hi = values[0];
        for (float v : values) {
            lo = std::min(lo, double(v));
            hi = std::max(hi, double(v));
        }
        m_model->accessors[std::size_t(index)].minValues = {lo};
        m_model->accessors[std::size_t(index)].maxValues = {hi};
    }
    return index;
}

int FixtureBuilder::addNode(const std::string& name, int parent, const std::vector<double>& translation,
                            const std::vector<double>& rotation, const std::vector<double>& scale)
{
    tinygltf::Node node;
    node.name = name;
    node.translation = translation;
    node.rotation = rotation;
    node.scale = scale;
    m_model->nodes.push_back(node);
    const int index = static_cast<int>(m_model->nodes.size() - 1);
    if (parent >= 0)
        m_model->nodes[std::size_t(parent)].children.push_back(index);
    else
        m_model->scenes[0].nodes.push_back(index);
    return index;
}

static QByteArray serialise(const tinygltf::Model& model, bool binary)
{
    tinygltf::TinyGLTF writer;
    std::ostringstream stream;
    tinygltf::Model copy = model; // WriteGltfSceneToStream takes a non-const model
    writer.WriteGltfSceneToStream(&copy, stream, /*prettyPrint=*/!binary, binary);
    const std::string s = stream.str();
    return QByteArray(s.data(), qsizetype(s.size()));
}

QByteArray FixtureBuilder::toGlb() const
{
    return serialise(*m_model, true);
}

QByteArray FixtureBuilder::toGltfJson() const
{
    return serialise(*m_model, false);
}

bool FixtureBuilder::writeGlb(const QString& path) const
{
    return writeFile(path, toGlb());
}

} // namespace rigscope::test
