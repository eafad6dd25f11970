#pragma once
// Fixtures shared by the io, rig and cli/info tests: one small skinned character whose every accessor
// layout can be switched, and helpers to edit its glTF JSON and write files into a temporary folder.

#include "tests/support/test_support.h"

#include <QJsonObject>
#include <QString>

#include <functional>

namespace rigscope::test {

// Node layout: 0 root, 1 hips, 2 spine, 3 chest, 4 neck, 5 head (joints 0..4 of skin 0), 6 body (mesh 0,
// skin 0). Mesh 0 "body": 4 vertices (a unit quad), 2 triangles. Clip "walk": hips translation LINEAR
// (times 0, 0.5, 1) and spine rotation (STEP or CUBICSPLINE), times 0, 1.
struct FixtureSpec {
    int jointsComponent = 5121;   // UNSIGNED_BYTE or UNSIGNED_SHORT (5123)
    int weightsComponent = 5126;  // FLOAT, or normalized UNSIGNED_BYTE (5121) / UNSIGNED_SHORT (5123)
    bool interleaved = false;     // POSITION and NORMAL share one bufferView with byteStride 24
    int sparse = 0;               // 0: none; 1: sparse over a base POSITION; 2: sparse over no bufferView
    bool eightInfluences = false; // JOINTS_1/WEIGHTS_1; vertex 0 gets 5 non-zero influences
    bool inverseBindMatrices = true;
    bool indexed = true;
    int indexComponent = 5123; // UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT (5125)
    bool cubic = false;        // spine rotation sampler CUBICSPLINE instead of STEP
    bool secondMesh = false;   // a rigid second mesh with two primitives and a second skin
    bool embeddedPng = false;  // an image in a bufferView (a real 1x1 PNG) and a texture
};

void buildFixture(FixtureBuilder& builder, const FixtureSpec& spec = {});
QByteArray fixtureGlb(const FixtureSpec& spec = {});
QByteArray fixtureGltf(const FixtureSpec& spec = {});

// A 1x1 PNG file.
QByteArray tinyPng();

// Parses glTF JSON text, lets `edit` change it, and serialises it again (compact).
QByteArray editJson(const QByteArray& json, const std::function<void(QJsonObject&)>& edit);
// The JSON chunk of a GLB as text, and a GLB rebuilt with new JSON around the same BIN chunk.
QByteArray glbJson(const QByteArray& glb);
QByteArray glbBin(const QByteArray& glb);

// Sets root[path...] where path is like "accessors/3/count" (array indices as numbers).
void setJsonPath(QJsonObject& root, const QString& path, const QJsonValue& value);
// Removes root[path...].
void removeJsonPath(QJsonObject& root, const QString& path);

} // namespace rigscope::test
