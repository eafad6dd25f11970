// Sampling glTF channels with three.js interpolants and measuring how far two files' curves are apart:
// the independent sampler shared by the cross-checks of the optimizer (lossless, and the comparisons with
// gltf-transform and gltfpack).

import { GltfCubicSplineInterpolant } from './three_scene.mjs';
import { channelTrack } from './three_tracks.mjs';

// A three.js interpolant over the channel's track (glTF decoding of normalized outputs) and its key times.
export function channelSampler(gltf, anim, channel) {
    const { track, interpolation, path } = channelTrack(gltf, anim, channel, 'issue', 'spec');
    const size = track.getValueSize() / (interpolation === 'CUBICSPLINE' ? 3 : 1);
    const result = new Float32Array(size);
    const interpolant = interpolation === 'CUBICSPLINE'
        ? new GltfCubicSplineInterpolant(track.times, track.values, size, result, path === 'rotation')
        : track.createInterpolant(result);
    return { interpolant, times: track.times, path };
}

// Every key time, every midpoint and `random` pseudo-random times in [0, last key] (seeded).
export function probeTimes(times, random = 200, seed0 = 12345) {
    const out = [];
    for (let i = 0; i < times.length; ++i) {
        out.push(times[i]);
        if (i + 1 < times.length) out.push((times[i] + times[i + 1]) / 2);
    }
    let seed = seed0;
    for (let i = 0; i < random; ++i) {
        seed = (seed * 1103515245 + 12345) % 2147483648;
        out.push((seed / 2147483648) * times[times.length - 1]);
    }
    return out;
}

// The error of y against x in the path's unit, as rigscope defines it (core/optimize/track_error.h):
// Euclidean distance (file units, scale factor, morph weight), or the rotation angle in radians.
export function valueError(path, x, y) {
    if (path === 'rotation') {
        const dot = x[0] * y[0] + x[1] * y[1] + x[2] * y[2] + x[3] * y[3];
        const s = dot < 0 ? -1 : 1;
        let chord2 = 0;
        for (let c = 0; c < 4; ++c) chord2 += (x[c] - s * y[c]) ** 2;
        return 4 * Math.asin(Math.min(1, Math.sqrt(chord2) / 2));
    }
    let sum = 0;
    for (let c = 0; c < x.length; ++c) sum += (x[c] - y[c]) ** 2;
    return Math.sqrt(sum);
}

// Largest error per path of file `after` against `before`, channels matched by animation index, target
// node and path. Returns { translation, rotation, scale, weights, missing } (missing: unmatched channels).
export function curveErrors(before, after) {
    const worst = { translation: 0, rotation: 0, scale: 0, weights: 0, missing: 0 };
    (before.json.animations ?? []).forEach((anim, a) => {
        const outAnim = after.json.animations?.[a];
        anim.channels.forEach((channel, k) => {
            if (channel.target.node === undefined) return;
            const match = outAnim?.channels.find((c) => c.target.node === channel.target.node && c.target.path === channel.target.path);
            if (!match) {
                ++worst.missing;
                return;
            }
            const x = channelSampler(before, anim, channel);
            const y = channelSampler(after, outAnim, match);
            for (const t of probeTimes(x.times, 200, 12345 + k)) {
                const e = valueError(x.path, Array.from(x.interpolant.evaluate(t)), y.interpolant.evaluate(t));
                worst[x.path] = Math.max(worst[x.path], e);
            }
        });
    });
    return worst;
}
