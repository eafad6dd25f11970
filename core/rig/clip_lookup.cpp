#include "core/rig/clip_lookup.h"

#include <charconv>

namespace rigscope {

int findClip(const Character& character, std::string_view wanted)
{
    for (std::size_t i = 0; i < character.clips.size(); ++i)
        if (character.clips[i].name == wanted)
            return int(i);
    int index = -1;
    const auto [end, error] = std::from_chars(wanted.data(), wanted.data() + wanted.size(), index);
    if (error == std::errc{} && end == wanted.data() + wanted.size() && index >= 0 &&
        std::size_t(index) < character.clips.size())
        return index;
    return -1;
}

std::string describeClips(const Character& character)
{
    if (character.clips.empty())
        return "the file has no clips";
    std::string out = "clips: ";
    for (std::size_t i = 0; i < character.clips.size(); ++i) {
        if (i)
            out += ", ";
        out += std::to_string(i) + " '" + character.clips[i].name + "'";
    }
    return out;
}

} // namespace rigscope
