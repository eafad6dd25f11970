// glTF animation channels as three.js KeyframeTracks, built the way three.js's GLTFLoader builds them
// (same track classes, Float32 times, normalized outputs scaled by c * 1/(2^(n-1)-1) without a clamp,
// CUBICSPLINE values kept as whole [in, value, out] records).

import {
    InterpolateDiscrete,
    InterpolateLinear,
    InterpolateSmooth,
    NumberKeyframeTrack,
    QuaternionKeyframeTrack,
    VectorKeyframeTrack,
} from 'three';

const TRACK_TYPE = {
    translation: VectorKeyframeTrack,
    scale: VectorKeyframeTrack,
    rotation: QuaternionKeyframeTrack,
    weights: NumberKeyframeTrack,
};

const PROPERTY = { translation: 'position', scale: 'scale', rotation: 'quaternion', weights: 'morphTargetInfluences' };

// How a CUBICSPLINE channel is turned into a track:
//  'issue':      the seed's rule (issue 5): a smooth track, so optimize() only applies the same-time rule.
//  'gltfloader': what three.js's GLTFLoader does: a custom interpolant, so getInterpolation() is not
//                InterpolateSmooth and optimize() compares whole records by value.
// decode: 'three' (GLTFLoader's scaling of normalized outputs) or 'spec' (glTF's, clamped at -1).
export function channelTrack(gltf, animation, channel, cubicMode = 'issue', decode = 'three') {
    const sampler = animation.samplers[channel.sampler];
    const path = channel.target.path;
    const interpolation = sampler.interpolation ?? 'LINEAR';
    const times = gltf.accessorFloats(sampler.input, decode).array;
    const values = gltf.accessorFloats(sampler.output, decode).array;
    const name = `n${channel.target.node}.${PROPERTY[path]}`;
    let track;
    if (interpolation === 'CUBICSPLINE') {
        // The class only matters to optimize() through getValueSize() and getInterpolation().
        if (cubicMode === 'issue') {
            track = new VectorKeyframeTrack(name, times, values, InterpolateSmooth);
        } else {
            track = new (TRACK_TYPE[path])(name, times, values);
            track.createInterpolant = function customCubicSpline() {
                throw new Error('not sampled here');
            };
        }
    } else {
        const mode = interpolation === 'STEP' ? InterpolateDiscrete : InterpolateLinear;
        track = new (TRACK_TYPE[path])(name, times, values, mode);
    }
    return { track, path, interpolation, node: channel.target.node };
}

export { PROPERTY };
