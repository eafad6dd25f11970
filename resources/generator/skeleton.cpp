#include "skeleton.h"

#include <cstdio>
#include <cstdlib>

namespace sample {

namespace {

class SkeletonBuilder {
public:
    // A weighted joint; its envelope runs from its position to `tail`.
    int bone(const std::string& name, const std::string& parent, glm::vec3 position, glm::vec3 tail, float reach)
    {
        Joint j;
        j.name = name;
        j.parent = parent.empty() ? -1 : m_skeleton.require(parent);
        j.position = position;
        j.weighted = true;
        j.tail = tail;
        j.reach = reach;
        m_skeleton.joints.push_back(j);
        return static_cast<int>(m_skeleton.joints.size()) - 1;
    }
    // An unweighted helper joint (root, IK target, pole, end site).
    int helper(const std::string& name, const std::string& parent, glm::vec3 position)
    {
        Joint j;
        j.name = name;
        j.parent = parent.empty() ? -1 : m_skeleton.require(parent);
        j.position = position;
        j.tail = position;
        m_skeleton.joints.push_back(j);
        return static_cast<int>(m_skeleton.joints.size()) - 1;
    }
    Skeleton take() { return std::move(m_skeleton); }

private:
    Skeleton m_skeleton;
};

struct FingerSpec {
    const char* code;
    glm::vec3 base;      // left hand, model space
    glm::vec3 direction; // unit, left hand
    float lengths[2];    // proximal, distal bone lengths
    float tip;           // distal bone's envelope beyond its joint
    float reach;
};

// The left hand's fingers; the right hand mirrors them in x.
const FingerSpec kFingers[] = {
    {"Thb", {0.725f, 1.428f, 0.035f}, {0.53f, -0.18f, 0.83f}, {0.040f, 0.034f}, 0.028f, 0.013f},
    {"Idx", {0.800f, 1.440f, 0.030f}, {1.0f, 0.0f, 0.0f}, {0.046f, 0.040f}, 0.026f, 0.011f},
    {"Mid", {0.802f, 1.440f, 0.010f}, {1.0f, 0.0f, 0.0f}, {0.050f, 0.044f}, 0.028f, 0.011f},
    {"Rng", {0.800f, 1.440f, -0.010f}, {1.0f, 0.0f, 0.0f}, {0.046f, 0.040f}, 0.026f, 0.011f},
    {"Pnk", {0.794f, 1.440f, -0.028f}, {1.0f, 0.0f, 0.0f}, {0.036f, 0.030f}, 0.022f, 0.010f},
};

glm::vec3 mirror(glm::vec3 p, float side)
{
    return {p.x * side, p.y, p.z};
}

void addArm(SkeletonBuilder& b, const char* side, float s)
{
    const std::string sfx = std::string("_") + side;
    const auto m = [s](glm::vec3 p) { return mirror(p, s); };
    b.bone("Clav" + sfx, "Spn_03", m({0.030f, 1.450f, 0.0f}), m({0.175f, 1.440f, 0.0f}), 0.055f);
    b.bone("Arm_Up" + sfx, "Clav" + sfx, m({0.180f, 1.440f, 0.0f}), m({0.460f, 1.440f, 0.0f}), 0.060f);
    b.bone("Arm_Low" + sfx, "Arm_Up" + sfx, m({0.460f, 1.440f, 0.0f}), m({0.580f, 1.440f, 0.0f}), 0.048f);
    // The twist bone sits half way down the forearm and takes the wrist half of it.
    b.bone("Arm_Twist" + sfx, "Arm_Low" + sfx, m({0.580f, 1.440f, 0.0f}), m({0.700f, 1.440f, 0.0f}), 0.042f);
    b.bone("Hnd" + sfx, "Arm_Twist" + sfx, m({0.700f, 1.440f, 0.0f}), m({0.790f, 1.440f, 0.0f}), 0.035f);
    for (const FingerSpec& f : kFingers) {
        const std::string name = std::string("Fng_") + f.code;
        const glm::vec3 p0 = f.base;
        const glm::vec3 p1 = p0 + f.direction * f.lengths[0];
        const glm::vec3 p2 = p1 + f.direction * f.lengths[1];
        b.bone(name + "_01" + sfx, "Hnd" + sfx, m(p0), m(p1), f.reach);
        b.bone(name + "_02" + sfx, name + "_01" + sfx, m(p1), m(p2 + f.direction * f.tip), f.reach);
    }
}

void addLeg(SkeletonBuilder& b, const char* side, float s)
{
    const std::string sfx = std::string("_") + side;
    const auto m = [s](glm::vec3 p) { return mirror(p, s); };
    b.bone("Leg_Up" + sfx, "Pelvis", m({0.100f, 0.930f, 0.0f}), m({0.100f, 0.500f, 0.010f}), 0.085f);
    b.bone("Leg_Low" + sfx, "Leg_Up" + sfx, m({0.100f, 0.500f, 0.010f}), m({0.100f, 0.080f, -0.020f}), 0.065f);
    b.bone("Ft" + sfx, "Leg_Low" + sfx, m({0.100f, 0.080f, -0.020f}), m({0.100f, 0.030f, 0.120f}), 0.055f);
    b.bone("Toe" + sfx, "Ft" + sfx, m({0.100f, 0.030f, 0.120f}), m({0.100f, 0.022f, 0.190f}), 0.045f);
}

} // namespace

int Skeleton::find(std::string_view name) const
{
    for (std::size_t i = 0; i < joints.size(); ++i)
        if (joints[i].name == name)
            return static_cast<int>(i);
    return -1;
}

int Skeleton::require(std::string_view name) const
{
    const int i = find(name);
    if (i < 0) {
        std::fprintf(stderr, "rigscope-make-sample: no joint named %.*s\n", static_cast<int>(name.size()), name.data());
        std::abort();
    }
    return i;
}

glm::vec3 Skeleton::localTranslation(int joint) const
{
    const Joint& j = joints[static_cast<std::size_t>(joint)];
    return j.parent < 0 ? j.position : j.position - joints[static_cast<std::size_t>(j.parent)].position;
}

Skeleton buildSkeleton()
{
    SkeletonBuilder b;
    b.helper("Root_Ctrl", "", {0.0f, 0.0f, 0.0f});
    // The pelvis envelope points down into the hips, as most rigs weight them.
    b.bone("Pelvis", "Root_Ctrl", {0.0f, 0.980f, 0.0f}, {0.0f, 0.880f, 0.0f}, 0.150f);
    b.bone("Spn_01", "Pelvis", {0.0f, 1.060f, 0.0f}, {0.0f, 1.180f, 0.0f}, 0.140f);
    b.bone("Spn_02", "Spn_01", {0.0f, 1.180f, 0.0f}, {0.0f, 1.300f, 0.0f}, 0.150f);
    b.bone("Spn_03", "Spn_02", {0.0f, 1.300f, 0.0f}, {0.0f, 1.480f, 0.0f}, 0.160f);
    b.bone("Nck", "Spn_03", {0.0f, 1.500f, 0.0f}, {0.0f, 1.600f, 0.0f}, 0.055f);
    b.bone("Hd", "Nck", {0.0f, 1.600f, 0.0f}, {0.0f, 1.740f, 0.015f}, 0.110f);
    b.helper("Hd_End", "Hd", {0.0f, 1.815f, 0.015f});
    addArm(b, "Lf", 1.0f);
    addArm(b, "Rt", -1.0f);
    addLeg(b, "Lf", 1.0f);
    addLeg(b, "Rt", -1.0f);
    // IK helpers: foot targets at the ankles and elbow poles behind the elbows, all under the root so
    // that an IK solver could drive the limbs from them. They carry no skin weight.
    b.helper("Ft_IK_Lf", "Root_Ctrl", {0.100f, 0.080f, -0.020f});
    b.helper("Ft_IK_Rt", "Root_Ctrl", {-0.100f, 0.080f, -0.020f});
    b.helper("Arm_Pole_Lf", "Root_Ctrl", {0.460f, 1.440f, -0.350f});
    b.helper("Arm_Pole_Rt", "Root_Ctrl", {-0.460f, 1.440f, -0.350f});
    return b.take();
}

} // namespace sample
