#pragma once
// Checks on a node hierarchy given as parent links, shared by the glTF structural checks (on the file's
// children lists) and the rig model's validate() (on Node::parent).

#include <cstddef>
#include <vector>

namespace rigscope {

// A node that lies on a parent cycle, or -1 when every parent chain reaches a root. parentOf(i) must
// return -1 or an index below `count` (range checks come first). Linear time: each chain is walked once.
template <typename ParentOf> int findNodeOnParentCycle(std::size_t count, ParentOf parentOf)
{
    // 0 = unvisited, 1 = on the current walk, 2 = known to reach a root.
    std::vector<unsigned char> state(count, 0);
    std::vector<int> walk;
    for (std::size_t start = 0; start < count; ++start) {
        walk.clear();
        int n = int(start);
        while (n != -1 && state[std::size_t(n)] == 0) {
            state[std::size_t(n)] = 1;
            walk.push_back(n);
            n = parentOf(std::size_t(n));
        }
        if (n != -1 && state[std::size_t(n)] == 1)
            return n;
        for (int w : walk)
            state[std::size_t(w)] = 2;
    }
    return -1;
}

} // namespace rigscope
