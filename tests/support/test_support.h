#pragma once
// Shared by the test suites: locating the bundled sample and the optional real characters, running
// rigscope-cli as a program, and building small glTF fixtures in memory.

#include <QByteArray>
#include <QString>
#include <QStringList>
#include <QtTest>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace rigscope::test {

// The folder of real third-party characters: $RIGSCOPE_TEST_ASSETS, else ../shared/assets beside the
// source tree. Empty when it does not exist.
QString assetsDir();
// Full path of a real character, or empty when the folder or the file is missing.
QString assetPath(const QString& fileName);

// The committed sample character.
QString samplePath();

struct CliRun {
    int exitCode = -1;
    QByteArray out;
    QByteArray err;
    bool finished = false; // false when it crashed or timed out
};
// Runs rigscope-cli with the arguments, no stdin, waits at most timeoutMs; in `workingFolder` when given.
CliRun runCli(const QStringList& arguments, int timeoutMs = 60000, const QString& workingFolder = {});

// A GLB container around the given JSON and (optional) BIN chunk, padded as the spec requires.
QByteArray makeGlb(const QByteArray& json, const QByteArray& bin = {});

// Writes bytes to a file (creating folders); returns false on failure.
bool writeFile(const QString& path, const QByteArray& bytes);

// Builds a glTF model in memory for fixtures. All data goes into buffer 0.
class FixtureBuilder {
public:
    FixtureBuilder();
    ~FixtureBuilder();
    FixtureBuilder(const FixtureBuilder&) = delete;
    FixtureBuilder& operator=(const FixtureBuilder&) = delete;

    tinygltf::Model& model();

    // Appends bytes (4-byte aligned) and makes a bufferView over them. target: 0, 34962 or 34963.
    int addBufferView(const void* data, std::size_t bytes, int byteStride = 0, int target = 0);
    // An accessor over a new bufferView. componentType: TINYGLTF_COMPONENT_TYPE_*; type: TINYGLTF_TYPE_*.
    int addAccessor(const void* data, std::size_t count, int componentType, int type, bool normalized = false,
                    int byteStride = 0);
    int addFloats(const std::vector<float>& values, int type); // sets min/max for SCALAR inputs
    int addNode(const std::string& name, int parent = -1, const std::vector<double>& translation = {},
                const std::vector<double>& rotation = {}, const std::vector<double>& scale = {});

    // Serialised with tinygltf's writer: binary GLB or JSON .gltf with embedded buffers.
    QByteArray toGlb() const;
    QByteArray toGltfJson() const;
    bool writeGlb(const QString& path) const;

private:
    std::unique_ptr<tinygltf::Model> m_model;
};

} // namespace rigscope::test

// Skips the current test function when a real character is not available.
#define RIGSCOPE_REQUIRE_ASSET(var, fileName)                                                          \
    const QString var = ::rigscope::test::assetPath(QStringLiteral(fileName));                         \
    if (var.isEmpty())                                                                                 \
        QSKIP(qPrintable(QStringLiteral("real character %1 not available (../shared/assets absent)")  \
                             .arg(QStringLiteral(fileName))))
