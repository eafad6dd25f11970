#include "clips.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>

namespace sample {

namespace {

constexpr float kTwoPi = 6.28318530717959f;

// Local joint transforms of one frame. Rotations are relative to the (identity) rest rotation.
struct Pose {
    std::vector<glm::quat> rotation;
    std::vector<glm::vec3> translation;
};

using PoseFunction = std::function<void(float time, Pose& pose)>;

glm::quat rot(float degrees, glm::vec3 axis)
{
    return glm::angleAxis(glm::radians(degrees), axis);
}
glm::quat rotX(float degrees)
{
    return rot(degrees, {1, 0, 0});
}
glm::quat rotY(float degrees)
{
    return rot(degrees, {0, 1, 0});
}
glm::quat rotZ(float degrees)
{
    return rot(degrees, {0, 0, 1});
}

float smoothstep(float a, float b, float x)
{
    const float u = std::clamp((x - a) / (b - a), 0.0f, 1.0f);
    return u * u * (3.0f - 2.0f * u);
}

// Names of one side: side(s, "Arm_Up") is "Arm_Up_Lf" for s = +1 and "Arm_Up_Rt" for s = -1.
std::string side(float s, const std::string& part)
{
    return part + (s > 0.0f ? "_Lf" : "_Rt");
}

const char* const kFingerCodes[] = {"Thb", "Idx", "Mid", "Rng", "Pnk"};

// A relaxed hand: fingers curl towards the palm (palm faces -y in the T-pose, so the curl is about z).
void relaxFingers(const Skeleton& sk, float s, float amount, Pose& pose)
{
    for (const char* code : kFingerCodes) {
        const bool thumb = std::string(code) == "Thb";
        const float curl = (thumb ? 10.0f : 22.0f) * amount;
        pose.rotation[static_cast<std::size_t>(sk.require(side(s, std::string("Fng_") + code + "_01")))] =
            rotZ(-s * curl);
        pose.rotation[static_cast<std::size_t>(sk.require(side(s, std::string("Fng_") + code + "_02")))] =
            rotZ(-s * curl * 1.3f);
    }
}

// Arms hanging from the T-pose: the upper arm turns down about z, then swings about x.
glm::quat hangingArm(float s, float downDegrees, float forwardDegrees)
{
    return rotX(-forwardDegrees) * rotZ(-s * downDegrees);
}

glm::vec3 worldPosition(const Skeleton& sk, const Pose& pose, int joint)
{
    glm::mat4 m(1.0f);
    for (int j = joint; j >= 0; j = sk.joints[static_cast<std::size_t>(j)].parent) {
        const auto i = static_cast<std::size_t>(j);
        m = glm::translate(glm::mat4(1.0f), pose.translation[i]) * glm::mat4_cast(pose.rotation[i]) * m;
    }
    return glm::vec3(m[3]);
}

void walkPose(const Skeleton& sk, float duration, float t, Pose& pose)
{
    const float p = kTwoPi * t / duration;
    const auto R = [&](const std::string& name) -> glm::quat& {
        return pose.rotation[static_cast<std::size_t>(sk.require(name))];
    };
    // Left leg forward at p = 0 (heel strike), right leg forward at p = pi.
    const float swingLeft = 22.0f * std::cos(p);

    glm::vec3& hips = pose.translation[static_cast<std::size_t>(sk.require("Pelvis"))];
    // Lowest when the legs are spread (twice a cycle), leaning over the stance leg.
    hips.y -= 0.022f * (0.5f + 0.5f * std::cos(2.0f * p));
    hips.x += 0.014f * std::sin(p);
    R("Pelvis") = rotY(-6.0f * std::cos(p)) * rotZ(2.5f * std::sin(p));
    R("Spn_01") = rotY(2.0f * std::cos(p)) * rotX(3.0f);
    R("Spn_02") = rotY(2.5f * std::cos(p));
    R("Spn_03") = rotY(3.0f * std::cos(p)) * rotZ(-1.5f * std::sin(p));
    R("Nck") = rotY(-1.0f * std::cos(p));
    R("Hd") = rotX(-2.0f) * rotY(-0.5f * std::cos(p));

    for (float s : {1.0f, -1.0f}) {
        const float phase = s > 0.0f ? p : p + 0.5f * kTwoPi;
        const float swing = s > 0.0f ? swingLeft : -swingLeft;
        const float swingPhase = std::max(0.0f, -std::sin(phase)); // leg travelling forwards
        const float loading = std::sin(phase) > 0.0f ? std::max(0.0f, std::sin(2.0f * phase)) : 0.0f;
        const float knee = 4.0f + 48.0f * std::pow(swingPhase, 1.5f) + 8.0f * loading;
        const float behind = std::max(0.0f, -std::cos(phase));
        R(side(s, "Leg_Up")) = rotX(-swing) * rotZ(s * 1.5f);
        R(side(s, "Leg_Low")) = rotX(knee);
        R(side(s, "Ft")) = rotX(0.85f * (swing - knee));
        R(side(s, "Toe")) = rotX(-18.0f * behind * behind * behind);

        // The arm swings against the leg of its side.
        const float armSwing = -0.9f * swing;
        R(side(s, "Clav")) = rotZ(-s * 4.0f);
        R(side(s, "Arm_Up")) = hangingArm(s, 70.0f, armSwing);
        R(side(s, "Arm_Low")) = rotY(-s * (14.0f + 10.0f * std::max(0.0f, armSwing) / 20.0f));
        R(side(s, "Arm_Twist")) = rotX(s * 6.0f);
        R(side(s, "Hnd")) = rotZ(-s * 5.0f);
        relaxFingers(sk, s, 1.0f, pose);
    }
}

void idlePose(const Skeleton& sk, float duration, float t, Pose& pose)
{
    const float q = kTwoPi * t / duration;
    const auto R = [&](const std::string& name) -> glm::quat& {
        return pose.rotation[static_cast<std::size_t>(sk.require(name))];
    };
    glm::vec3& hips = pose.translation[static_cast<std::size_t>(sk.require("Pelvis"))];
    hips.x += 0.010f * std::sin(q);
    hips.y -= 0.004f + 0.003f * std::sin(2.0f * q);
    const float breath = std::sin(q);
    R("Pelvis") = rotZ(1.5f * std::sin(q));
    R("Spn_01") = rotZ(-0.6f * std::sin(q));
    R("Spn_02") = rotX(-1.2f * breath);
    R("Spn_03") = rotX(1.5f * breath) * rotZ(-0.8f * std::sin(q));
    R("Nck") = rotX(-0.5f * breath);
    // Glances aside at 1.5 s in one frame (a cut) and eases back by 2.7 s.
    const float glance = t > 1.5f ? 20.0f * (1.0f - smoothstep(1.5f, 2.7f, t)) : 0.0f;
    R("Hd") = rotY(3.0f * std::sin(q) + glance) * rotX(-0.6f * breath);
    for (float s : {1.0f, -1.0f}) {
        R(side(s, "Clav")) = rotZ(s * 1.5f * (0.5f + 0.5f * breath));
        R(side(s, "Arm_Up")) = hangingArm(s, 72.0f - 1.0f * breath, 1.5f * std::sin(q + 0.5f));
        R(side(s, "Arm_Low")) = rotY(-s * (10.0f + 2.0f * std::sin(q + 1.0f)));
        R(side(s, "Hnd")) = rotZ(-s * 6.0f);
        // The legs hold still: keyed every frame with the same values.
        R(side(s, "Leg_Up")) = rotZ(s * 2.0f);
        R(side(s, "Leg_Low")) = rotX(3.0f);
        R(side(s, "Ft")) = rotX(-1.5f) * rotZ(-s * 2.0f);
        relaxFingers(sk, s, 0.8f, pose);
    }
}

void wavePose(const Skeleton& sk, float duration, float t, Pose& pose)
{
    const auto R = [&](const std::string& name) -> glm::quat& {
        return pose.rotation[static_cast<std::size_t>(sk.require(name))];
    };
    const float raise = smoothstep(0.0f, 0.45f, t) * (1.0f - smoothstep(duration - 0.45f, duration, t));
    const float wave = raise * std::sin(kTwoPi * 2.5f * t); // 5 waves in 2 s
    R("Spn_03") = rotZ(3.0f * raise);
    R("Hd") = rotY(-12.0f * raise) * rotX(-3.0f * raise);
    // Right arm (s = -1) from hanging to raised 15 degrees above the horizontal, a little forward, with
    // the forearm upright and waving 20 degrees either side.
    R("Arm_Up_Rt") = glm::slerp(hangingArm(-1.0f, 70.0f, 0.0f), rotY(-15.0f) * rotZ(-15.0f), raise);
    R("Arm_Low_Rt") = rotZ(-(12.0f + 63.0f * raise + 20.0f * wave));
    R("Arm_Twist_Rt") = rotX(25.0f * wave);
    R("Hnd_Rt") = rotZ(-10.0f * raise);
    R("Clav_Rt") = rotZ(-8.0f * raise);
    // The right hand opens for the wave (a STEP track: it snaps open and shut).
    relaxFingers(sk, -1.0f, t > 0.3f && t < duration - 0.3f ? 0.0f : 1.0f, pose);
    R("Arm_Up_Lf") = hangingArm(1.0f, 72.0f, 0.0f);
    R("Arm_Low_Lf") = rotY(-10.0f);
    relaxFingers(sk, 1.0f, 0.8f, pose);
}

class ClipBaker {
public:
    ClipBaker(const Skeleton& skeleton, std::string name, int frames, PoseFunction poseAt)
        : m_skeleton(skeleton), m_poseAt(std::move(poseAt))
    {
        m_clip.name = std::move(name);
        for (int f = 0; f <= frames; ++f)
            m_times.push_back(static_cast<float>(f) / static_cast<float>(kFramesPerSecond));
        for (float t : m_times)
            m_poses.push_back(evaluate(t));
    }

    Pose evaluate(float t) const
    {
        Pose pose;
        for (std::size_t j = 0; j < m_skeleton.joints.size(); ++j) {
            pose.rotation.emplace_back(1.0f, 0.0f, 0.0f, 0.0f);
            pose.translation.push_back(m_skeleton.localTranslation(static_cast<int>(j)));
        }
        m_poseAt(t, pose);
        return pose;
    }

    // One key per frame of the joint's rotation (kept in one hemisphere so that slerp takes short arcs).
    Track& rotation(int joint, TrackInterpolation interpolation = TrackInterpolation::Linear)
    {
        Track track{joint, TrackPath::Rotation, interpolation, m_times, {}};
        glm::quat previous(1, 0, 0, 0);
        for (const Pose& pose : m_poses) {
            glm::quat q = glm::normalize(pose.rotation[static_cast<std::size_t>(joint)]);
            if (glm::dot(q, previous) < 0.0f)
                q = -q;
            previous = q;
            track.values.insert(track.values.end(), {q.x, q.y, q.z, q.w});
        }
        m_clip.tracks.push_back(std::move(track));
        return m_clip.tracks.back();
    }

    // One key per frame of a value computed from the pose (a local translation by default).
    Track& translation(int joint, TrackInterpolation interpolation = TrackInterpolation::Linear,
                       const std::function<glm::vec3(const Pose&)>& value = {})
    {
        Track track{joint, TrackPath::Translation, interpolation, m_times, {}};
        for (const Pose& pose : m_poses) {
            const glm::vec3 v = value ? value(pose) : pose.translation[static_cast<std::size_t>(joint)];
            track.values.insert(track.values.end(), {v.x, v.y, v.z});
        }
        m_clip.tracks.push_back(std::move(track));
        return m_clip.tracks.back();
    }

    // A CUBICSPLINE translation with a key every `step` frames; tangents are the exact time derivative
    // (central difference), so the spline reproduces the motion closely between its sparse keys.
    Track& cubicTranslation(int joint, int step)
    {
        Track track{joint, TrackPath::Translation, TrackInterpolation::CubicSpline, {}, {}};
        const float h = 1.0f / 1024.0f;
        for (std::size_t f = 0; f < m_times.size(); f += static_cast<std::size_t>(step)) {
            const float t = m_times[f];
            const glm::vec3 v = m_poses[f].translation[static_cast<std::size_t>(joint)];
            const glm::vec3 d = (evaluate(t + h).translation[static_cast<std::size_t>(joint)] -
                                 evaluate(t - h).translation[static_cast<std::size_t>(joint)]) /
                                (2.0f * h);
            track.times.push_back(t);
            track.values.insert(track.values.end(), {d.x, d.y, d.z, v.x, v.y, v.z, d.x, d.y, d.z});
        }
        m_clip.tracks.push_back(std::move(track));
        return m_clip.tracks.back();
    }

    // Inserts a key kSubFrameGap after frame `frame`: a copy of that frame's key (a doubled frame) or,
    // with `cut`, the pose just after the frame (a discontinuity).
    void insertAfterFrame(Track& track, int frame, bool cut)
    {
        const std::size_t components = track.path == TrackPath::Rotation ? 4 : 3;
        const auto k = static_cast<std::size_t>(frame);
        const float t = track.times[k] + kSubFrameGap;
        std::vector<float> value(track.values.begin() + static_cast<std::ptrdiff_t>(k * components),
                                 track.values.begin() + static_cast<std::ptrdiff_t>((k + 1) * components));
        if (cut) {
            const Pose after = evaluate(t);
            const auto j = static_cast<std::size_t>(track.joint);
            glm::quat q = glm::normalize(after.rotation[j]);
            const glm::quat before(value[3], value[0], value[1], value[2]);
            if (glm::dot(q, before) < 0.0f)
                q = -q;
            value = track.path == TrackPath::Rotation
                        ? std::vector<float>{q.x, q.y, q.z, q.w}
                        : std::vector<float>{after.translation[j].x, after.translation[j].y, after.translation[j].z};
        }
        track.times.insert(track.times.begin() + static_cast<std::ptrdiff_t>(k + 1), t);
        track.values.insert(track.values.begin() + static_cast<std::ptrdiff_t>((k + 1) * components), value.begin(),
                            value.end());
    }

    const Pose& pose(std::size_t frame) const { return m_poses[frame]; }
    ClipData take() { return std::move(m_clip); }

private:
    const Skeleton& m_skeleton;
    PoseFunction m_poseAt;
    std::vector<float> m_times;
    std::vector<Pose> m_poses;
    ClipData m_clip;
};

// Rotation tracks for every weighted joint: exporters key the whole skeleton, moving or not.
void keyAllWeightedRotations(const Skeleton& sk, ClipBaker& baker, const std::vector<std::string>& stepped = {})
{
    for (std::size_t j = 0; j < sk.joints.size(); ++j) {
        if (!sk.joints[j].weighted)
            continue;
        const bool step = std::find(stepped.begin(), stepped.end(), sk.joints[j].name) != stepped.end();
        baker.rotation(static_cast<int>(j), step ? TrackInterpolation::Step : TrackInterpolation::Linear);
    }
}

Track& findTrack(ClipData& clip, int joint, TrackPath path)
{
    for (Track& t : clip.tracks)
        if (t.joint == joint && t.path == path)
            return t;
    std::fprintf(stderr, "rigscope-make-sample: clip %s has no such track\n", clip.name.c_str());
    std::abort(); // a bug in this generator: callers ask for tracks they just made
}

ClipData bakeWalk(const Skeleton& sk)
{
    const int frames = 33; // 1.1 s: a relaxed walking cadence of about 109 steps a minute
    const float duration = static_cast<float>(frames) / kFramesPerSecond;
    ClipBaker baker(sk, "Walk", frames, [&sk, duration](float t, Pose& p) { walkPose(sk, duration, t, p); });
    const int pelvis = sk.require("Pelvis");
    baker.translation(pelvis);
    keyAllWeightedRotations(sk, baker);
    for (float s : {1.0f, -1.0f}) {
        const int ankle = sk.require(side(s, "Ft"));
        baker.translation(sk.require(side(s, "Ft_IK")), TrackInterpolation::Linear,
                          [&sk, ankle](const Pose& p) { return worldPosition(sk, p, ankle); });
        // The elbow pole sits 30 cm behind the elbow, baked stepped.
        const int elbow = sk.require(side(s, "Arm_Low"));
        baker.translation(sk.require(side(s, "Arm_Pole")), TrackInterpolation::Step, [&sk, elbow](const Pose& p) {
            return worldPosition(sk, p, elbow) + glm::vec3(0.0f, 0.0f, -0.30f);
        });
    }
    ClipData clip = baker.take();
    // Doubled frames: the mid-cycle key repeated 1 ms later with the same value.
    baker.insertAfterFrame(findTrack(clip, pelvis, TrackPath::Translation), 16, false);
    baker.insertAfterFrame(findTrack(clip, sk.require("Leg_Up_Lf"), TrackPath::Rotation), 16, false);
    baker.insertAfterFrame(findTrack(clip, sk.require("Fng_Idx_01_Lf"), TrackPath::Rotation), 8, false);
    return clip;
}

ClipData bakeIdle(const Skeleton& sk)
{
    const int frames = 90;
    const float duration = static_cast<float>(frames) / kFramesPerSecond;
    ClipBaker baker(sk, "Idle", frames, [&sk, duration](float t, Pose& p) { idlePose(sk, duration, t, p); });
    baker.cubicTranslation(sk.require("Pelvis"), 3);
    keyAllWeightedRotations(sk, baker);
    for (float s : {1.0f, -1.0f})
        baker.translation(sk.require(side(s, "Ft_IK")));
    ClipData clip = baker.take();
    baker.insertAfterFrame(findTrack(clip, sk.require("Hd"), TrackPath::Rotation), 45, true);
    baker.insertAfterFrame(findTrack(clip, sk.require("Leg_Low_Rt"), TrackPath::Rotation), 60, false);
    return clip;
}

ClipData bakeWave(const Skeleton& sk)
{
    const int frames = 60;
    const float duration = static_cast<float>(frames) / kFramesPerSecond;
    ClipBaker baker(sk, "Wave", frames, [&sk, duration](float t, Pose& p) { wavePose(sk, duration, t, p); });
    baker.translation(sk.require("Pelvis"));
    std::vector<std::string> stepped;
    for (const char* code : kFingerCodes)
        for (const char* segment : {"_01", "_02"})
            stepped.push_back(std::string("Fng_") + code + segment + "_Rt");
    keyAllWeightedRotations(sk, baker, stepped);
    ClipData clip = baker.take();
    baker.insertAfterFrame(findTrack(clip, sk.require("Arm_Up_Rt"), TrackPath::Rotation), 30, false);
    return clip;
}

} // namespace

std::vector<ClipData> buildClips(const Skeleton& skeleton)
{
    return {bakeWalk(skeleton), bakeIdle(skeleton), bakeWave(skeleton)};
}

} // namespace sample
