// Synthetic glTF files with tricky keyframe sequences for the meep cross-check. Each case is one
// channel on its own node, so a mismatch names the case.

import { buildGlb } from './glb.mjs';

const Q = Math.SQRT1_2;

// A case: path, interpolation, times, values (flat floats), or ints + componentType + normalized.
export const TRICKY_CASES = [
    { name: 'constant-runs-and-duplicates-at-end', path: 'translation', interpolation: 'LINEAR',
      times: [0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9],
      values: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 2, 0, 0, 2, 0, 0, 2, 0, 0] },
    { name: 'all-equal', path: 'scale', interpolation: 'LINEAR', times: [0, 1, 2, 3, 4],
      values: Array(15).fill(1) },
    { name: 'original-neighbours-not-last-kept', path: 'translation', interpolation: 'LINEAR',
      times: [0, 1, 2, 3, 4, 5, 6],
      values: [5, 5, 5, 5, 5, 5, 5, 5, 5, 6, 6, 6, 5, 5, 5, 5, 5, 5, 5, 5, 5] },
    { name: 'one-component-differs-by-one-ulp', path: 'translation', interpolation: 'LINEAR', times: [0, 1, 2, 3],
      values: [1, 2, 3, 1, 2, Math.fround(3 + 2.4e-7), 1, 2, 3, 1, 2, 3] },
    { name: 'signed-zero', path: 'translation', interpolation: 'LINEAR', times: [0, 1, 2, 3, 4],
      values: [0, 0, 0, -0, 0, 0, 0, -0, 0, 0, 0, -0, 1, 1, 1] },
    { name: 'rotation-stride-4-runs', path: 'rotation', interpolation: 'LINEAR', times: [0, 0.5, 1, 1.5, 2, 2.5],
      values: [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, Q, 0, Q, 0, Q, 0, Q, 0, Q, 0, Q] },
    { name: 'rotation-q-and-minus-q', path: 'rotation', interpolation: 'LINEAR', times: [0, 1, 2, 3],
      values: [0, 0, 0, 1, 0, 0, 0, -1, 0, 0, 0, 1, 0, 0, 0, 1] },
    { name: 'step-translation', path: 'translation', interpolation: 'STEP', times: [0, 1, 2, 3, 4, 5, 6],
      values: [0, 0, 0, 0, 0, 0, 3, 0, 0, 3, 0, 0, 3, 0, 0, 0, 0, 0, 0, 0, 0] },
    { name: 'step-rotation-constant', path: 'rotation', interpolation: 'STEP', times: [0, 1, 2],
      values: [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1] },
    { name: 'cubic-repeated-records', path: 'translation', interpolation: 'CUBICSPLINE', times: [0, 1, 2, 3],
      // [in, value, out] per key; keys 0..2 are identical records.
      values: [0, 0, 0, 1, 1, 1, 0, 0, 0, 0, 0, 0, 1, 1, 1, 0, 0, 0, 0, 0, 0, 1, 1, 1, 0, 0, 0, 0, 0, 0, 2, 2, 2, 0, 0, 0] },
    { name: 'cubic-rotation', path: 'rotation', interpolation: 'CUBICSPLINE', times: [0, 1, 2],
      values: [0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0] },
    { name: 'single-key', path: 'translation', interpolation: 'LINEAR', times: [0.25], values: [1, 2, 3] },
    { name: 'two-equal-keys', path: 'scale', interpolation: 'LINEAR', times: [0, 1], values: [1, 1, 1, 1, 1, 1] },
    { name: 'int16-normalized-rotation', path: 'rotation', interpolation: 'LINEAR', times: [0, 1, 2, 3, 4],
      componentType: 5122, normalized: true,
      ints: [0, 0, 0, 32767, 0, 0, 0, 32767, 0, 0, 0, 32767, 0, 23170, 0, 23170, 0, 23170, 0, 23170] },
    { name: 'int8-normalized-rotation', path: 'rotation', interpolation: 'STEP', times: [0, 1, 2, 3],
      componentType: 5120, normalized: true,
      ints: [0, 0, 0, 127, 0, 0, 0, 127, 0, 90, 0, 90, 0, 90, 0, 90] },
    { name: 'weights-two-targets', path: 'weights', interpolation: 'LINEAR', times: [0, 1, 2, 3, 4, 5],
      // stride 2: key 2 differs from its neighbours in the second target only.
      values: [0, 0, 0, 0, 0, 0.5, 0, 0, 1, 0, 1, 0] },
    { name: 'weights-step-normalized-u8', path: 'weights', interpolation: 'STEP', times: [0, 1, 2, 3],
      componentType: 5121, normalized: true, ints: [255, 0, 255, 0, 255, 0, 0, 255] },
    { name: 'interpolation-omitted-defaults-to-linear', path: 'translation', times: [0, 1, 2, 3],
      values: [1, 1, 1, 1, 1, 1, 1, 1, 1, 2, 2, 2] },
    { name: 'uint16-time-fractions', path: 'translation', interpolation: 'LINEAR',
      // times that are not exact binary fractions: Float32 rounding must agree on both sides.
      times: [0, 1 / 30, 2 / 30, 3 / 30, 4 / 30, 5 / 30], values: [1, 1, 1, 1, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 2, 2, 2] },
];

// Same-time keys (the i == 1 rule and "time equals the next key's time"). glTF requires strictly
// increasing times, so a conforming importer must refuse this file; three.js would optimize it.
export const SAME_TIME_CASES = [
    { name: 'same-time-at-i-1', path: 'translation', interpolation: 'LINEAR', times: [0, 0, 1, 2],
      values: [0, 0, 0, 1, 0, 0, 1, 0, 0, 2, 0, 0] },
];

// The glTF spec's decoding of normalized signed integers clamps at -1; three.js does not, so -32768 and
// -32767 are different values to three.js and the same value (-1) to the spec.
export const NORMALIZED_EDGE_CASES = [
    { name: 'int16-minimum', path: 'rotation', interpolation: 'LINEAR', times: [0, 1, 2],
      componentType: 5122, normalized: true, ints: [0, 0, 0, -32767, 0, 0, 0, -32768, 0, 0, 0, -32767] },
];

const TYPE_FOR_PATH = { translation: 'VEC3', scale: 'VEC3', rotation: 'VEC4', weights: 'SCALAR' };
const ARRAY_FOR = { 5120: Int8Array, 5121: Uint8Array, 5122: Int16Array, 5123: Uint16Array, 5126: Float32Array };

// One node per case (plus a root), one animation holding one channel per case. A weights case's node
// gets a one-triangle mesh with two morph targets.
export function trickyGlb(cases, animationName = 'tricky') {
    const json = {
        asset: { version: '2.0', generator: 'rigscope crosscheck' },
        scene: 0,
        scenes: [{ nodes: [0] }],
        nodes: [{ name: 'root', children: cases.map((_, i) => i + 1) }, ...cases.map((c) => ({ name: c.name }))],
        accessors: [],
        animations: [{ name: animationName, samplers: [], channels: [] }],
    };
    const blobs = [];
    const addAccessor = (typed, type, extra = {}) => {
        blobs.push({ bytes: new Uint8Array(typed.buffer.slice(0)) });
        const components = type === 'SCALAR' ? 1 : Number(type.slice(3));
        json.accessors.push({ bufferView: blobs.length - 1, componentType: extra.componentType ?? 5126,
            count: typed.length / components, type, ...extra });
        return json.accessors.length - 1;
    };
    cases.forEach((c, i) => {
        const times = Float32Array.from(c.times);
        const input = addAccessor(times, 'SCALAR', { min: [times[0]], max: [times[times.length - 1]] });
        if (c.path === 'weights') {
            const tri = Float32Array.from([0, 0, 0, 1, 0, 0, 0, 1, 0]);
            const bounds = { min: [0, 0, 0], max: [1, 1, 0] };
            const position = addAccessor(tri, 'VEC3', bounds);
            const targets = [0, 1].map(() => ({ POSITION: addAccessor(Float32Array.from(tri), 'VEC3', bounds) }));
            json.meshes = json.meshes ?? [];
            json.meshes.push({ name: `${c.name}-mesh`, primitives: [{ attributes: { POSITION: position }, targets }],
                weights: [0, 0] });
            json.nodes[i + 1].mesh = json.meshes.length - 1;
        }
        const output = c.ints
            ? addAccessor(ARRAY_FOR[c.componentType].from(c.ints), TYPE_FOR_PATH[c.path],
                  { componentType: c.componentType, normalized: c.normalized === true })
            : addAccessor(Float32Array.from(c.values), TYPE_FOR_PATH[c.path]);
        const sampler = { input, output };
        if (c.interpolation) sampler.interpolation = c.interpolation;
        json.animations[0].samplers.push(sampler);
        json.animations[0].channels.push({ sampler: i, target: { node: i + 1, path: c.path } });
    });
    return buildGlb(json, blobs);
}
