#include "core/io/lenient_rules.h"

#include <algorithm>
#include <cstdint>

namespace rigscope::io {

void acceptShortGlbBuffer(tinygltf::Model& model, const unsigned char* bin, std::size_t binLength,
                          std::vector<std::string>& warnings)
{
    if (bin == nullptr || model.buffers.empty() || !model.buffers[0].uri.empty())
        return;
    tinygltf::Buffer& buffer = model.buffers[0];
    const std::uint64_t declared = buffer.data.size(); // tinygltf copied byteLength bytes of the chunk
    if (declared >= binLength)
        return;
    std::uint64_t needed = declared;
    int firstView = -1;
    for (std::size_t i = 0; i < model.bufferViews.size(); ++i) {
        const tinygltf::BufferView& view = model.bufferViews[i];
        std::uint64_t end = 0;
        if (view.buffer != 0 ||
            __builtin_add_overflow(std::uint64_t(view.byteOffset), std::uint64_t(view.byteLength), &end))
            continue;
        if (end > declared && end <= binLength) {
            if (firstView < 0)
                firstView = int(i);
            needed = std::max(needed, end);
        }
    }
    if (firstView < 0)
        return;
    buffer.data.insert(buffer.data.end(), bin + declared, bin + needed);
    warnings.push_back("buffers[0]: byteLength " + std::to_string(declared) + " is shorter than the GLB BIN chunk (" +
                       std::to_string(binLength) + " bytes) and bufferViews[" + std::to_string(firstView) +
                       "] reaches past it (BUFFER_VIEW_TOO_LONG); read from the BIN chunk, as three.js does");
}

} // namespace rigscope::io
