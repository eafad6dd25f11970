// Minimal, independent glTF 2.0 binary (.glb) reader and writer for the cross-checks.
//
// Reads only what animation samplers and skinned meshes need: the JSON and BIN chunks, buffer views,
// accessors (every component type, byteStride, normalized, sparse). Written from the glTF 2.0
// specification, not from RigScope's importer, so the two can disagree. Throws Error on malformed input.

import { readFileSync, writeFileSync } from 'node:fs';

const GLB_MAGIC = 0x46546c67; // 'glTF'
const CHUNK_JSON = 0x4e4f534a;
const CHUNK_BIN = 0x004e4942;

export const COMPONENT = {
    5120: { array: Int8Array, size: 1 },
    5121: { array: Uint8Array, size: 1 },
    5122: { array: Int16Array, size: 2 },
    5123: { array: Uint16Array, size: 2 },
    5125: { array: Uint32Array, size: 4 },
    5126: { array: Float32Array, size: 4 },
};

export const TYPE_SIZE = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4, MAT2: 4, MAT3: 9, MAT4: 16 };

export function parseGlb(bytes) {
    const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    if (bytes.byteLength < 20 || view.getUint32(0, true) !== GLB_MAGIC) throw new Error('not a GLB file');
    const length = view.getUint32(8, true);
    if (length > bytes.byteLength) throw new Error('GLB length past the end of the file');
    let json = null;
    let bin = null;
    for (let offset = 12; offset + 8 <= length;) {
        const chunkLength = view.getUint32(offset, true);
        const chunkType = view.getUint32(offset + 4, true);
        const start = offset + 8;
        if (start + chunkLength > length) throw new Error('GLB chunk past the end of the file');
        const chunk = bytes.subarray(start, start + chunkLength);
        if (chunkType === CHUNK_JSON && json === null) json = JSON.parse(new TextDecoder().decode(chunk));
        else if (chunkType === CHUNK_BIN && bin === null) bin = chunk;
        offset = start + chunkLength;
    }
    if (json === null) throw new Error('GLB has no JSON chunk');
    return new GltfFile(json, bin);
}

export function readGlb(path) {
    return parseGlb(new Uint8Array(readFileSync(path)));
}

// Per-component scale that three.js's GLTFLoader applies to normalized integer outputs (c * scale, no clamp).
export function normalizedScale(arrayType) {
    switch (arrayType) {
    case Int8Array: return 1 / 127;
    case Uint8Array: return 1 / 255;
    case Int16Array: return 1 / 32767;
    case Uint16Array: return 1 / 65535;
    default: throw new Error('normalized accessor with a non-integer component type');
    }
}

export class GltfFile {
    constructor(json, bin) {
        this.json = json;
        this.bin = bin;
    }

    bufferBytes(index) {
        const buffer = this.json.buffers?.[index];
        if (!buffer) throw new Error(`buffers[${index}] missing`);
        if (buffer.uri !== undefined) throw new Error(`buffers[${index}]: external buffers are not supported here`);
        if (index !== 0 || this.bin === null) throw new Error(`buffers[${index}]: no BIN chunk`);
        return this.bin;
    }

    // The accessor's components as a fresh typed array of its component type, tightly packed
    // (count * components), with sparse substitution applied. Also returns the accessor's metadata.
    accessor(index) {
        const acc = this.json.accessors?.[index];
        if (!acc) throw new Error(`accessors[${index}] missing`);
        const comp = COMPONENT[acc.componentType];
        const ncomp = TYPE_SIZE[acc.type];
        if (!comp || !ncomp) throw new Error(`accessors[${index}]: bad componentType/type`);
        const out = new comp.array(acc.count * ncomp);
        if (acc.bufferView !== undefined) {
            const bv = this.json.bufferViews[acc.bufferView];
            const bytes = this.bufferBytes(bv.buffer);
            const elementSize = comp.size * ncomp;
            const stride = bv.byteStride ?? elementSize;
            const base = (bv.byteOffset ?? 0) + (acc.byteOffset ?? 0);
            const dv = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
            if (acc.count > 0 && base + stride * (acc.count - 1) + elementSize > (bv.byteOffset ?? 0) + bv.byteLength)
                throw new Error(`accessors[${index}]: range ends past bufferViews[${acc.bufferView}]`);
            const get = getter(dv, acc.componentType);
            for (let i = 0; i < acc.count; ++i)
                for (let c = 0; c < ncomp; ++c) out[i * ncomp + c] = get(base + i * stride + c * comp.size);
        }
        if (acc.sparse) {
            const s = acc.sparse;
            const ibv = this.json.bufferViews[s.indices.bufferView];
            const vbv = this.json.bufferViews[s.values.bufferView];
            const ib = this.bufferBytes(ibv.buffer);
            const vb = this.bufferBytes(vbv.buffer);
            const idv = new DataView(ib.buffer, ib.byteOffset, ib.byteLength);
            const vdv = new DataView(vb.buffer, vb.byteOffset, vb.byteLength);
            const iget = getter(idv, s.indices.componentType);
            const vget = getter(vdv, acc.componentType);
            const ibase = (ibv.byteOffset ?? 0) + (s.indices.byteOffset ?? 0);
            const vbase = (vbv.byteOffset ?? 0) + (s.values.byteOffset ?? 0);
            const isize = COMPONENT[s.indices.componentType].size;
            for (let k = 0; k < s.count; ++k) {
                const target = iget(ibase + k * isize);
                for (let c = 0; c < ncomp; ++c)
                    out[target * ncomp + c] = vget(vbase + (k * ncomp + c) * comp.size);
            }
        }
        return { array: out, count: acc.count, components: ncomp, normalized: acc.normalized === true, def: acc };
    }

    // The accessor as Float32 values. decode 'three': the way three.js's GLTFLoader hands normalized
    // outputs to a KeyframeTrack (c * scale, no clamp, so int16 -32768 becomes -1.0000305);
    // decode 'spec': the glTF 2.0 rule for normalized integers, max(c / (2^(n-1) - 1), -1).
    accessorFloats(index, decode = 'three') {
        const a = this.accessor(index);
        if (a.array instanceof Float32Array) return a;
        const out = new Float32Array(a.array.length);
        const scale = a.normalized ? normalizedScale(a.array.constructor) : 1;
        const clamp = decode === 'spec' && a.normalized;
        for (let i = 0; i < out.length; ++i) out[i] = clamp ? Math.max(a.array[i] * scale, -1) : a.array[i] * scale;
        return { ...a, array: out };
    }
}

function getter(dv, componentType) {
    switch (componentType) {
    case 5120: return (o) => dv.getInt8(o);
    case 5121: return (o) => dv.getUint8(o);
    case 5122: return (o) => dv.getInt16(o, true);
    case 5123: return (o) => dv.getUint16(o, true);
    case 5125: return (o) => dv.getUint32(o, true);
    case 5126: return (o) => dv.getFloat32(o, true);
    default: throw new Error(`bad componentType ${componentType}`);
    }
}

// Builds a GLB from a JSON object and a list of binary blobs. Each blob becomes one buffer view (4-byte
// aligned) in buffer 0; `views` entries may carry { byteStride, target }. Returns the file's bytes.
export function buildGlb(json, blobs) {
    const parts = [];
    let offset = 0;
    json.bufferViews = [];
    for (const blob of blobs) {
        const bytes = blob.bytes instanceof Uint8Array ? blob.bytes : new Uint8Array(blob.bytes.buffer);
        const view = { buffer: 0, byteOffset: offset, byteLength: bytes.byteLength };
        if (blob.byteStride) view.byteStride = blob.byteStride;
        if (blob.target) view.target = blob.target;
        json.bufferViews.push(view);
        parts.push(bytes);
        offset += bytes.byteLength;
        const pad = (4 - (offset % 4)) % 4;
        if (pad) parts.push(new Uint8Array(pad));
        offset += pad;
    }
    json.buffers = [{ byteLength: offset }];
    const bin = new Uint8Array(offset);
    let at = 0;
    for (const p of parts) {
        bin.set(p, at);
        at += p.byteLength;
    }
    let jsonText = JSON.stringify(json);
    while (jsonText.length % 4) jsonText += ' ';
    const jsonBytes = new TextEncoder().encode(jsonText);
    const total = 12 + 8 + jsonBytes.byteLength + 8 + bin.byteLength;
    const out = new Uint8Array(total);
    const dv = new DataView(out.buffer);
    dv.setUint32(0, GLB_MAGIC, true);
    dv.setUint32(4, 2, true);
    dv.setUint32(8, total, true);
    dv.setUint32(12, jsonBytes.byteLength, true);
    dv.setUint32(16, CHUNK_JSON, true);
    out.set(jsonBytes, 20);
    const binAt = 20 + jsonBytes.byteLength;
    dv.setUint32(binAt, bin.byteLength, true);
    dv.setUint32(binAt + 4, CHUNK_BIN, true);
    out.set(bin, binAt + 8);
    return out;
}

export function writeGlb(path, json, blobs) {
    writeFileSync(path, buildGlb(json, blobs));
}
