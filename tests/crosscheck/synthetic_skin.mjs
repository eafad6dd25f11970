// A synthetic skinned character that exercises what real files rarely do at once: a joint given by a
// `matrix`, a skinned mesh node with its own (ignored, by the glTF rule) transform, normalized u8 and u16
// weights, u8 and u16 joints, positions interleaved in a strided buffer view, a skin without inverse
// bind matrices (identity) next to one with them, and LINEAR, STEP and CUBICSPLINE clips.

import { Matrix4, Quaternion, Vector3 } from 'three';

import { buildGlb } from './glb.mjs';

const JOINTS = 4; // root -> a -> b -> c, a chain along +Y

function restWorld() {
    // Local transforms: root at the origin, then 1 unit steps up; `a` is given as a matrix.
    const locals = [
        new Matrix4().makeTranslation(0, 0, 0),
        new Matrix4().compose(new Vector3(0, 1, 0), new Quaternion().setFromAxisAngle(new Vector3(0, 0, 1), 0.1), new Vector3(1, 1, 1)),
        new Matrix4().makeTranslation(0, 1, 0),
        new Matrix4().makeTranslation(0, 1, 0),
    ];
    const world = [];
    locals.forEach((m, i) => world.push(i === 0 ? m.clone() : world[i - 1].clone().multiply(m)));
    return { locals, world };
}

// A tube of rings around the chain: `rings` rings of `around` vertices from y = 0 to y = 3.
function tube(rings, around, radius) {
    const positions = [];
    for (let r = 0; r < rings; ++r) {
        const y = (3 * r) / (rings - 1);
        for (let k = 0; k < around; ++k) {
            const a = (2 * Math.PI * k) / around;
            positions.push(radius * Math.cos(a), y, radius * Math.sin(a));
        }
    }
    return positions;
}

// Two influences per vertex, split between the joints below and above its height, as integers summing
// to `full` (255 or 65535) so normalized weights add up to exactly 1.
function influences(positions, full) {
    const joints = [];
    const weights = [];
    for (let i = 0; i < positions.length / 3; ++i) {
        const y = Math.min(positions[3 * i + 1], 2.999);
        const lower = Math.floor(y);
        const f = y - lower;
        const upper = Math.min(lower + 1, JOINTS - 1);
        const wUpper = Math.round(f * full);
        joints.push(lower, upper, 0, 0);
        weights.push(full - wUpper, wUpper, 0, 0);
    }
    return { joints, weights };
}

export function syntheticSkinGlb() {
    const { locals, world } = restWorld();
    const blobs = [];
    const accessors = [];
    const add = (typed, type, componentType, extra = {}, blob = {}) => {
        blobs.push({ bytes: new Uint8Array(typed.buffer.slice(typed.byteOffset, typed.byteOffset + typed.byteLength)), ...blob });
        const components = { SCALAR: 1, VEC3: 3, VEC4: 4, MAT4: 16 }[type];
        accessors.push({ bufferView: blobs.length - 1, componentType, count: extra.count ?? typed.length / components, type, ...extra });
        return accessors.length - 1;
    };
    const minMax = (p) => {
        const min = [Infinity, Infinity, Infinity];
        const max = [-Infinity, -Infinity, -Infinity];
        for (let i = 0; i < p.length; i += 3)
            for (let k = 0; k < 3; ++k) {
                min[k] = Math.min(min[k], Math.fround(p[i + k]));
                max[k] = Math.max(max[k], Math.fround(p[i + k]));
            }
        return { min, max };
    };

    // Primitive 0: positions interleaved with a padding float (byteStride 16), u8 joints, u8 weights.
    const p0 = tube(13, 12, 0.3);
    const interleaved = new Float32Array((p0.length / 3) * 4);
    for (let i = 0; i < p0.length / 3; ++i) interleaved.set([p0[3 * i], p0[3 * i + 1], p0[3 * i + 2], 7], 4 * i);
    const pos0 = add(interleaved, 'VEC3', 5126, { count: p0.length / 3, ...minMax(p0) }, { byteStride: 16, target: 34962 });
    const inf0 = influences(p0, 255);
    const j0 = add(Uint8Array.from(inf0.joints), 'VEC4', 5121, {}, { target: 34962 });
    const w0 = add(Uint8Array.from(inf0.weights), 'VEC4', 5121, { normalized: true }, { target: 34962 });
    // Primitive 1: a wider tube, u16 joints, u16 weights.
    const p1 = tube(7, 9, 0.5);
    const pos1 = add(Float32Array.from(p1), 'VEC3', 5126, minMax(p1), { target: 34962 });
    const inf1 = influences(p1, 65535);
    const j1 = add(Uint16Array.from(inf1.joints), 'VEC4', 5123, {}, { target: 34962 });
    const w1 = add(Uint16Array.from(inf1.weights), 'VEC4', 5123, { normalized: true }, { target: 34962 });
    const ibm = new Float32Array(16 * JOINTS);
    world.forEach((m, i) => ibm.set(m.clone().invert().toArray(), 16 * i));
    const ibmAccessor = add(ibm, 'MAT4', 5126);
    // Primitive 2 on a second skin without inverseBindMatrices: its vertices are given in joint space.
    const p2 = tube(3, 6, 0.2).map((v, i) => (i % 3 === 1 ? v / 3 : v));
    const pos2 = add(Float32Array.from(p2), 'VEC3', 5126, minMax(p2), { target: 34962 });
    const j2 = add(Uint8Array.from(Array.from({ length: p2.length / 3 }, () => [3, 0, 0, 0]).flat()), 'VEC4', 5121, {}, { target: 34962 });
    const w2 = add(Float32Array.from(Array.from({ length: p2.length / 3 }, () => [1, 0, 0, 0]).flat()), 'VEC4', 5126, {}, { target: 34962 });

    const samplers = [];
    const animations = [];
    const time = (values) => add(Float32Array.from(values), 'SCALAR', 5126, { min: [values[0]], max: [values[values.length - 1]] });
    const rot = (axis, angle) => new Quaternion().setFromAxisAngle(new Vector3(...axis), angle).toArray();
    const sampler = (times, values, type, interpolation) => {
        samplers.push({ input: time(times), output: add(Float32Array.from(values), type, 5126), interpolation });
        return samplers.length - 1;
    };
    // Clip "Linear": root translation, joint b rotation, joint c scale, LINEAR (`a` has a matrix, which
    // glTF forbids animating).
    {
        samplers.length = 0;
        const s0 = sampler([0, 0.5, 1], [0, 0, 0, 0.5, 0.2, 0, 0, 0, 0.4], 'VEC3', 'LINEAR');
        const s1 = sampler([0, 0.5, 1], [...rot([0, 0, 1], 0.1), ...rot([0, 0, 1], 1.2), ...rot([1, 0, 0], -0.8)], 'VEC4', 'LINEAR');
        const s2 = sampler([0, 1], [1, 1, 1, 1.5, 0.7, 1.2], 'VEC3', 'LINEAR');
        animations.push({ name: 'Linear', samplers: [...samplers], channels: [
            { sampler: s0, target: { node: 0, path: 'translation' } },
            { sampler: s1, target: { node: 2, path: 'rotation' } },
            { sampler: s2, target: { node: 3, path: 'scale' } }] });
    }
    // Clip "Step": joint b rotation, STEP.
    {
        samplers.length = 0;
        const s0 = sampler([0, 0.3, 0.6, 0.9], [...rot([0, 0, 1], 0), ...rot([0, 0, 1], 0.9), ...rot([1, 0, 0], 0.9), ...rot([0, 1, 0], 2)], 'VEC4', 'STEP');
        animations.push({ name: 'Step', samplers: [...samplers], channels: [{ sampler: s0, target: { node: 2, path: 'rotation' } }] });
    }
    // Clip "Cubic": joint b rotation and joint c translation, CUBICSPLINE [in, value, out] records.
    {
        samplers.length = 0;
        const q = [rot([0, 0, 1], 0.1), rot([0, 0, 1], 1.0), rot([1, 0, 0], 0.7)];
        const tangent = [0.2, -0.1, 0.3, 0];
        const recordsQ = q.flatMap((v) => [...tangent, ...v, ...tangent.map((x) => -x)]);
        const s0 = sampler([0, 0.4, 1.2], recordsQ, 'VEC4', 'CUBICSPLINE');
        const recordsT = [[0, 1, 0], [0.5, 1.2, 0], [0, 1, 0.6]].flatMap((v) => [1, 0, 0, ...v, 0, 2, 0]);
        const s1 = sampler([0, 0.4, 1.2], recordsT, 'VEC3', 'CUBICSPLINE');
        animations.push({ name: 'Cubic', samplers: [...samplers], channels: [
            { sampler: s0, target: { node: 2, path: 'rotation' } },
            { sampler: s1, target: { node: 3, path: 'translation' } }] });
    }

    const json = {
        asset: { version: '2.0', generator: 'rigscope crosscheck' },
        scene: 0,
        scenes: [{ nodes: [0, 4, 5] }],
        nodes: [
            { name: 'root', children: [1] },
            { name: 'a', matrix: locals[1].toArray(), children: [2] },
            { name: 'b', translation: [0, 1, 0], children: [3] },
            { name: 'c', translation: [0, 1, 0] },
            // The skinned mesh nodes carry transforms the glTF rule says to ignore.
            { name: 'body', mesh: 0, skin: 0, translation: [5, 0, 0], rotation: rot([0, 1, 0], 1), scale: [2, 2, 2] },
            { name: 'tip', mesh: 1, skin: 1, translation: [0, -3, 0] },
        ],
        meshes: [
            { name: 'Body', primitives: [
                { attributes: { POSITION: pos0, JOINTS_0: j0, WEIGHTS_0: w0 } },
                { attributes: { POSITION: pos1, JOINTS_0: j1, WEIGHTS_0: w1 } }] },
            { name: 'Tip', primitives: [{ attributes: { POSITION: pos2, JOINTS_0: j2, WEIGHTS_0: w2 } }] },
        ],
        skins: [
            { name: 'BodySkin', joints: [0, 1, 2, 3], inverseBindMatrices: ibmAccessor, skeleton: 0 },
            { name: 'TipSkin', joints: [0, 1, 2, 3] },
        ],
        accessors,
        animations,
    };
    return buildGlb(json, blobs);
}
