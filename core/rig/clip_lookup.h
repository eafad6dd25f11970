#pragma once
// Finding a clip as a user names it on a command line: by its name, or by its index when no clip has
// that name (so a clip called "2" is found by name first).

#include "core/rig/character.h"

#include <string>
#include <string_view>

namespace rigscope {

// Index of the clip, or -1 when neither a name nor a valid index matches.
int findClip(const Character& character, std::string_view nameOrIndex);

// "0 'Walk', 1 'Idle'" or "the file has no clips": the choices for an error message.
std::string describeClips(const Character& character);

} // namespace rigscope
