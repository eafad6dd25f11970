#include "core/mapping/second_tier_mapper.h"

#include <algorithm>
#include <cmath>

namespace rigscope::mapping_detail {

namespace {

using T = HumanoidBoneType;
using B = HumanBone;

constexpr int kFingerCount = 5; // thumb, index, middle, ring, little

bool hasToken(const NormalizedName& name, std::initializer_list<std::string_view> words)
{
    for (const std::string& token : name.tokens) {
        for (std::string_view word : words) {
            if (token == word)
                return true;
        }
    }
    return false;
}

// 0 thumb .. 4 little, or -1 when the name has no finger word (or several).
int fingerWord(const NormalizedName& name)
{
    static const std::array<std::initializer_list<std::string_view>, kFingerCount> words = {{
        {"thumb", "pollex"},
        {"index", "pointer"},
        {"middle", "mid"},
        {"ring"},
        {"pinky", "little", "pinkie", "small"},
    }};
    int found = -1;
    for (int f = 0; f < kFingerCount; ++f) {
        if (hasToken(name, words[std::size_t(f)])) {
            if (found >= 0)
                return -1;
            found = f;
        }
    }
    return found;
}

bool saysOtherThanFinger(const NormalizedName& name)
{
    return hasToken(name, {"twist", "ik", "pole", "prop", "weapon", "attach", "socket", "roll", "target", "ctrl",
                           "control", "grip", "item", "shield", "sword"});
}

bool saysNub(const NormalizedName& name)
{
    return hasToken(name, {"end", "nub", "tip", "top", "site", "null", "leaf"});
}

bool saysMetacarpal(const NormalizedName& name)
{
    return hasToken(name, {"metacarpal", "meta", "carpal", "palm"});
}

bool deforms(const SkeletonStructure& s, int joint)
{
    return !s.view->hasWeights || s.view->weighted[std::size_t(joint)];
}

// A view made by hand may leave the weights out: every joint then counts alike.
float weightOf(const SkeletonStructure& s, int joint)
{
    return s.view->weight.size() == s.view->size() ? s.view->weight[std::size_t(joint)] : 1.0f;
}

// Chains below `joint`: a single-child path, or, where a short path fans out, one chain per branch.
void collectChains(const SkeletonStructure& s, int joint, int depth, std::vector<std::vector<int>>& out)
{
    std::vector<int> path{joint};
    while (s.children[std::size_t(path.back())].size() == 1)
        path.push_back(s.children[std::size_t(path.back())].front());
    const std::vector<int>& kids = s.children[std::size_t(path.back())];
    if (kids.size() > 1 && path.size() <= 2 && depth < 2) {
        for (int kid : kids)
            collectChains(s, kid, depth + 1, out);
        return;
    }
    out.push_back(std::move(path));
}

struct FingerChain {
    std::vector<int> bones; // deforming phalanges, base first (at most 3)
    int word = -1;          // finger word of the chain's names (all agreeing), -1 none
    float forward = 0.0f;   // mean offset of the chain ahead of the hand along the body's forward
};

std::optional<FingerChain> fingerChain(const SkeletonStructure& s, const std::vector<int>& path, int hand,
                                       float forearmLength, const glm::vec3& forward)
{
    for (int j : path) {
        if (saysOtherThanFinger(s.names[std::size_t(j)]))
            return std::nullopt;
    }
    // A finger starts at the knuckles, within a forearm's length of the wrist (Soldier's lie at 0.61 of it).
    if (glm::length(s.pos(path.front()) - s.pos(hand)) > 0.9f * forearmLength ||
        glm::length(s.pos(path.back()) - s.pos(path.front())) > forearmLength)
        return std::nullopt;
    FingerChain chain;
    for (int j : path) {
        if (deforms(s, j))
            chain.bones.push_back(j);
    }
    // The nub: weightless rigs only know it by name.
    if (!s.view->hasWeights && !chain.bones.empty() && chain.bones.back() == path.back() &&
        saysNub(s.names[std::size_t(path.back())]))
        chain.bones.pop_back();
    // A finger has three bones. Of a longer chain, a tip is dropped first (Ready Player Me's Index4 and UE-style
    // `_leaf` bones carry a little weight, so weights alone do not tell it), then a metacarpal of a non-thumb finger
    // (UE5's index_metacarpal), then the leaf at the end; only then the bones nearest the hand.
    if (chain.bones.size() > 3 && saysNub(s.names[std::size_t(chain.bones.back())]))
        chain.bones.pop_back();
    while (chain.bones.size() > 3 && saysMetacarpal(s.names[std::size_t(chain.bones.front())]) &&
           fingerWord(s.names[std::size_t(chain.bones.front())]) != 0)
        chain.bones.erase(chain.bones.begin());
    if (chain.bones.size() > 3 && chain.bones.back() == path.back() && s.children[std::size_t(path.back())].empty()) {
        float others = 0.0f;
        for (std::size_t k = 0; k + 1 < chain.bones.size(); ++k)
            others += weightOf(s, chain.bones[k]);
        others /= float(chain.bones.size() - 1);
        if (weightOf(s, chain.bones.back()) < 0.25f * others)
            chain.bones.pop_back();
    }
    if (chain.bones.size() > 3)
        chain.bones.erase(chain.bones.begin(), chain.bones.end() - 3);
    if (chain.bones.size() < 2)
        return std::nullopt;
    int word = -2;
    for (int j : chain.bones) {
        const int w = fingerWord(s.names[std::size_t(j)]);
        if (w < 0)
            continue;
        word = word == -2 || word == w ? w : -1;
    }
    chain.word = word < 0 ? -1 : word;
    glm::vec3 mean(0.0f);
    for (int j : chain.bones)
        mean += s.pos(j);
    mean /= float(chain.bones.size());
    chain.forward = glm::dot(mean - s.pos(hand), forward);
    return chain;
}

B fingerBone(int finger, int segment, BodySide side)
{
    const int base = toIndex(B::ThumbMetacarpalLeft) + 6 * finger + 2 * segment;
    return static_cast<B>(base + (side == BodySide::Right ? 1 : 0));
}

void assign(std::vector<BoneAssignment>& bones, int joint, B bone, float confidence)
{
    BoneAssignment& out = bones[std::size_t(joint)];
    out.setHuman(bone);
    out.confidence = std::clamp(confidence, 0.05f, 1.0f);
}

void mapHand(const SkeletonStructure& s, int hand, int forearm, BodySide side, const glm::vec3& forward,
             std::vector<BoneAssignment>& bones, std::vector<std::string>& findings)
{
    if (hand < 0)
        return;
    const float forearmLength = forearm >= 0 ? glm::length(s.pos(hand) - s.pos(forearm)) : 0.0f;
    if (forearmLength <= 0.0f)
        return;
    std::vector<std::vector<int>> paths;
    for (int child : s.children[std::size_t(hand)])
        collectChains(s, child, 0, paths);
    std::vector<FingerChain> chains;
    for (const std::vector<int>& path : paths) {
        if (std::optional<FingerChain> chain = fingerChain(s, path, hand, forearmLength, forward))
            chains.push_back(std::move(*chain));
    }
    // A lone chain (CMU's FingerBase, Kinect's HandTip) is a hand segment, not a set of fingers.
    if (chains.size() < 2)
        return;
    const std::string handName = s.view->names[std::size_t(hand)];
    // By pose: farthest forward first (thumb, index, middle, ring, little).
    std::sort(chains.begin(), chains.end(),
              [](const FingerChain& a, const FingerChain& b) { return a.forward > b.forward; });
    std::array<int, kFingerCount> byPose{};
    byPose.fill(-1);
    if (chains.size() == 5) {
        for (int f = 0; f < kFingerCount; ++f)
            byPose[std::size_t(f)] = f;
    } else if (chains.size() == 4) {
        for (int f = 0; f < 4; ++f)
            byPose[std::size_t(f)] = f; // thumb, index, middle, ring
    }
    // By name: every chain has a finger word, all distinct.
    std::array<int, kFingerCount> byName{};
    byName.fill(-1);
    bool namesComplete = true;
    for (std::size_t c = 0; c < chains.size() && namesComplete; ++c) {
        const int w = chains[c].word;
        namesComplete = w >= 0 && byName[std::size_t(w)] < 0;
        if (namesComplete)
            byName[std::size_t(w)] = int(c);
    }
    std::array<int, kFingerCount> finger{}; // finger per chain index (-1 none)
    finger.fill(-1);
    float base = 0.75f;
    if (namesComplete) {
        for (int f = 0; f < kFingerCount; ++f) {
            if (byName[std::size_t(f)] >= 0)
                finger[std::size_t(byName[std::size_t(f)])] = f;
        }
        const bool poseAgrees = chains.size() < 4 || finger == byPose;
        if (!poseAgrees)
            findings.push_back("fingers of '" + handName +
                               "': the names and the rest pose order them differently; the names were followed");
    } else if (chains.size() >= 4) {
        finger = byPose;
        if (chains.size() == 4) {
            base = 0.6f;
            findings.push_back("'" + handName + "' has four fingers: taken as thumb, index, middle and ring");
        }
    } else {
        findings.push_back("'" + handName + "': " + std::to_string(chains.size()) +
                           " finger chains without finger names; fingers left unmapped");
        return;
    }
    for (std::size_t c = 0; c < chains.size(); ++c) {
        const int f = finger[c];
        if (f < 0)
            continue;
        const float confidence =
            base + (chains[c].word == f ? 0.2f : 0.0f) - (chains[c].word >= 0 && chains[c].word != f ? 0.2f : 0.0f);
        for (std::size_t k = 0; k < chains[c].bones.size(); ++k)
            assign(bones, chains[c].bones[k], fingerBone(f, int(k), side), confidence);
    }
}

bool saysEye(const NormalizedName& name)
{
    return hasToken(name, {"eye", "eyeball"}) &&
           !hasToken(name, {"lid", "brow", "lash", "target", "look", "socket", "end", "nub", "ctrl", "control", "aim"});
}

bool saysJaw(const NormalizedName& name)
{
    for (const std::string& token : name.tokens) {
        if (token.find("jaw") != std::string::npos && token.find("end") == std::string::npos)
            return !hasToken(name, {"end", "nub", "ctrl", "control", "target"});
    }
    return false;
}

// The head's descendants down to three levels, breadth first (nearest first).
std::vector<int> belowHead(const SkeletonStructure& s, int head)
{
    std::vector<int> out;
    std::vector<int> level{head};
    for (int depth = 0; depth < 3 && !level.empty(); ++depth) {
        std::vector<int> next;
        for (int j : level)
            next.insert(next.end(), s.children[std::size_t(j)].begin(), s.children[std::size_t(j)].end());
        out.insert(out.end(), next.begin(), next.end());
        level = std::move(next);
    }
    return out;
}

// Nameless face bones (no body word, no face word): the eyes are the pair of small mirrored bones in front of the
// head, level with each other; the jaw a centred bone in front of the head below them.
void structuralFace(const SkeletonStructure& s, int head, const glm::vec3& left, const glm::vec3& up,
                    std::vector<int>& eyes, int& jaw)
{
    const glm::vec3 forward = glm::cross(left, up);
    std::vector<int> candidates;
    for (int child : belowHead(s, head)) {
        const NormalizedName& name = s.names[std::size_t(child)];
        if (deforms(s, child) && !s.evidence[std::size_t(child)].known && !saysEye(name) && !saysJaw(name) &&
            s.children[std::size_t(child)].size() <= 1)
            candidates.push_back(child);
    }
    float bestForward = 0.0f;
    glm::vec3 eyeMid(0.0f);
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        for (std::size_t k = i + 1; k < candidates.size(); ++k) {
            const glm::vec3 a = s.pos(candidates[i]), b = s.pos(candidates[k]);
            const float separation = std::abs(glm::dot(a - b, left));
            const glm::vec3 mid = 0.5f * (a + b);
            const float ahead = glm::dot(mid - s.pos(head), forward);
            const bool mirroredPair = separation > 1e-6f &&
                                      std::abs(glm::dot(mid - s.pos(head), left)) < 0.25f * separation &&
                                      std::abs(glm::dot(a - b, up)) < 0.2f * separation &&
                                      std::abs(glm::dot(a - b, forward)) < 0.2f * separation;
            if (mirroredPair && ahead > 0.3f * separation && ahead > bestForward) {
                bestForward = ahead;
                eyes = {candidates[i], candidates[k]};
                eyeMid = mid;
            }
        }
    }
    if (eyes.size() != 2)
        return;
    const float separation = std::abs(glm::dot(s.pos(eyes[0]) - s.pos(eyes[1]), left));
    float best = 0.0f;
    for (int c : candidates) {
        const glm::vec3 p = s.pos(c);
        if (c == eyes[0] || c == eyes[1] || std::abs(glm::dot(p - s.pos(head), left)) > 0.15f * separation)
            continue;
        // The lowest such bone: a nose sits between the eyes and the jaw.
        const float ahead = glm::dot(p - s.pos(head), forward);
        const float below = -glm::dot(p - eyeMid, up);
        if (below > 0.1f * separation && ahead > 0.0f && below > best) {
            best = below;
            jaw = c;
        }
    }
}

void mapFace(const SkeletonStructure& s, int head, const glm::vec3& left, const glm::vec3& up,
             std::vector<BoneAssignment>& bones)
{
    // The first match of each kind is the closest to the head.
    int jaw = -1;
    std::vector<int> eyes;
    for (int child : belowHead(s, head)) {
        if (!deforms(s, child) || bones[std::size_t(child)].type)
            continue;
        const NormalizedName& name = s.names[std::size_t(child)];
        if (jaw < 0 && saysJaw(name))
            jaw = child;
        else if (saysEye(name) && eyes.size() < 3)
            eyes.push_back(child);
    }
    if (eyes.empty() && jaw < 0)
        structuralFace(s, head, left, up, eyes, jaw);
    if (jaw >= 0)
        assign(bones, jaw, B::Jaw,
               s.evidence[std::size_t(jaw)].known || saysJaw(s.names[std::size_t(jaw)]) ? 0.95f : 0.6f);
    if (eyes.size() != 2)
        return;
    const NormalizedName& a = s.names[std::size_t(eyes[0])];
    const NormalizedName& b = s.names[std::size_t(eyes[1])];
    bool firstIsLeft = glm::dot(s.pos(eyes[0]) - s.pos(eyes[1]), left) > 0.0f;
    float confidence = saysEye(s.names[std::size_t(eyes[0])]) ? 0.75f : 0.6f;
    if (a.sideFromName && b.sideFromName && a.side != b.side) {
        confidence = firstIsLeft == (a.side == BodySide::Left) ? 0.95f : 0.7f;
        firstIsLeft = a.side == BodySide::Left;
    }
    assign(bones, eyes[0], firstIsLeft ? B::EyeLeft : B::EyeRight, confidence);
    assign(bones, eyes[1], firstIsLeft ? B::EyeRight : B::EyeLeft, confidence);
}

} // namespace

void mapSecondTier(const SkeletonStructure& s, const std::array<int, kHumanoidBoneTypeCount>& seed,
                   std::vector<BoneAssignment>& bones, std::vector<std::string>& findings)
{
    auto at = [&](T type) { return seed[std::size_t(toIndex(type))]; };
    const int hips = at(T::Hips), head = at(T::Head);
    const int armLeft = at(T::UpperArmLeft), armRight = at(T::UpperArmRight);
    if (hips < 0 || head < 0 || armLeft < 0 || armRight < 0)
        return;
    glm::vec3 up = s.pos(head) - s.pos(hips);
    glm::vec3 left = s.pos(armLeft) - s.pos(armRight);
    if (glm::length(up) < 1e-9f || glm::length(left) < 1e-9f)
        return;
    up = glm::normalize(up);
    left = left - glm::dot(left, up) * up;
    if (glm::length(left) < 1e-9f)
        return;
    left = glm::normalize(left);
    const glm::vec3 forward = glm::cross(left, up);
    mapHand(s, at(T::HandLeft), at(T::ForearmLeft), BodySide::Left, forward, bones, findings);
    mapHand(s, at(T::HandRight), at(T::ForearmRight), BodySide::Right, forward, bones, findings);
    mapFace(s, head, left, up, bones);
}

} // namespace rigscope::mapping_detail
