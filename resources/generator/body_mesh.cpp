#include "body_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace sample {

namespace {

constexpr float kPi = 3.14159265358979f;

// One cross-section of a part: an ellipse around `center` with radii along the part's two ring axes.
struct Ring {
    glm::vec3 center;
    float ra;
    float rb;
};

// A closed tube: rings from first to last, closed by a pole vertex beyond each end.
struct Part {
    std::vector<Ring> rings;
    glm::vec3 startPole{0.0f};
    glm::vec3 endPole{0.0f};
    glm::vec3 axisA{1, 0, 0}; // ring axes, perpendicular to the tube
    glm::vec3 axisB{0, 0, 1};
    int segments = 16;
    std::vector<std::string> bones; // joints this part's vertices may be weighted to
};

// Catmull-Rom through profile keys, sampled at `count` rings evenly spaced in the key parameter, so
// that a handful of hand-placed keys gives a smooth silhouette.
std::vector<Ring> smoothProfile(const std::vector<Ring>& keys, int count)
{
    std::vector<Ring> out;
    const int n = static_cast<int>(keys.size());
    for (int i = 0; i < count; ++i) {
        const float s = static_cast<float>(i) / static_cast<float>(count - 1) * static_cast<float>(n - 1);
        const int k = std::min(static_cast<int>(s), n - 2);
        const float u = s - static_cast<float>(k);
        const Ring& p0 = keys[static_cast<std::size_t>(std::max(k - 1, 0))];
        const Ring& p1 = keys[static_cast<std::size_t>(k)];
        const Ring& p2 = keys[static_cast<std::size_t>(k + 1)];
        const Ring& p3 = keys[static_cast<std::size_t>(std::min(k + 2, n - 1))];
        const auto cr = [u](auto a, auto b, auto c, auto d) {
            return 0.5f * ((2.0f * b) + (c - a) * u + (2.0f * a - 5.0f * b + 4.0f * c - d) * u * u +
                           (3.0f * b - a - 3.0f * c + d) * u * u * u);
        };
        out.push_back({cr(p0.center, p1.center, p2.center, p3.center), cr(p0.ra, p1.ra, p2.ra, p3.ra),
                       cr(p0.rb, p1.rb, p2.rb, p3.rb)});
    }
    return out;
}

// Rounds both ends of a tube with quarter-ellipse rings (a capsule) and sets the poles.
void roundEnds(Part& part, int capRings, float depthScale = 1.0f)
{
    const glm::vec3 dir = glm::normalize(part.rings.back().center - part.rings.front().center);
    const Ring first = part.rings.front();
    const Ring last = part.rings.back();
    std::vector<Ring> rings;
    const auto cap = [&](const Ring& end, float sign, bool prepend) {
        const float depth = 0.5f * (end.ra + end.rb) * depthScale;
        for (int j = 1; j < capRings; ++j) {
            const int jj = prepend ? capRings - j : j;
            const float phi = 0.5f * kPi * static_cast<float>(jj) / static_cast<float>(capRings);
            rings.push_back(
                {end.center + sign * dir * (depth * std::sin(phi)), end.ra * std::cos(phi), end.rb * std::cos(phi)});
        }
        return end.center + sign * dir * depth;
    };
    part.startPole = cap(first, -1.0f, true);
    rings.insert(rings.end(), part.rings.begin(), part.rings.end());
    part.endPole = cap(last, 1.0f, false);
    part.rings = std::move(rings);
}

// An ellipsoid as a tube of rings stacked along y, closed by poles at its bottom and top.
Part ellipsoid(glm::vec3 center, glm::vec3 radii, int rings, int segments, std::vector<std::string> bones)
{
    Part p;
    for (int i = 1; i < rings; ++i) {
        const float phi = kPi * static_cast<float>(i) / static_cast<float>(rings);
        p.rings.push_back({center + glm::vec3(0.0f, -radii.y * std::cos(phi), 0.0f), radii.x * std::sin(phi),
                           radii.z * std::sin(phi)});
    }
    p.startPole = center - glm::vec3(0.0f, radii.y, 0.0f);
    p.endPole = center + glm::vec3(0.0f, radii.y, 0.0f);
    p.axisA = {1, 0, 0};
    p.axisB = {0, 0, 1};
    p.segments = segments;
    p.bones = std::move(bones);
    return p;
}

float distanceToSegment(glm::vec3 p, glm::vec3 a, glm::vec3 b)
{
    const glm::vec3 ab = b - a;
    const float len2 = glm::dot(ab, ab);
    const float t = len2 > 0.0f ? std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
    return glm::length(p - (a + t * ab));
}

// Envelope weighting: each candidate joint's pull falls off with the distance to its segment measured
// in its own reach, so a thin finger bone does not pull the palm and the wide spine does not lose the
// chest to the clavicle. Keeps the 4 strongest, drops the negligible ones, renormalises.
void skinVertex(const Skeleton& skeleton, const std::vector<int>& candidates, glm::vec3 p, glm::u16vec4& joints,
                glm::vec4& weights)
{
    std::vector<std::pair<float, int>> pulls;
    for (int j : candidates) {
        const Joint& joint = skeleton.joints[static_cast<std::size_t>(j)];
        const float d = distanceToSegment(p, joint.position, joint.tail) / joint.reach;
        const float w = 1.0f / ((d * d + 0.05f) * (d * d + 0.05f));
        pulls.emplace_back(w, j);
    }
    // Ties broken by joint index so that the output never depends on sort stability.
    std::sort(pulls.begin(), pulls.end(), [](const auto& a, const auto& b) {
        return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    pulls.resize(std::min<std::size_t>(pulls.size(), 4));
    float total = 0.0f;
    for (const auto& pw : pulls)
        total += pw.first;
    // Influences under 2% are noise a rigger would have pruned.
    std::erase_if(pulls, [total](const auto& pw) { return pw.first < 0.02f * total; });
    total = 0.0f;
    for (const auto& pw : pulls)
        total += pw.first;
    joints = glm::u16vec4(0);
    weights = glm::vec4(0.0f);
    for (std::size_t i = 0; i < pulls.size(); ++i) {
        joints[static_cast<int>(i)] = static_cast<std::uint16_t>(pulls[i].second);
        weights[static_cast<int>(i)] = pulls[i].first / total;
    }
}

void appendPart(const Skeleton& skeleton, const Part& part, BodyMesh& mesh)
{
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    const int segs = part.segments;
    const int rings = static_cast<int>(part.rings.size());
    const glm::vec3 dir = part.endPole - part.startPole;
    // Winding: with axisA x axisB along the tube, (ring, seg) -> (ring, seg+1) -> (ring+1, seg+1) faces out.
    const bool flip = glm::dot(glm::cross(part.axisA, part.axisB), dir) < 0.0f;

    for (const Ring& r : part.rings)
        for (int s = 0; s < segs; ++s) {
            const float theta = 2.0f * kPi * static_cast<float>(s) / static_cast<float>(segs);
            mesh.positions.push_back(r.center + std::cos(theta) * r.ra * part.axisA +
                                     std::sin(theta) * r.rb * part.axisB);
        }
    const std::uint32_t startPole = base + static_cast<std::uint32_t>(rings * segs);
    mesh.positions.push_back(part.startPole);
    mesh.positions.push_back(part.endPole);

    const auto tri = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        if (flip)
            std::swap(b, c);
        mesh.indices.insert(mesh.indices.end(), {a, b, c});
    };
    const auto at = [&](int ring, int seg) { return base + static_cast<std::uint32_t>(ring * segs + (seg % segs)); };
    for (int r = 0; r + 1 < rings; ++r)
        for (int s = 0; s < segs; ++s) {
            tri(at(r, s), at(r, s + 1), at(r + 1, s + 1));
            tri(at(r, s), at(r + 1, s + 1), at(r + 1, s));
        }
    for (int s = 0; s < segs; ++s) {
        tri(startPole, at(0, s + 1), at(0, s));
        tri(startPole + 1, at(rings - 1, s), at(rings - 1, s + 1));
    }

    std::vector<int> candidates;
    for (const std::string& name : part.bones)
        candidates.push_back(skeleton.require(name));
    mesh.joints.resize(mesh.positions.size());
    mesh.weights.resize(mesh.positions.size());
    for (std::size_t v = base; v < mesh.positions.size(); ++v)
        skinVertex(skeleton, candidates, mesh.positions[v], mesh.joints[v], mesh.weights[v]);
}

// Area-weighted face normals accumulated per vertex: smooth shading across each part.
void computeNormals(BodyMesh& mesh)
{
    mesh.normals.assign(mesh.positions.size(), glm::vec3(0.0f));
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        const std::uint32_t a = mesh.indices[i], b = mesh.indices[i + 1], c = mesh.indices[i + 2];
        const glm::vec3 n = glm::cross(mesh.positions[b] - mesh.positions[a], mesh.positions[c] - mesh.positions[a]);
        mesh.normals[a] += n;
        mesh.normals[b] += n;
        mesh.normals[c] += n;
    }
    for (glm::vec3& n : mesh.normals)
        n = glm::length(n) > 0.0f ? glm::normalize(n) : glm::vec3(0, 1, 0);
}

Part torso()
{
    Part p;
    // y, half width (x), half depth (z), with the chest a little forward of the spine.
    p.rings = smoothProfile({{{0, 0.880f, 0.000f}, 0.150f, 0.100f},
                             {{0, 0.960f, -0.005f}, 0.170f, 0.112f},
                             {{0, 1.040f, 0.000f}, 0.158f, 0.104f},
                             {{0, 1.120f, 0.005f}, 0.145f, 0.098f},
                             {{0, 1.220f, 0.012f}, 0.158f, 0.108f},
                             {{0, 1.320f, 0.015f}, 0.172f, 0.116f},
                             {{0, 1.400f, 0.008f}, 0.180f, 0.106f},
                             {{0, 1.460f, 0.000f}, 0.160f, 0.085f},
                             {{0, 1.500f, 0.000f}, 0.090f, 0.060f}},
                            26);
    roundEnds(p, 4, 0.35f);
    p.segments = 28;
    p.bones = {"Pelvis", "Spn_01", "Spn_02", "Spn_03", "Nck", "Clav_Lf", "Clav_Rt", "Leg_Up_Lf", "Leg_Up_Rt"};
    return p;
}

Part neck()
{
    Part p;
    p.rings = smoothProfile({{{0, 1.450f, 0.000f}, 0.058f, 0.055f},
                             {{0, 1.540f, 0.005f}, 0.050f, 0.048f},
                             {{0, 1.640f, 0.010f}, 0.052f, 0.050f}},
                            10);
    roundEnds(p, 3, 0.5f);
    p.segments = 16;
    p.bones = {"Spn_03", "Nck", "Hd"};
    return p;
}

Part arm(float s, const std::string& side)
{
    Part p;
    const auto c = [s](float x) { return glm::vec3(x * s, 1.440f, 0.0f); };
    // radii: vertical (y), horizontal (z); biceps, elbow, forearm swell, wrist.
    p.rings = smoothProfile({{c(0.130f), 0.062f, 0.060f},
                             {c(0.220f), 0.056f, 0.055f},
                             {c(0.320f), 0.050f, 0.047f},
                             {c(0.460f), 0.040f, 0.040f},
                             {c(0.530f), 0.042f, 0.040f},
                             {c(0.620f), 0.034f, 0.032f},
                             {c(0.700f), 0.026f, 0.030f}},
                            32);
    roundEnds(p, 3, 0.6f);
    p.axisA = {0, 1, 0};
    p.axisB = {0, 0, 1};
    p.segments = 16;
    p.bones = {"Spn_03", "Clav" + side, "Arm_Up" + side, "Arm_Low" + side, "Arm_Twist" + side, "Hnd" + side};
    return p;
}

Part palm(float s, const std::string& side)
{
    Part p;
    const auto c = [s](float x) { return glm::vec3(x * s, 1.440f, 0.0f); };
    p.rings = smoothProfile({{c(0.695f), 0.016f, 0.030f}, {c(0.750f), 0.018f, 0.044f}, {c(0.805f), 0.015f, 0.045f}}, 8);
    roundEnds(p, 3, 0.5f);
    p.axisA = {0, 1, 0};
    p.axisB = {0, 0, 1};
    p.segments = 16;
    p.bones = {"Arm_Twist" + side,  "Hnd" + side,        "Fng_Thb_01" + side, "Fng_Idx_01" + side,
               "Fng_Mid_01" + side, "Fng_Rng_01" + side, "Fng_Pnk_01" + side};
    return p;
}

Part finger(const Skeleton& sk, const std::string& code, const std::string& side)
{
    const Joint& j0 = sk.joints[static_cast<std::size_t>(sk.require("Fng_" + code + "_01" + side))];
    const Joint& j1 = sk.joints[static_cast<std::size_t>(sk.require("Fng_" + code + "_02" + side))];
    const float r = code == "Thb" ? 0.0105f : (code == "Pnk" ? 0.0075f : 0.0088f);
    Part p;
    p.rings =
        smoothProfile({{j0.position, r, r}, {j1.position, r * 0.92f, r * 0.92f}, {j1.tail, r * 0.8f, r * 0.8f}}, 10);
    roundEnds(p, 3, 0.8f);
    const glm::vec3 dir = glm::normalize(j1.tail - j0.position);
    p.axisA = glm::normalize(glm::cross(dir, glm::vec3(0, 0, 1)));
    if (glm::length(glm::cross(dir, glm::vec3(0, 0, 1))) < 0.5f)
        p.axisA = glm::normalize(glm::cross(dir, glm::vec3(0, 1, 0)));
    p.axisB = glm::normalize(glm::cross(dir, p.axisA));
    p.segments = 8;
    p.bones = {"Hnd" + side, "Fng_" + code + "_01" + side, "Fng_" + code + "_02" + side};
    return p;
}

Part leg(float s, const std::string& side)
{
    Part p;
    const auto c = [s](float y, float z) { return glm::vec3(0.100f * s, y, z); };
    // The top ring stays inside the hips so that the thigh grows out of the torso without a step.
    p.rings = smoothProfile({{c(0.980f, 0.000f), 0.070f, 0.080f},
                             {c(0.860f, 0.004f), 0.084f, 0.088f},
                             {c(0.640f, 0.008f), 0.064f, 0.066f},
                             {c(0.500f, 0.010f), 0.052f, 0.056f},
                             {c(0.380f, 0.000f), 0.054f, 0.060f},
                             {c(0.220f, -0.012f), 0.040f, 0.044f},
                             {c(0.090f, -0.020f), 0.034f, 0.036f}},
                            34);
    roundEnds(p, 3, 0.6f);
    p.segments = 18;
    p.bones = {"Pelvis", "Leg_Up" + side, "Leg_Low" + side, "Ft" + side};
    return p;
}

Part foot(float s, const std::string& side)
{
    Part p;
    const auto c = [s](float y, float z) { return glm::vec3(0.100f * s, y, z); };
    // radii: width (x), height (y), from heel to toe tip.
    p.rings = smoothProfile({{c(0.050f, -0.060f), 0.034f, 0.042f},
                             {c(0.060f, 0.010f), 0.044f, 0.055f},
                             {c(0.038f, 0.100f), 0.048f, 0.032f},
                             {c(0.028f, 0.175f), 0.040f, 0.020f}},
                            16);
    roundEnds(p, 3, 0.7f);
    p.axisA = {1, 0, 0};
    p.axisB = {0, 1, 0};
    p.segments = 16;
    p.bones = {"Leg_Low" + side, "Ft" + side, "Toe" + side};
    return p;
}

} // namespace

BodyMesh buildBodyMesh(const Skeleton& skeleton)
{
    BodyMesh mesh;
    appendPart(skeleton, torso(), mesh);
    appendPart(skeleton, neck(), mesh);
    appendPart(skeleton, ellipsoid({0.0f, 1.700f, 0.015f}, {0.085f, 0.115f, 0.100f}, 18, 24, {"Hd", "Nck"}), mesh);
    // The nose shows which way the character faces (+Z).
    appendPart(skeleton, ellipsoid({0.0f, 1.690f, 0.112f}, {0.014f, 0.024f, 0.020f}, 6, 8, {"Hd"}), mesh);
    for (const auto& [s, side] : std::array<std::pair<float, std::string>, 2>{{{1.0f, "_Lf"}, {-1.0f, "_Rt"}}}) {
        appendPart(skeleton, arm(s, side), mesh);
        appendPart(skeleton, palm(s, side), mesh);
        for (const char* code : {"Thb", "Idx", "Mid", "Rng", "Pnk"})
            appendPart(skeleton, finger(skeleton, code, side), mesh);
        appendPart(skeleton, leg(s, side), mesh);
        appendPart(skeleton, foot(s, side), mesh);
    }
    computeNormals(mesh);
    return mesh;
}

} // namespace sample
