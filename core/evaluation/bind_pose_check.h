#pragma once
// Does the bind-pose box engines cull with hold the skinned mesh? Compares the bind-pose bounds of a
// CharacterEvaluation with a frame of the rest pose and says, in words, why they disagree when they do:
// the mesh node carries a scale or rotation the skin does not apply (Mixamo files place the mesh under an
// armature scaled 0.01, so the bind box is 100 times too small), or the inverse bind matrices do not
// match the joints' rest pose (stale after an edit). Vertices outside by less than a millionth of the
// mesh's size are float noise, not a finding.

#include "core/evaluation/frame_evaluator.h"

#include <string>

namespace rigscope {

struct BindPoseCheck {
    bool agrees = true;           // every rest-pose vertex is within `tolerance` of the bind box
    float tolerance = 0.0f;       // metres: 1e-6 of the rest-pose box diagonal
    float outsideFraction = 0.0f; // [0, 1]: vertices outside the bind box by more than the tolerance
    float noiseFraction = 0.0f;   // [0, 1]: vertices outside by the tolerance or less (float noise)
    float worstDistance = 0.0f;   // metres: how far the farthest vertex lies outside the bind box
    float sizeRatio = 1.0f;       // bind box diagonal / rest-pose box diagonal
    std::string explanation;      // one or two sentences when !agrees, else empty
};

// `restFrame` must be a frame of the rest pose (clip null) from an evaluator of `evaluation` with every
// skinned mesh selected.
BindPoseCheck checkBindPose(const CharacterEvaluation& evaluation, const PosedFrame& restFrame);

// The same check on a rest-pose frame of every skinned mesh, evaluated here: what the GUI shows when a file
// opens and `rigscope-cli bounds` prints as a finding.
BindPoseCheck checkRestBindPose(const CharacterEvaluation& evaluation);

} // namespace rigscope
