#include "core/mapping/smart_mapper.h"

#include "core/mapping/limb_fitting.h"
#include "core/mapping/second_tier_mapper.h"
#include "core/mapping/mapping_checks.h"
#include "core/mapping/skeleton_structure.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace rigscope {

using namespace mapping_detail;

namespace {

using T = HumanoidBoneType;

struct Candidate {
    float score = -1e30f;
    std::array<int, kHumanoidBoneTypeCount> joint{};
    std::array<float, kHumanoidBoneTypeCount> penalty{}; // subtracted from the confidence
    std::vector<std::string> findings;

    Candidate() { joint.fill(-1); }
    void set(T type, int j) { joint[static_cast<std::size_t>(toIndex(type))] = j; }
    int get(T type) const { return joint[static_cast<std::size_t>(toIndex(type))]; }
};

const std::string& nameOf(const SkeletonStructure& s, int joint)
{
    return s.view->names[static_cast<std::size_t>(joint)];
}

// Side words in a whole subtree (fingers and twist bones included): positive means left.
int sideVotes(const SkeletonStructure& s, int root)
{
    int votes = 0;
    std::vector<int> stack{root};
    while (!stack.empty()) {
        const int j = stack.back();
        stack.pop_back();
        const NormalizedName& name = s.names[static_cast<std::size_t>(j)];
        if (name.sideFromName)
            votes += name.side == BodySide::Left ? 1 : -1;
        for (int child : s.children[static_cast<std::size_t>(j)])
            stack.push_back(child);
    }
    return votes;
}

// The glTF convention when the rest pose gives no forward direction: +Z forward for a Y-up body, and
// Blender's -Y forward for a Z-up one.
glm::vec3 conventionalForward(const glm::vec3& up)
{
    if (std::abs(up.z) > std::abs(up.y) && std::abs(up.z) > std::abs(up.x))
        return up.z > 0 ? glm::vec3(0, -1, 0) : glm::vec3(0, 1, 0);
    if (std::abs(up.x) > std::abs(up.y))
        return glm::vec3(0, 0, 1);
    return up.y >= 0 ? glm::vec3(0, 0, 1) : glm::vec3(0, 0, -1);
}

struct SideChoice {
    bool firstIsLeft = true;
    bool conflict = false;
    bool fromNames = false;
};

SideChoice chooseSides(const SkeletonStructure& s, int a, int b, const glm::vec3& left, bool poseReliable)
{
    SideChoice choice;
    const glm::vec3 pa = s.pos(a) + s.pos(s.extreme[static_cast<std::size_t>(a)]);
    const glm::vec3 pb = s.pos(b) + s.pos(s.extreme[static_cast<std::size_t>(b)]);
    const bool poseSaysFirstLeft = glm::dot(pa - pb, left) > 0.0f;
    const int votes = sideVotes(s, a) - sideVotes(s, b);
    if (votes != 0) {
        choice.fromNames = true;
        choice.firstIsLeft = votes > 0;
        choice.conflict = poseReliable && choice.firstIsLeft != poseSaysFirstLeft;
    } else {
        choice.firstIsLeft = poseSaysFirstLeft;
    }
    return choice;
}

// The farthest bone of the full subtree (helpers and nubs included).
int farthestBelow(const SkeletonStructure& s, int joint)
{
    int best = joint;
    float bestDistance = 0.0f;
    std::vector<int> stack{joint};
    while (!stack.empty()) {
        const int j = stack.back();
        stack.pop_back();
        const float d = glm::length(s.pos(j) - s.pos(joint));
        if (d > bestDistance) {
            bestDistance = d;
            best = j;
        }
        for (int child : s.children[static_cast<std::size_t>(j)])
            stack.push_back(child);
    }
    return best;
}

void chooseHead(const SkeletonStructure& s, int chest, const LimbPair& arms, const glm::vec3& up, float height,
                std::vector<int>& central)
{
    central.clear();
    int best = -1;
    float bestRise = 0.0f;
    for (int child : s.reduced[static_cast<std::size_t>(chest)]) {
        if (child == arms.a || child == arms.b)
            continue;
        const float rise = glm::dot(s.pos(s.extreme[static_cast<std::size_t>(child)]) - s.pos(chest), up);
        if (rise > bestRise) {
            bestRise = rise;
            best = child;
        }
    }
    if (best < 0)
        return;
    for (int j : s.mainPath(best)) {
        central.push_back(j);
        // The head is where the branch ends or splits again (eyes, jaw, hair)...
        if (s.reduced[static_cast<std::size_t>(j)].size() != 1)
            break;
    }
    // ...unless that last bone does not rise above the one below (a facial root) or is the nub on top of the skull:
    // a leaf named as one ("head_leaf", "HeadTop_End", weighted or not), a leaf that deforms far less than the bone
    // below it, or, in a rig without a skinned mesh to tell them apart by weights, a long leaf.
    if (central.size() >= 2) {
        const int last = central.back();
        const int below = central[central.size() - 2];
        const float rise = glm::dot(s.pos(last) - s.pos(below), up);
        const bool leaf = s.reduced[static_cast<std::size_t>(last)].empty();
        const bool namedTip = leaf && s.evidence[static_cast<std::size_t>(last)].helper &&
                              evidenceFor(s, last, BoneRole::Head) <= evidenceFor(s, below, BoneRole::Head);
        const std::vector<float>& weight = s.view->weight;
        const bool lightTip = leaf && s.view->hasWeights && weight.size() == s.view->size() &&
                              weight[static_cast<std::size_t>(last)] < 0.25f * weight[static_cast<std::size_t>(below)];
        if (rise < 0.01f * height || namedTip || lightTip || (!s.view->hasWeights && leaf && rise >= 0.1f * height))
            central.pop_back();
    }
}

int chooseHips(const SkeletonStructure& s, int lca, float height)
{
    std::vector<int> candidates{lca};
    for (int p = s.parent[static_cast<std::size_t>(lca)]; p >= 0 && candidates.size() < 3;
         p = s.parent[static_cast<std::size_t>(p)]) {
        const bool weighted = !s.view->hasWeights || s.view->weighted[static_cast<std::size_t>(p)];
        if (!weighted || s.reduced[static_cast<std::size_t>(p)].size() != 1 ||
            glm::length(s.pos(p) - s.pos(candidates.back())) > 0.08f * height)
            break;
        candidates.push_back(p);
    }
    int best = lca;
    float bestScore = -1e30f;
    for (int c : candidates) {
        const float score = kNameWeight * evidenceFor(s, c, BoneRole::Hips) + (c == candidates.back() ? 0.2f : 0.0f);
        if (score > bestScore) {
            bestScore = score;
            best = c;
        }
    }
    return best;
}

// Spine, chest, neck and head from the path hips -> branch and the branch's central child.
float assignCentre(const SkeletonStructure& s, int hips, const LimbPair& arms, const BodyFrame& frame,
                   float shoulderHeight, Candidate& out)
{
    out.set(T::Hips, hips);
    float names = evidenceFor(s, hips, BoneRole::Hips);
    const int branch = arms.branch;
    std::vector<int> spinePath = branch == hips ? std::vector<int>{} : s.pathDown(hips, branch);
    std::vector<int> central;
    chooseHead(s, branch, arms, frame.up, frame.height, central);

    auto heightOf = [&](int j) { return glm::dot(s.pos(j), frame.up) - frame.floor; };
    const float neckLine = shoulderHeight - 0.05f * frame.height;
    int chest = spinePath.empty() ? -1 : spinePath.back();
    int neck = -1;
    int head = central.empty() ? -1 : central.back();
    if (central.size() >= 2) {
        // A bone named neck wins; otherwise the first bone above the shoulder line.
        for (std::size_t i = 0; i + 1 < central.size() && neck < 0; ++i) {
            if (evidenceFor(s, central[i], BoneRole::Neck) > 0.5f)
                neck = central[i];
        }
        for (std::size_t i = 0; i + 1 < central.size() && neck < 0; ++i) {
            if (heightOf(central[i]) >= neckLine)
                neck = central[i];
        }
        if (neck < 0)
            neck = central[central.size() - 2];
    } else if (central.size() == 1 && spinePath.size() >= 2) {
        // One bone above the branch: either the arms hang from the neck (Biped) or the rig has no neck.
        const bool named = s.evidence[static_cast<std::size_t>(chest)].known;
        const bool branchIsNeck = named ? evidenceFor(s, chest, BoneRole::Neck) > evidenceFor(s, chest, BoneRole::Chest)
                                        : heightOf(chest) >= neckLine;
        if (branchIsNeck) {
            neck = chest;
            spinePath.pop_back();
            chest = spinePath.size() >= 2 ? spinePath.back() : -1;
        }
    }
    int spine = -1;
    if (spinePath.size() == 1) {
        spine = spinePath.front();
        chest = -1;
    } else if (spinePath.size() >= 2) {
        float best = -1e30f;
        const float tiny = 0.02f * frame.height;
        for (std::size_t i = 0; i + 1 < spinePath.size(); ++i) {
            const int j = spinePath[i];
            float score = kNameWeight * evidenceFor(s, j, BoneRole::Spine) - 0.3f * static_cast<float>(i);
            // The spine rises from the hips. Offset-and-return helper pairs (Second Life's mSpine1/mSpine2) sit on
            // the hips or turn back down, and carry no weights.
            if (glm::length(s.pos(j) - s.pos(hips)) < tiny)
                score -= 1.0f;
            if (glm::dot(s.pos(spinePath[i + 1]) - s.pos(j), frame.up) < tiny)
                score -= 2.0f;
            if (s.view->hasWeights && !s.view->weighted[static_cast<std::size_t>(j)])
                score -= 1.0f;
            if (score > best) {
                best = score;
                spine = j;
            }
        }
    }
    out.set(T::Spine, spine);
    out.set(T::Chest, chest);
    out.set(T::Neck, neck);
    out.set(T::Head, head);
    names += evidenceFor(s, spine, BoneRole::Spine) + evidenceFor(s, chest, BoneRole::Chest) +
             evidenceFor(s, neck, BoneRole::Neck) + evidenceFor(s, head, BoneRole::Head);
    return kNameWeight * names + (head >= 0 ? 1.0f : 0.0f) + (neck >= 0 ? 0.5f : 0.0f);
}

struct Hypothesis {
    Candidate candidate;
    bool upright = false;
};

bool evaluate(const SkeletonStructure& s, const LimbPair& legs, const LimbPair& arms, Hypothesis& out)
{
    const glm::vec3 footMid = 0.5f * (s.pos(s.extreme[static_cast<std::size_t>(legs.a)]) +
                                      s.pos(s.extreme[static_cast<std::size_t>(legs.b)]));
    const glm::vec3 toBranch = s.pos(arms.branch) - footMid;
    const float height = glm::length(toBranch);
    if (height < 0.2f * s.scale)
        return false;
    BodyFrame frame;
    frame.up = toBranch / height;
    frame.height = height;
    const int lca = s.lowestCommonAncestor(legs.branch, arms.branch);
    // Arms hang from the spine above the legs' branch (or beside it), never from one of its ancestors.
    if (lca < 0 || (arms.branch != legs.branch && lca == arms.branch))
        return false;
    // The feet are the lowest part of a body: chains ending well above other bones are not legs (skirts).
    float lowest = 1e30f;
    for (int j : s.order) {
        if (s.eligible[static_cast<std::size_t>(j)] && (j == lca || s.isAncestor(lca, j)))
            lowest = std::min(lowest, glm::dot(s.pos(j) - footMid, frame.up));
    }
    if (lowest < -0.1f * height)
        return false;
    if (glm::dot(s.pos(legs.branch) - footMid, frame.up) < 0.3f * height)
        return false;
    for (int limb : {arms.a, arms.b}) {
        if (glm::dot(s.pos(s.extreme[static_cast<std::size_t>(limb)]) - footMid, frame.up) < 0.25f * height)
            return false;
    }
    // Upright: the spine continues the legs' line, and the hands hang well above the feet (a quadruped's
    // front paws stand on the floor and its spine runs across its legs).
    const glm::vec3 spineVector = s.pos(arms.branch) - s.pos(lca);
    const glm::vec3 legVector = s.pos(lca) - footMid;
    const glm::vec3 legUp = glm::length(legVector) > 1e-9f ? glm::normalize(legVector) : frame.up;
    const float branchHeight = glm::dot(s.pos(arms.branch) - footMid, legUp);
    bool handsHigh = true;
    for (int limb : {arms.a, arms.b})
        handsHigh = handsHigh &&
                    glm::dot(s.pos(s.extreme[static_cast<std::size_t>(limb)]) - footMid, legUp) >= 0.4f * branchHeight;
    out.upright =
        handsHigh && (glm::length(spineVector) < 0.05f * height || glm::dot(glm::normalize(spineVector), legUp) > 0.8f);

    frame.floor = 1e30f;
    for (int limb : {legs.a, legs.b}) {
        for (int j : s.mainPath(limb))
            frame.floor = std::min(frame.floor, glm::dot(s.pos(j), frame.up));
    }

    Candidate& c = out.candidate;
    c = Candidate();
    const int hips = chooseHips(s, lca, height);
    if (!out.upright) {
        // Not a humanoid: only the centre chain is meaningful.
        c.score = assignCentre(s, hips, arms, frame, glm::dot(s.pos(arms.branch), frame.up) - frame.floor, c);
        return true;
    }

    const LegFit legA = fitLeg(s, legs.a, legs.branch, frame);
    const LegFit legB = fitLeg(s, legs.b, legs.branch, frame);
    const ArmFit armA = fitArm(s, arms.a, frame);
    const ArmFit armB = fitArm(s, arms.b, frame);
    if (legA.thigh < 0 || legB.thigh < 0 || armA.upperArm < 0 || armB.upperArm < 0)
        return false;

    // Forward: from the ankles to the toes (helper and nub bones included), else the way the knees bend.
    glm::vec3 forward(0.0f);
    auto horizontal = [&](const glm::vec3& v) { return v - glm::dot(v, frame.up) * frame.up; };
    for (const LegFit* leg : {&legA, &legB}) {
        if (leg->foot >= 0)
            forward += horizontal(s.pos(farthestBelow(s, leg->foot)) - s.pos(leg->foot));
    }
    if (glm::length(forward) < 0.02f * height) {
        forward = glm::vec3(0.0f);
        for (const LegFit* leg : {&legA, &legB}) {
            if (leg->foot >= 0)
                forward += horizontal(s.pos(leg->shin) - 0.5f * (s.pos(leg->thigh) + s.pos(leg->foot)));
        }
    }
    const bool poseReliable = glm::length(forward) > 0.005f * height;
    forward = poseReliable ? glm::normalize(horizontal(forward)) : conventionalForward(frame.up);
    const glm::vec3 left = glm::normalize(glm::cross(frame.up, forward));

    const SideChoice legSides = chooseSides(s, legs.a, legs.b, left, poseReliable);
    const SideChoice armSides = chooseSides(s, arms.a, arms.b, left, poseReliable);
    const LegFit& legLeft = legSides.firstIsLeft ? legA : legB;
    const LegFit& legRight = legSides.firstIsLeft ? legB : legA;
    const ArmFit& armLeft = armSides.firstIsLeft ? armA : armB;
    const ArmFit& armRight = armSides.firstIsLeft ? armB : armA;

    c.set(T::ThighLeft, legLeft.thigh);
    c.set(T::ShinLeft, legLeft.shin);
    c.set(T::FootLeft, legLeft.foot);
    c.set(T::ToeLeft, legLeft.toe);
    c.set(T::ThighRight, legRight.thigh);
    c.set(T::ShinRight, legRight.shin);
    c.set(T::FootRight, legRight.foot);
    c.set(T::ToeRight, legRight.toe);
    c.set(T::ShoulderLeft, armLeft.shoulder);
    c.set(T::UpperArmLeft, armLeft.upperArm);
    c.set(T::ForearmLeft, armLeft.forearm);
    c.set(T::HandLeft, armLeft.hand);
    c.set(T::ShoulderRight, armRight.shoulder);
    c.set(T::UpperArmRight, armRight.upperArm);
    c.set(T::ForearmRight, armRight.forearm);
    c.set(T::HandRight, armRight.hand);

    const float shoulderHeight =
        0.5f * (glm::dot(s.pos(armA.upperArm), frame.up) + glm::dot(s.pos(armB.upperArm), frame.up)) - frame.floor;
    c.score = legA.score + legB.score + armA.score + armB.score + assignCentre(s, hips, arms, frame, shoulderHeight, c);

    auto reportConflict = [&](const SideChoice& sides, const char* what, int first, int second) {
        if (!sides.conflict)
            return;
        const int leftRoot = sides.firstIsLeft ? first : second;
        c.findings.push_back(std::string("side conflict: the names put the ") + what + " at '" + nameOf(s, leftRoot) +
                             "' on the left, the rest pose puts it on the right; the names were followed");
    };
    reportConflict(legSides, "leg", legs.a, legs.b);
    reportConflict(armSides, "arm", arms.a, arms.b);
    for (const auto& [sides, types] :
         {std::pair{legSides, std::array{T::ThighLeft, T::ThighRight, T::ShinLeft, T::ShinRight, T::FootLeft,
                                         T::FootRight, T::ToeLeft, T::ToeRight}},
          std::pair{armSides, std::array{T::ShoulderLeft, T::ShoulderRight, T::UpperArmLeft, T::UpperArmRight,
                                         T::ForearmLeft, T::ForearmRight, T::HandLeft, T::HandRight}}}) {
        const float penalty = sides.conflict ? 0.2f : (sides.fromNames ? 0.0f : (poseReliable ? 0.05f : 0.15f));
        for (T type : types)
            c.penalty[static_cast<std::size_t>(toIndex(type))] += penalty;
    }
    return true;
}

Candidate mapFromNamesOnly(const SkeletonStructure& s)
{
    Candidate c;
    std::vector<std::uint8_t> used(s.view->size(), 0);
    for (T type : allHumanoidBoneTypes()) {
        const BoneRole role = roleOf(type);
        int best = -1;
        float bestEvidence = 0.6f;
        for (int j : s.order) {
            const auto u = static_cast<std::size_t>(j);
            if (!s.eligible[u] || used[u])
                continue;
            if (sideOf(type) != BodySide::Center && s.names[u].side != sideOf(type))
                continue;
            if (sideOf(type) == BodySide::Center && s.names[u].sideFromName)
                continue;
            const float e = evidenceFor(s, j, role);
            if (e > bestEvidence) {
                bestEvidence = e;
                best = j;
            }
        }
        if (best >= 0) {
            c.set(type, best);
            used[static_cast<std::size_t>(best)] = 1;
            c.penalty[static_cast<std::size_t>(toIndex(type))] = 0.3f;
        }
    }
    return c;
}

// Drops every type whose bone is not below the bone of its nearest mapped taxonomy ancestor.
void enforceTree(const SkeletonStructure& s, Candidate& c)
{
    for (T type : allHumanoidBoneTypes()) {
        const int j = c.get(type);
        if (j < 0)
            continue;
        for (std::optional<T> up = parentType(type); up; up = parentType(*up)) {
            const int above = c.get(*up);
            if (above < 0)
                continue;
            if (!s.isAncestor(above, j)) {
                c.findings.push_back("'" + nameOf(s, j) + "' looks like " + std::string(toString(type)) +
                                     " but is not below " + std::string(toString(*up)) + " '" + nameOf(s, above) +
                                     "'; left unmapped");
                c.set(type, -1);
            }
            break;
        }
    }
}

} // namespace

SmartMappingResult mapSkeletonSmart(const SkeletonView& view)
{
    SmartMappingResult result;
    result.bones.resize(view.size());
    if (view.size() == 0)
        return result;
    const SkeletonStructure s = analyseStructure(view);
    const std::vector<LimbPair> pairs = findLimbPairs(s, 8);

    Hypothesis best;
    Hypothesis quadruped;
    float runnerUp = -1e30f;
    for (const LimbPair& legs : pairs) {
        for (const LimbPair& arms : pairs) {
            if (&legs == &arms)
                continue;
            // Neither pair may sit inside a limb of the other.
            const bool nested = arms.branch == legs.a || arms.branch == legs.b || s.isAncestor(legs.a, arms.branch) ||
                                s.isAncestor(legs.b, arms.branch) || legs.branch == arms.a || legs.branch == arms.b ||
                                s.isAncestor(arms.a, legs.branch) || s.isAncestor(arms.b, legs.branch);
            if (nested)
                continue;
            Hypothesis h;
            if (!evaluate(s, legs, arms, h))
                continue;
            Hypothesis& slot = h.upright ? best : quadruped;
            if (h.candidate.score > slot.candidate.score) {
                if (h.upright)
                    runnerUp = slot.candidate.score;
                slot = std::move(h);
            } else if (h.upright) {
                runnerUp = std::max(runnerUp, h.candidate.score);
            }
        }
    }

    Candidate chosen;
    if (best.candidate.score > -1e29f) {
        chosen = std::move(best.candidate);
        if (runnerUp > -1e29f && chosen.score - runnerUp < 1.0f) {
            chosen.findings.push_back("ambiguous: another reading of the limbs scores almost as well");
            for (float& p : chosen.penalty)
                p += 0.1f;
        }
    } else if (quadruped.candidate.score > -1e29f) {
        chosen = std::move(quadruped.candidate);
        chosen.findings.push_back(
            "the skeleton is not upright (a quadruped?): only hips, spine, chest, neck and head are mapped");
    } else {
        chosen = mapFromNamesOnly(s);
        chosen.findings.push_back("no pair of limbs found: mapped from names only");
    }
    enforceTree(s, chosen);

    std::vector<T> missing;
    for (T type : allHumanoidBoneTypes()) {
        const int j = chosen.get(type);
        if (j < 0) {
            missing.push_back(type);
            continue;
        }
        BoneAssignment& bone = result.bones[static_cast<std::size_t>(j)];
        bone.type = type;
        const NameEvidence& e = s.evidence[static_cast<std::size_t>(j)];
        float confidence = 0.75f + (e.known ? 0.25f * e.role[static_cast<std::size_t>(roleOf(type))] : 0.0f);
        confidence -= chosen.penalty[static_cast<std::size_t>(toIndex(type))];
        bone.confidence = std::clamp(confidence, 0.05f, 1.0f);
    }
    result.findings = std::move(chosen.findings);
    if (!missing.empty())
        result.findings.push_back(missingTypesFinding(missing));
    mapSecondTier(s, chosen.joint, result.bones, result.findings);
    return result;
}

} // namespace rigscope
