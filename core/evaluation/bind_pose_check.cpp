#include "core/evaluation/bind_pose_check.h"

#include <glm/gtc/matrix_access.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rigscope {

namespace {

std::string format(const char* pattern, double a, double b = 0.0)
{
    char text[64];
    std::snprintf(text, sizeof text, pattern, a, b);
    return text;
}

float distanceOutside(const glm::vec3& p, const Aabb& box)
{
    const glm::vec3 below = glm::max(box.min - p, glm::vec3(0.0f));
    const glm::vec3 above = glm::max(p - box.max, glm::vec3(0.0f));
    return glm::length(glm::max(below, above));
}

// The scale a matrix applies (geometric mean of its axes' lengths).
double uniformScale(const glm::mat4& m)
{
    return std::cbrt(std::abs(double(glm::determinant(glm::mat3(m)))));
}

// Why the skin's rest pose and the bind box disagree, from the first skinned mesh that shows a cause.
std::string explain(const CharacterEvaluation& evaluation, const PosedFrame& rest, const BindPoseCheck& check)
{
    const Character& character = evaluation.character();
    for (const SkinnedMeshData& mesh : evaluation.skinnedMeshes()) {
        const glm::mat4& world = rest.world[std::size_t(mesh.node)];
        const double scale = uniformScale(world);
        const std::string& meshNode = character.nodes[std::size_t(mesh.node)].name;
        if (std::abs(scale - 1.0) > 0.01) {
            // Name the node that carries the scale: the nearest one at or above the mesh with a scale of its own.
            std::string carrier = meshNode;
            for (int n = mesh.node; n >= 0; n = character.nodes[std::size_t(n)].parent) {
                const glm::vec3& s = character.nodes[std::size_t(n)].rest.scale;
                if (std::abs(s.x - 1.0f) > 1e-3f || std::abs(s.y - 1.0f) > 1e-3f || std::abs(s.z - 1.0f) > 1e-3f) {
                    carrier = character.nodes[std::size_t(n)].name;
                    break;
                }
            }
            return "The mesh node '" + meshNode + "' is placed with a scale of " + format("%.4g", scale) +
                   (carrier != meshNode ? " (from '" + carrier + "')" : std::string()) +
                   ", which the skin does not apply: glTF skins ignore the mesh node's transform, so the "
                   "bind box an engine culls with is " +
                   format("%.3g", 1.0 / std::max(scale, 1e-30)) + " times too " + (scale < 1.0 ? "small" : "large") +
                   " and the animated character is culled wrongly.";
        }
        const glm::mat3 rotation = glm::mat3(world) * float(1.0 / scale);
        const double angle =
            std::acos(std::clamp((double(rotation[0][0] + rotation[1][1] + rotation[2][2]) - 1.0) / 2.0, -1.0, 1.0));
        if (angle > 0.0175) {
            return "The mesh node '" + meshNode + "' is rotated by " +
                   format("%.1f", angle * 180.0 / 3.14159265358979) +
                   " degrees, which the skin does not apply: the bind box an engine culls with is turned away from "
                   "the skinned mesh.";
        }
        const glm::vec3 offset(world[3]);
        if (glm::length(offset) > 0.01f * glm::length(rest.bounds.box.size())) {
            return "The mesh node '" + meshNode + "' is moved by " + format("%.3g m", double(glm::length(offset))) +
                   ", which the skin does not apply: the bind box an engine culls with sits beside the skinned mesh.";
        }
    }
    // Stale inverse bind matrices: joint world (rest) * inverse bind should be the identity for a bind pose.
    double worst = 0.0;
    std::string joint;
    for (const Skin& skin : character.skins)
        for (std::size_t j = 0; j < skin.joints.size() && j < skin.inverseBindMatrices.size(); ++j) {
            const glm::mat4 m = rest.world[std::size_t(skin.joints[j])] * skin.inverseBindMatrices[j];
            double deviation = 0.0;
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 3; ++r)
                    deviation = std::max(deviation, std::abs(double(m[c][r]) - (c == r ? 1.0 : 0.0)));
            if (deviation > worst)
                worst = deviation, joint = character.nodes[std::size_t(skin.joints[j])].name;
        }
    if (worst > 1e-3)
        return "The joints' rest pose is not the pose the mesh was bound in (joint '" + joint +
               "' differs from its inverse bind matrix by " + format("%.3g", worst) +
               "): the rest pose deforms the mesh, so the stored bind box does not hold it.";
    return "The rest-pose mesh reaches " + format("%.3g m", double(check.worstDistance)) +
           " outside the bind box engines cull with.";
}

} // namespace

BindPoseCheck checkBindPose(const CharacterEvaluation& evaluation, const PosedFrame& restFrame)
{
    BindPoseCheck check;
    const Aabb& bind = evaluation.bindPose().box;
    const FrameBounds& rest = restFrame.bounds;
    if (rest.box.isEmpty() || bind.isEmpty() || !rest.finite)
        return check;
    const float restDiagonal = glm::length(rest.box.size());
    check.tolerance = 1e-6f * restDiagonal;
    check.sizeRatio = restDiagonal > 0.0f ? glm::length(bind.size()) / restDiagonal : 1.0f;
    const std::span<const float> xyz = restFrame.selectedPositions();
    const std::size_t n = xyz.size() / 3;
    std::size_t outside = 0, noise = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const float d = distanceOutside(glm::vec3(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]), bind);
        if (d > check.tolerance)
            ++outside;
        else if (d > 0.0f)
            ++noise;
        check.worstDistance = std::max(check.worstDistance, d);
    }
    check.outsideFraction = n ? float(double(outside) / double(n)) : 0.0f;
    check.noiseFraction = n ? float(double(noise) / double(n)) : 0.0f;
    // A bind box much larger than the mesh also misleads culling (it never culls), so a size off by more than
    // a few percent is a finding even when every vertex is inside.
    check.agrees = outside == 0 && std::abs(check.sizeRatio - 1.0f) <= 0.05f;
    if (!check.agrees)
        check.explanation = explain(evaluation, restFrame, check);
    return check;
}

BindPoseCheck checkRestBindPose(const CharacterEvaluation& evaluation)
{
    FrameEvaluator evaluator(evaluation);
    PosedFrame rest = evaluator.makeFrame();
    evaluator.evaluate(nullptr, 0.0f, rest);
    return checkBindPose(evaluation, rest);
}

} // namespace rigscope
