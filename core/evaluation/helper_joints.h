#pragma once
// Which joints of a character are helpers: bones that a rig carries for its controls (IK targets, pole
// vectors, their roots) rather than for the mesh. A viewer draws them dimmed, or hides them, so the
// deforming skeleton reads clearly.
//
// A joint is a helper when all of these hold, measured in the rest pose:
// - no skinned vertex follows it with a non-zero weight, and no rigid mesh hangs under it;
// - no joint below it carries weight (an unweighted hips or root above the deforming chain is structure);
// - it hangs from a structural joint (unweighted, with weighted joints below it: IK targets and poles
//   beside the hips under a root control, as the bundled sample's Root_Ctrl > Ft_IK_Lf, at any distance),
//   or it sits far from its parent joint (the nearest
//   ancestor that is a joint): farther than kHelperDistanceFactor times a reference length, the larger of the median
//   length of the weighted bones and a local one: the longest weighted bone leaving the same parent (an IK target
//   beside the leg it drives), or, when the parent has none (a chain's tip), the parent's own bone. So end bones
//   (HeadTop_End, toe tips), which continue their parent at about a bone's length, are not helpers.
// - A root joint (no joint above it) is a helper when it and everything below it is unweighted (a
//   free-standing control), and so is an unweighted joint under a helper (a pole under its IK control).
// A character whose joints carry no weight at all has no helpers (nothing to tell apart).

#include "core/evaluation/character_evaluation.h"

#include <cstdint>
#include <vector>

namespace rigscope {

inline constexpr float kHelperDistanceFactor = 2.5f;

// Per node of evaluation.character(): 1 for a helper joint, else 0 (always 0 for nodes that are no joint).
std::vector<std::uint8_t> classifyHelperJoints(const CharacterEvaluation& evaluation);

} // namespace rigscope
