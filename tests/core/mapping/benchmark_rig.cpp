#include "benchmark_rig.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QString>
#include <QStringList>

#include <algorithm>
#include <map>
#include <numeric>
#include <random>

namespace rigscope::bench {

std::string rigFolder()
{
    return std::string(RIGSCOPE_SOURCE_DIR) + "/tests/core/mapping/rigs";
}

std::vector<std::string> rigPaths()
{
    QDir dir(QString::fromStdString(rigFolder()));
    std::vector<std::string> paths;
    for (const QFileInfo& info : dir.entryInfoList({QStringLiteral("*.rig")}, QDir::Files, QDir::Name))
        paths.push_back(info.absoluteFilePath().toStdString());
    return paths;
}

Result<BenchmarkRig> loadBenchmarkRig(const std::string& path)
{
    QFile file(QString::fromStdString(path));
    if (!file.open(QIODevice::ReadOnly))
        return Error{path, {}, "cannot open the file"};
    BenchmarkRig rig;
    rig.key = QFileInfo(file).completeBaseName().toStdString();
    bool weights = true;
    Character& c = rig.character;
    // Node 0 is a non-joint armature above every root joint, as exporters write one.
    c.nodes.push_back(Node{});
    c.nodes[0].name = "Armature";
    c.sceneRoots = {0};
    Skin skin;
    std::map<std::string, int> nodeOfName;
    int lineNumber = 0;
    const QStringList lines = QString::fromUtf8(file.readAll()).split(QLatin1Char('\n'));
    for (const QString& rawLine : lines) {
        ++lineNumber;
        const QString line = rawLine.trimmed();
        if (line.isEmpty() || line.startsWith(QLatin1Char('#')))
            continue;
        auto fail = [&](const std::string& message) {
            return Error{path, "line " + std::to_string(lineNumber), message};
        };
        if (line.startsWith(QLatin1String("convention "))) {
            rig.convention = line.mid(11).toStdString();
            continue;
        }
        if (line.startsWith(QLatin1String("heldout "))) {
            rig.heldOut = line.mid(8) == QLatin1String("yes");
            continue;
        }
        if (line.startsWith(QLatin1String("weights "))) {
            weights = line.mid(8) == QLatin1String("yes");
            continue;
        }
        const QStringList fields = rawLine.split(QLatin1Char('\t'));
        if (fields.size() != 6 || fields[0] != QLatin1String("bone"))
            return fail("expected 'bone<TAB>name<TAB>parent<TAB>x y z<TAB>type<TAB>w|u'");
        const std::string name = fields[1].toStdString();
        if (name.empty() || nodeOfName.count(name))
            return fail("empty or repeated bone name '" + name + "'");
        int parent = 0;
        if (fields[2] != QLatin1String("-")) {
            const auto found = nodeOfName.find(fields[2].toStdString());
            if (found == nodeOfName.end())
                return fail("unknown parent '" + fields[2].toStdString() + "'");
            parent = found->second;
        }
        const QStringList xyz = fields[3].split(QLatin1Char(' '), Qt::SkipEmptyParts);
        bool okX = false, okY = false, okZ = false;
        if (xyz.size() != 3)
            return fail("expected three coordinates");
        const glm::vec3 t(xyz[0].toFloat(&okX), xyz[1].toFloat(&okY), xyz[2].toFloat(&okZ));
        if (!okX || !okY || !okZ)
            return fail("bad coordinates '" + fields[3].toStdString() + "'");
        std::optional<HumanoidBoneType> type;
        std::optional<HumanBone> secondTier;
        if (fields[4] != QLatin1String("-")) {
            const std::optional<HumanBone> bone = parseHumanBone(fields[4].toStdString());
            if (!bone)
                return fail("unknown type '" + fields[4].toStdString() + "'");
            type = seedType(*bone);
            if (!type)
                secondTier = bone;
        }
        // "w" (weight 1), "wN" (weight N: a fingertip that deforms a little) or "u" (no weight).
        const QString flag = fields[5].trimmed();
        float weight = 1.0f;
        bool weightOk = flag == QLatin1String("w") || flag == QLatin1String("u");
        if (!weightOk && flag.startsWith(QLatin1Char('w')))
            weight = flag.mid(1).toFloat(&weightOk);
        if (!weightOk || !(weight > 0.0f))
            return fail("the weight flag must be w, wN (N > 0) or u");

        Node node;
        node.name = name;
        node.parent = parent;
        node.rest.translation = t;
        const int index = static_cast<int>(c.nodes.size());
        c.nodes.push_back(node);
        c.nodes[static_cast<std::size_t>(parent)].children.push_back(index);
        nodeOfName[name] = index;
        skin.joints.push_back(index);
        skin.inverseBindMatrices.emplace_back(1.0f);
        rig.truth.push_back(type);
        rig.secondTierTruth.push_back(secondTier);
        rig.originalNames.push_back(name);
        if (weights && flag != QLatin1String("u")) {
            // Mark the joint weighted through a one-vertex influence; positions are filled in below.
            if (c.meshes.empty()) {
                c.meshes.emplace_back();
                c.meshes[0].name = "Body";
                c.meshes[0].primitives.emplace_back();
            }
            Primitive& p = c.meshes[0].primitives[0];
            p.joints.emplace_back(static_cast<std::uint16_t>(skin.joints.size() - 1), 0, 0, 0);
            p.weights.emplace_back(weight, 0.0f, 0.0f, 0.0f);
            p.positions.emplace_back(0.0f);
            p.influences = 4;
        }
    }
    if (skin.joints.empty())
        return Error{path, {}, "no bones"};
    c.skins.push_back(std::move(skin));
    if (!c.meshes.empty()) {
        Primitive& p = c.meshes[0].primitives[0];
        p.indices.resize(p.positions.size());
        std::iota(p.indices.mutableData(), p.indices.mutableData() + p.indices.size(), 0u);
        p.mode = 0; // points: nothing to draw, only influences
        Node meshNode;
        meshNode.name = "BodyMesh";
        meshNode.mesh = 0;
        meshNode.skin = 0;
        c.nodes.push_back(meshNode);
        c.sceneRoots.push_back(static_cast<int>(c.nodes.size()) - 1);
    }
    return rig;
}

BenchmarkRig anonymised(const BenchmarkRig& rig, unsigned seed)
{
    std::mt19937 random(seed);
    const Character& in = rig.character;
    const std::size_t count = in.nodes.size();
    // New node order: a random permutation (the armature stays first so that it stays the scene root).
    std::vector<int> order(count);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin() + 1, order.end(), random);
    std::vector<int> newIndex(count);
    for (std::size_t i = 0; i < count; ++i)
        newIndex[static_cast<std::size_t>(order[i])] = static_cast<int>(i);

    BenchmarkRig out;
    out.key = rig.key + (seed % 2 ? "-anon-joint" : "-anon-bone");
    out.convention = rig.convention + " (anonymised)";
    out.anonymous = true;
    out.heldOut = rig.heldOut;
    Character& c = out.character;
    c.meshes = in.meshes;
    c.nodes.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
        const Node& src = in.nodes[static_cast<std::size_t>(order[i])];
        Node& dst = c.nodes[i];
        dst = src;
        dst.parent = src.parent < 0 ? -1 : newIndex[static_cast<std::size_t>(src.parent)];
        dst.children.clear();
        for (int child : src.children)
            dst.children.push_back(newIndex[static_cast<std::size_t>(child)]);
        std::shuffle(dst.children.begin(), dst.children.end(), random);
    }
    for (int root : in.sceneRoots)
        c.sceneRoots.push_back(newIndex[static_cast<std::size_t>(root)]);
    // Turn and scale the whole rig through its armature node (an exporter's axis conversion and units):
    // nothing in the mapping may depend on the file's axes or scale.
    const float angle = std::uniform_real_distribution<float>(-3.14159f, 3.14159f)(random);
    const glm::vec3 axis = glm::normalize(glm::vec3(std::uniform_real_distribution<float>(-1.0f, 1.0f)(random),
                                                    std::uniform_real_distribution<float>(-1.0f, 1.0f)(random),
                                                    std::uniform_real_distribution<float>(-1.0f, 1.0f)(random)) +
                                          glm::vec3(0.0f, 0.0f, 1e-3f));
    c.nodes[0].rest.rotation = glm::angleAxis(angle, axis);
    c.nodes[0].rest.scale = glm::vec3(std::uniform_real_distribution<float>(0.01f, 100.0f)(random));

    // Shuffle the skin's joints too, remapping the primitive's joint indices and the ground truth.
    const Skin& skin = in.skins[0];
    std::vector<int> jointOrder(skin.joints.size());
    std::iota(jointOrder.begin(), jointOrder.end(), 0);
    std::shuffle(jointOrder.begin(), jointOrder.end(), random);
    std::vector<int> newJoint(skin.joints.size());
    Skin anon;
    for (std::size_t j = 0; j < jointOrder.size(); ++j) {
        const auto old = static_cast<std::size_t>(jointOrder[j]);
        newJoint[old] = static_cast<int>(j);
        anon.joints.push_back(newIndex[static_cast<std::size_t>(skin.joints[old])]);
        anon.inverseBindMatrices.push_back(skin.inverseBindMatrices[old]);
        out.truth.push_back(rig.truth[old]);
        out.secondTierTruth.push_back(rig.secondTierTruth[old]);
        out.originalNames.push_back(rig.originalNames[old]);
        char name[32];
        if (seed % 2)
            std::snprintf(name, sizeof name, "joint%zu", j + 1);
        else
            std::snprintf(name, sizeof name, "Bone.%03zu", j + 1);
        c.nodes[static_cast<std::size_t>(anon.joints.back())].name = name;
    }
    for (Mesh& mesh : c.meshes) {
        for (Primitive& p : mesh.primitives) {
            glm::u16vec4* joints = p.joints.mutableData();
            for (std::size_t v = 0; v < p.joints.size(); ++v)
                joints[v].x = static_cast<std::uint16_t>(newJoint[joints[v].x]);
        }
    }
    c.skins.push_back(std::move(anon));
    return out;
}

BenchmarkRig loadCommittedRig(const std::string& key)
{
    Result<BenchmarkRig> rig = loadBenchmarkRig(rigFolder() + "/" + key + ".rig");
    if (!rig)
        qFatal("%s", rig.error().toString().c_str());
    return std::move(rig.value());
}

int jointNamed(const BenchmarkRig& rig, const std::string& name)
{
    const auto it = std::find(rig.originalNames.begin(), rig.originalNames.end(), name);
    return it == rig.originalNames.end() ? -1 : int(it - rig.originalNames.begin());
}

MappingScore& MappingScore::operator+=(const MappingScore& other)
{
    correct += other.correct;
    assigned += other.assigned;
    expected += other.expected;
    return *this;
}

namespace {

// The same count for either tier: `got` reads a bone's assignment, `truth` the rig's truth of that tier.
template <typename Get, typename Truth> MappingScore score(const BoneMapping& mapping, const Truth& truth, Get got)
{
    MappingScore result;
    for (std::size_t j = 0; j < truth.size() && j < mapping.bones.size(); ++j) {
        const auto value = got(mapping.bones[j]);
        result.assigned += value ? 1 : 0;
        result.expected += truth[j] ? 1 : 0;
        result.correct += value && value == truth[j] ? 1 : 0;
    }
    return result;
}

template <typename Get, typename Truth>
std::vector<std::string> errors(const BoneMapping& mapping, const BenchmarkRig& rig, const Truth& truth, Get got)
{
    std::vector<std::string> out;
    const Skin& skin = rig.character.skins[0];
    for (std::size_t j = 0; j < truth.size() && j < mapping.bones.size(); ++j) {
        const auto value = got(mapping.bones[j]);
        if (value == truth[j])
            continue;
        std::string name = rig.character.nodes[static_cast<std::size_t>(skin.joints[j])].name;
        if (rig.anonymous)
            name += " (" + rig.originalNames[j] + ")";
        out.push_back(name + ": got " + (value ? std::string(toString(*value)) : "none") + ", expected " +
                      (truth[j] ? std::string(toString(*truth[j])) : "none"));
    }
    return out;
}

const auto seedOf = [](const BoneAssignment& bone) { return bone.type; };
const auto secondTierOf = [](const BoneAssignment& bone) { return bone.secondTier; };

} // namespace

MappingScore scoreMapping(const BoneMapping& mapping, const BenchmarkRig& rig)
{
    return score(mapping, rig.truth, seedOf);
}

MappingScore scoreSecondTier(const BoneMapping& mapping, const BenchmarkRig& rig)
{
    return score(mapping, rig.secondTierTruth, secondTierOf);
}

std::vector<std::string> mappingErrors(const BoneMapping& mapping, const BenchmarkRig& rig)
{
    return errors(mapping, rig, rig.truth, seedOf);
}

std::vector<std::string> secondTierErrors(const BoneMapping& mapping, const BenchmarkRig& rig)
{
    return errors(mapping, rig, rig.secondTierTruth, secondTierOf);
}

} // namespace rigscope::bench
