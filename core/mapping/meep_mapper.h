#pragma once
// The seed engine's mapper ("meep"), reproduced exactly so that mappings made there and here agree:
//  1. names in the order given (the first skin's joints order); the longest common prefix of ALL names,
//     over UTF-16 code units, is stripped from each. As the seed computes it in JavaScript, a single name is
//     its own longest common prefix, so a one-joint rig strips its whole name to "" (the empty name is then
//     4 edits from hips, neck and head, and the tie rule gives it "head"). The prefix may end inside a
//     surrogate pair, as it does in JavaScript.
//  2. Levenshtein distance (case-sensitive, UTF-16 code units) between every type string and every
//     stripped name.
//  3. Greedy: smallest distance first; ties go to the larger type index (canonical order), then the larger
//     name index (the seed's stable descending sort, popped from the end). A pair is taken when neither
//     its type nor its name is taken yet. At most 21 names get a type.
// Cost: O(T·N) distances and one sort of the T·N pairs (O(P log P)), then one linear scan.
// Confidence of an assigned name: 1 - distance / max(|type|, |stripped name|), in UTF-16 units.

#include "core/mapping/bone_mapping.h"

#include <string>
#include <vector>

namespace rigscope {

// The longest common prefix of all names in UTF-16 code units (empty for an empty list).
std::u16string longestCommonPrefix(const std::vector<std::u16string>& names);

// One assignment per name, in the order of `names`.
std::vector<BoneAssignment> mapNamesMeep(const std::vector<std::string>& names);

} // namespace rigscope
