#pragma once
// SharedFloats: the copy-on-write float array of the rig model (key times and values of channels), see
// shared_array.h. Channels imported from one sampler input (or output) accessor share one array, so copying
// a channel or a character copies no key data.

#include "core/rig/shared_array.h"

namespace rigscope {

using SharedFloats = SharedArray<float>;

} // namespace rigscope
