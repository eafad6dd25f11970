#include "core/optimize/time_grid_sharing.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <map>
#include <set>
#include <string_view>

namespace rigscope {

namespace {

enum class Layout : std::uint8_t { Own, Source, Union };

std::size_t recordFloats(const Channel& channel)
{
    const std::size_t c = static_cast<std::size_t>(channel.components);
    return channel.interpolation == Interpolation::CubicSpline ? 3 * c : c;
}

std::uint64_t valueBytesPerKey(const GridMember& m)
{
    return recordFloats(*m.original) * std::uint64_t(m.valueComponentBytes);
}

std::string_view bytesOf(const SharedFloats& times)
{
    return {reinterpret_cast<const char*>(times.data()), times.size() * sizeof(float)};
}

// The original channel's keys at the given times (a subset of its own key times), sharing `times`.
Channel onGrid(const Channel& original, const SharedFloats& times)
{
    Channel c = original;
    const std::size_t stride = recordFloats(original);
    std::vector<float> values;
    values.reserve(times.size() * stride);
    std::size_t k = 0;
    for (float t : times) {
        while (k + 1 < original.keyCount() && original.times[k] != t)
            ++k;
        const float* v = original.values.data() + k * stride;
        values.insert(values.end(), v, v + stride);
    }
    c.times = times;
    c.values = std::move(values);
    return c;
}

struct Group {
    std::vector<GridMember*> members;
    std::vector<Layout> layout;
    std::vector<bool> unionFits; // the union layout keeps the member within its tolerance
    std::vector<double> unionError;
    SharedFloats unionTimes;
};

// Time arrays counted once per distinct content, values per member.
std::uint64_t layoutBytes(const Group& g, const std::vector<Layout>& layout)
{
    std::set<std::string_view> arrays;
    std::uint64_t bytes = 0;
    for (std::size_t i = 0; i < g.members.size(); ++i) {
        const GridMember& m = *g.members[i];
        const SharedFloats& times = layout[i] == Layout::Own      ? m.reduced->times
                                    : layout[i] == Layout::Source ? m.original->times
                                                                  : g.unionTimes;
        if (arrays.insert(bytesOf(times)).second)
            bytes += times.size() * sizeof(float);
        bytes += times.size() * valueBytesPerKey(m);
    }
    return bytes;
}

// Members on a shared grid of `keys` keys go back to their own keys when those cost less even with a
// time array of their own.
void preferOwnWhereCheaper(const Group& g, std::vector<Layout>& layout, Layout shared, std::size_t keys)
{
    for (std::size_t i = 0; i < g.members.size(); ++i) {
        const GridMember& m = *g.members[i];
        const std::uint64_t perKey = valueBytesPerKey(m);
        if (layout[i] == shared && m.reduced->keyCount() * (sizeof(float) + perKey) < keys * perKey)
            layout[i] = Layout::Own;
    }
}

// Only what the file stores changes: keysAfter and the removed counts stay the reduction rule's.
void updateStats(TrackStats& stats, const Channel& channel, double error)
{
    stats.fileKeysAfter = channel.keyCount();
    stats.maxError = error;
}

void shareGroup(Group& g, bool exact, bool allowUnion, const ChannelErrorFunction& error)
{
    const std::size_t n = g.members.size();
    const std::size_t sourceKeys = g.members.front()->original->keyCount();
    std::vector<float> unionTimes;
    for (const GridMember* m : g.members)
        if (m->original->interpolation != Interpolation::CubicSpline)
            unionTimes.insert(unionTimes.end(), m->reduced->times.begin(), m->reduced->times.end());
    std::sort(unionTimes.begin(), unionTimes.end());
    unionTimes.erase(std::unique(unionTimes.begin(), unionTimes.end()), unionTimes.end());
    g.unionTimes = std::move(unionTimes);

    std::vector<Layout> own(n, Layout::Own);
    std::vector<Layout> source(n, Layout::Source);
    preferOwnWhereCheaper(g, source, Layout::Source, sourceKeys);
    std::vector<Layout> shared(n, Layout::Own);
    g.unionError.assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        const GridMember& m = *g.members[i];
        // A member whose own keys already are the union needs no check; cubic keys cannot be re-picked.
        if (!allowUnion || m.original->interpolation == Interpolation::CubicSpline || g.unionTimes.empty())
            continue;
        if (m.reduced->times == g.unionTimes) {
            shared[i] = Layout::Union;
            g.unionError[i] = m.stats->maxError;
            continue;
        }
        if (!exact) {
            const double e = error(*m.original, onGrid(*m.original, g.unionTimes));
            if (!(e <= m.tolerance))
                continue;
            g.unionError[i] = e;
        }
        shared[i] = Layout::Union;
    }
    preferOwnWhereCheaper(g, shared, Layout::Union, g.unionTimes.size());

    std::vector<Layout>* best = &own;
    std::uint64_t bestBytes = layoutBytes(g, own);
    for (std::vector<Layout>* candidate : {&source, &shared}) {
        const std::uint64_t bytes = layoutBytes(g, *candidate);
        if (bytes < bestBytes) {
            best = candidate;
            bestBytes = bytes;
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        GridMember& m = *g.members[i];
        if ((*best)[i] == Layout::Source) {
            *m.reduced = *m.original;
            updateStats(*m.stats, *m.reduced, 0.0);
        } else if ((*best)[i] == Layout::Union && !(m.reduced->times == g.unionTimes)) {
            *m.reduced = onGrid(*m.original, g.unionTimes);
            updateStats(*m.stats, *m.reduced, g.unionError[i]);
        } else if ((*best)[i] == Layout::Union) {
            m.reduced->times = g.unionTimes; // same content: share the storage
        }
    }
}

} // namespace

void shareTimeGrids(std::vector<GridMember>& members, bool exact, bool allowUnion, const ChannelErrorFunction& error)
{
    std::map<const void*, Group> groups;
    for (GridMember& m : members)
        if (m.original->keyCount() > 0)
            groups[m.original->times.storageId()].members.push_back(&m);
    for (auto& [id, group] : groups)
        if (group.members.size() > 1)
            shareGroup(group, exact, allowUnion, error);
}

} // namespace rigscope
