// The bundled sample character (resources/sample/rigscope_sample.glb), loaded through the core importer:
// is it the humanoid the rest of RigScope relies on (a skinned mesh of a few thousand vertices, its own
// naming convention, fingers, twist and IK bones, Walk and Idle baked at 30 fps with redundant keys)?
#include "core/animation/pose.h"
#include "core/io/character_import.h"
#include "core/mapping/humanoid_bone_type.h"
#include "tests/support/test_support.h"

#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QtTest>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

using namespace rigscope;

namespace {

constexpr float kFrame = 1.0f / 30.0f;
constexpr float kSubFrame = 0.002f; // extra keys sit 1 ms after a frame key; anything under 2 ms counts

std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

bool onFrameGrid(float t)
{
    const float frames = t / kFrame;
    return std::abs(frames - std::round(frames)) < 1e-3f;
}

const float* keyValue(const Channel& c, std::size_t key)
{
    const std::size_t stride = static_cast<std::size_t>(c.components);
    return c.values.data() + (c.interpolation == Interpolation::CubicSpline ? (key * 3 + 1) * stride : key * stride);
}

bool sameValue(const Channel& c, std::size_t a, std::size_t b)
{
    return std::equal(keyValue(c, a), keyValue(c, a) + c.components, keyValue(c, b));
}

// The longest run of consecutive keys with bit-identical values.
std::size_t longestConstantRun(const Channel& c)
{
    std::size_t best = c.keyCount() > 0 ? 1 : 0;
    std::size_t run = 1;
    for (std::size_t k = 1; k < c.keyCount(); ++k) {
        run = sameValue(c, k, k - 1) ? run + 1 : 1;
        best = std::max(best, run);
    }
    return best;
}

} // namespace

class TestResourcesSample : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void fileIsSmall();
    void meshIsAFewThousandSkinnedVertices();
    void weightsAreNormalisedAndBlended();
    void bodyIsHumanSized();
    void namesAreItsOwnConvention();
    void skeletonHasFingersTwistAndIkBones();
    void inverseBindMatricesMatchRestPose();
    void clipsExistAndAreBakedAt30Fps();
    void clipsContainRedundantKeys();
    void clipsUseEveryInterpolation();
    void walkLooksLikeAWalk();
    void passesTheKhronosValidator();

private:
    int node(const char* name) const;
    const Clip* clip(const char* name) const;
    Character m_character;
};

void TestResourcesSample::initTestCase()
{
    const QString path = test::samplePath();
    QVERIFY2(QFileInfo(path).isFile(), qPrintable(path + QStringLiteral(" is missing")));
    Result<Character> loaded = loadCharacter(path.toStdString());
    QVERIFY2(loaded.ok(), loaded.ok() ? "" : loaded.error().toString().c_str());
    m_character = std::move(loaded).value();
}

int TestResourcesSample::node(const char* name) const
{
    for (std::size_t i = 0; i < m_character.nodes.size(); ++i)
        if (m_character.nodes[i].name == name)
            return static_cast<int>(i);
    return -1;
}

const Clip* TestResourcesSample::clip(const char* name) const
{
    for (const Clip& c : m_character.clips)
        if (c.name == name)
            return &c;
    return nullptr;
}

void TestResourcesSample::fileIsSmall()
{
    QVERIFY(QFileInfo(test::samplePath()).size() < 1536 * 1024);
}

void TestResourcesSample::meshIsAFewThousandSkinnedVertices()
{
    QCOMPARE(m_character.skins.size(), std::size_t(1));
    QCOMPARE(m_character.skinnedMeshNodes().size(), std::size_t(1));
    const Node& meshNode = m_character.nodes[static_cast<std::size_t>(m_character.skinnedMeshNodes()[0])];
    const Primitive& p = m_character.meshes[static_cast<std::size_t>(meshNode.mesh)].primitives.at(0);
    QVERIFY(p.vertexCount() >= 2000 && p.vertexCount() <= 20000);
    QVERIFY(p.triangleCount() >= 2000);
    QCOMPARE(p.normals.size(), p.vertexCount());
    QVERIFY(p.isSkinned());
    QCOMPARE(p.influences, 4);
    QCOMPARE(p.truncatedVertices, 0u);
    QVERIFY(p.material >= 0);
    for (const glm::vec3& n : p.normals)
        QVERIFY(std::abs(glm::length(n) - 1.0f) < 1e-3f);
}

void TestResourcesSample::weightsAreNormalisedAndBlended()
{
    const Primitive& p = m_character.meshes.at(0).primitives.at(0);
    const std::size_t jointCount = m_character.skins[0].joints.size();
    std::size_t histogram[5] = {0, 0, 0, 0, 0};
    for (std::size_t v = 0; v < p.vertexCount(); ++v) {
        const glm::vec4 w = p.weights[v];
        QVERIFY(std::abs(w.x + w.y + w.z + w.w - 1.0f) < 1e-5f);
        int nonZero = 0;
        for (int i = 0; i < 4; ++i) {
            QVERIFY(w[i] >= 0.0f);
            QVERIFY(p.joints[v][i] < jointCount);
            nonZero += w[i] > 0.0f ? 1 : 0;
        }
        QVERIFY(nonZero >= 1);
        ++histogram[nonZero];
    }
    // Smooth weights: plenty of vertices blend 2, 3 and 4 joints.
    QVERIFY(histogram[2] > 200);
    QVERIFY(histogram[3] + histogram[4] > 200);
    QVERIFY(histogram[4] > 20);
}

void TestResourcesSample::bodyIsHumanSized()
{
    const Primitive& p = m_character.meshes.at(0).primitives.at(0);
    glm::vec3 lo(1e9f);
    glm::vec3 hi(-1e9f);
    for (const glm::vec3& v : p.positions) {
        lo = glm::min(lo, v);
        hi = glm::max(hi, v);
    }
    QVERIFY(lo.y > -0.02f && lo.y < 0.03f); // stands on y = 0
    QVERIFY(hi.y > 1.7f && hi.y < 1.9f);    // about 1.8 m tall, y up
    QVERIFY(hi.x - lo.x > 1.5f);            // T-pose: arms out along x
    QVERIFY(hi.z > -lo.z);                  // the feet and nose point to +z
}

void TestResourcesSample::namesAreItsOwnConvention()
{
    for (const Node& n : m_character.nodes) {
        QVERIFY(!n.name.empty());
        QVERIFY2(!parseHumanoidBoneType(n.name).has_value(), n.name.c_str());
        for (HumanoidBoneType type : allHumanoidBoneTypes())
            QVERIFY2(lower(n.name) != lower(std::string(toString(type))), n.name.c_str());
        QVERIFY2(lower(n.name).find("mixamo") == std::string::npos, n.name.c_str());
    }
}

void TestResourcesSample::skeletonHasFingersTwistAndIkBones()
{
    const Skin& skin = m_character.skins[0];
    QVERIFY(skin.joints.size() >= 40);
    const Primitive& p = m_character.meshes.at(0).primitives.at(0);
    std::vector<float> jointWeight(skin.joints.size(), 0.0f);
    for (std::size_t v = 0; v < p.vertexCount(); ++v)
        for (int i = 0; i < 4; ++i)
            jointWeight[p.joints[v][i]] += p.weights[v][i];
    const auto weightOf = [&](int nodeIndex) {
        const auto it = std::find(skin.joints.begin(), skin.joints.end(), nodeIndex);
        return it == skin.joints.end() ? -1.0f : jointWeight[static_cast<std::size_t>(it - skin.joints.begin())];
    };

    for (const char* hand : {"Hnd_Lf", "Hnd_Rt"}) {
        const int h = node(hand);
        QVERIFY2(h >= 0, hand);
        // At least 3 fingers of at least 2 weighted bones each.
        int fingers = 0;
        for (int child : m_character.nodes[static_cast<std::size_t>(h)].children) {
            const Node& c = m_character.nodes[static_cast<std::size_t>(child)];
            if (!c.children.empty() && weightOf(child) > 0.0f && weightOf(c.children[0]) > 0.0f)
                ++fingers;
        }
        QVERIFY(fingers >= 3);
    }
    for (const auto& [twist, forearm] : {std::pair{"Arm_Twist_Lf", "Arm_Low_Lf"}, {"Arm_Twist_Rt", "Arm_Low_Rt"}}) {
        const int t = node(twist);
        QVERIFY2(t >= 0, twist);
        QCOMPARE(m_character.nodes[static_cast<std::size_t>(t)].parent, node(forearm));
        QVERIFY(weightOf(t) > 10.0f); // weighted, not a mere helper
    }
    for (const char* helper : {"Ft_IK_Lf", "Ft_IK_Rt", "Arm_Pole_Lf", "Arm_Pole_Rt"}) {
        const int h = node(helper);
        QVERIFY2(h >= 0, helper);
        QCOMPARE(weightOf(h), 0.0f); // in the skin, but weights nothing
    }
    for (const char* required : {"Pelvis", "Spn_01", "Spn_02", "Spn_03", "Nck", "Hd", "Clav_Lf", "Arm_Up_Lf",
                                 "Leg_Up_Rt", "Leg_Low_Rt", "Ft_Rt", "Toe_Rt"})
        QVERIFY2(node(required) >= 0, required);
}

void TestResourcesSample::inverseBindMatricesMatchRestPose()
{
    const PoseEvaluator evaluator(m_character);
    std::vector<Transform> local(evaluator.nodeCount());
    std::vector<glm::mat4> world(evaluator.nodeCount());
    evaluator.restPose(local);
    evaluator.computeWorldMatrices(local, world);
    const Skin& skin = m_character.skins[0];
    QCOMPARE(skin.inverseBindMatrices.size(), skin.joints.size());
    for (std::size_t j = 0; j < skin.joints.size(); ++j) {
        const glm::mat4 m = world[static_cast<std::size_t>(skin.joints[j])] * skin.inverseBindMatrices[j];
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                QVERIFY(std::abs(m[c][r] - (c == r ? 1.0f : 0.0f)) < 1e-5f);
    }
}

void TestResourcesSample::clipsExistAndAreBakedAt30Fps()
{
    for (const char* name : {"Walk", "Idle", "Wave"}) {
        const Clip* c = clip(name);
        QVERIFY2(c != nullptr, name);
        QVERIFY(c->duration() >= 1.0f);
        QVERIFY(c->channels.size() >= 40);
        bool anEveryFrameChannel = false;
        for (const Channel& ch : c->channels) {
            QVERIFY(ch.keyCount() >= 1);
            bool everyFrame = ch.keyCount() > 10;
            for (std::size_t k = 0; k < ch.keyCount(); ++k) {
                const float t = ch.times[k];
                // A key is on the 30 fps grid, or an extra key right after a grid key.
                const bool extra = k > 0 && t - ch.times[k - 1] < kSubFrame && onFrameGrid(ch.times[k - 1]);
                QVERIFY2(onFrameGrid(t) || extra, qPrintable(QStringLiteral("%1: key at %2").arg(name).arg(t)));
                if (k > 0 && !extra && std::abs(t - ch.times[k - 1] - kFrame) > 1e-4f)
                    everyFrame = false;
            }
            anEveryFrameChannel = anEveryFrameChannel || everyFrame;
        }
        QVERIFY(anEveryFrameChannel);
    }
}

void TestResourcesSample::clipsContainRedundantKeys()
{
    for (const char* name : {"Walk", "Idle"}) {
        const Clip* c = clip(name);
        QVERIFY(c != nullptr);
        std::size_t constantChannels = 0; // keyed on every frame, never changing
        std::size_t doubledKeys = 0;      // a second key under 2 ms later with the same value
        std::size_t cuts = 0;             // a second key under 2 ms later with a different value
        for (const Channel& ch : c->channels) {
            if (ch.keyCount() >= 10 && longestConstantRun(ch) == ch.keyCount())
                ++constantChannels;
            for (std::size_t k = 1; k < ch.keyCount(); ++k)
                if (ch.times[k] - ch.times[k - 1] < kSubFrame)
                    ++(sameValue(ch, k, k - 1) ? doubledKeys : cuts);
        }
        QVERIFY2(constantChannels >= 10, name);
        QVERIFY2(doubledKeys >= 1, name);
        if (std::string(name) == "Idle")
            QVERIFY(cuts >= 1); // the head's glance
    }
}

void TestResourcesSample::clipsUseEveryInterpolation()
{
    int counts[3] = {0, 0, 0};
    for (const Clip& c : m_character.clips)
        for (const Channel& ch : c.channels)
            ++counts[static_cast<int>(ch.interpolation)];
    QVERIFY(counts[static_cast<int>(Interpolation::Step)] >= 1);
    QVERIFY(counts[static_cast<int>(Interpolation::Linear)] >= 1);
    QVERIFY(counts[static_cast<int>(Interpolation::CubicSpline)] >= 1);
}

void TestResourcesSample::walkLooksLikeAWalk()
{
    const Clip* walk = clip("Walk");
    QVERIFY(walk != nullptr);
    const PoseEvaluator evaluator(m_character);
    std::vector<Transform> local(evaluator.nodeCount());
    std::vector<glm::mat4> world(evaluator.nodeCount());
    const auto at = [&](float t, const char* name) {
        evaluator.samplePose(*walk, t, local);
        evaluator.computeWorldMatrices(local, world);
        return glm::vec3(world[static_cast<std::size_t>(node(name))][3]);
    };
    const float half = walk->duration() / 2.0f;
    // Legs swing opposite: the left ankle leads at the start, the right one half a cycle later.
    QVERIFY(at(0.0f, "Ft_Lf").z - at(0.0f, "Ft_Rt").z > 0.2f);
    QVERIFY(at(half, "Ft_Rt").z - at(half, "Ft_Lf").z > 0.2f);
    // Arms counter-swing: the right hand leads when the left foot does.
    QVERIFY(at(0.0f, "Hnd_Rt").z - at(0.0f, "Hnd_Lf").z > 0.1f);
    QVERIFY(at(half, "Hnd_Lf").z - at(half, "Hnd_Rt").z > 0.1f);
    // The hips bob.
    float lowest = 10.0f;
    float highest = -10.0f;
    for (int f = 0; f <= 33; ++f) {
        const float y = at(static_cast<float>(f) * kFrame, "Pelvis").y;
        lowest = std::min(lowest, y);
        highest = std::max(highest, y);
    }
    QVERIFY(highest - lowest > 0.01f);
    // The foot IK targets follow the ankles.
    for (float t : {0.0f, 0.3f, half})
        QVERIFY(glm::length(at(t, "Ft_IK_Lf") - at(t, "Ft_Lf")) < 0.01f);
}

void TestResourcesSample::passesTheKhronosValidator()
{
    const QString validator = qEnvironmentVariable("RIGSCOPE_GLTF_VALIDATOR");
    if (validator.isEmpty())
        QSKIP("RIGSCOPE_GLTF_VALIDATOR is not set (packaging/test.sh sets it)");
    QProcess node;
    node.start(QStringLiteral("node"), {validator, test::samplePath()});
    QVERIFY(node.waitForFinished(120000));
    const QByteArray out = node.readAllStandardOutput();
    const QJsonObject report = QJsonDocument::fromJson(out).object();
    QVERIFY2(report.contains(QStringLiteral("errors")), out.constData());
    QCOMPARE(report.value(QStringLiteral("errors")).toInt(), 0);
    QCOMPARE(report.value(QStringLiteral("warnings")).toInt(), 0);
}

QTEST_GUILESS_MAIN(TestResourcesSample)
#include "test_resources_sample.moc"
