// Where two GLB files' bytes differ: header and chunk sizes, the JSON chunk split by top-level property
// (each measured as compact JSON, so key order and number spelling do not count there; the spelling
// difference is its own row), bufferViews (count, bytes, padding between and after them), accessor counts,
// and for nodes and materials which properties one file has and the other lacks.
//
//   node glb_byte_diff.mjs A.glb B.glb
//
// Prints a table; exit 0, or 2 on bad usage or a file that is not a GLB. compare_optimizers.mjs imports
// droppedJsonBytes to count what another tool's output no longer says.

import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

export function readChunks(path) {
    const bytes = readFileSync(path);
    const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    if (bytes.length < 20 || view.getUint32(0, true) !== 0x46546c67) throw new Error(`${path}: not a GLB file`);
    const chunks = [];
    for (let offset = 12; offset + 8 <= bytes.length;) {
        const length = view.getUint32(offset, true);
        chunks.push({ type: view.getUint32(offset + 4, true), length, data: bytes.subarray(offset + 8, offset + 8 + length) });
        offset += 8 + length;
    }
    const text = new TextDecoder().decode(chunks[0].data);
    return { size: bytes.length, jsonChunk: chunks[0].length, binChunk: chunks[1]?.length ?? 0, text, json: JSON.parse(text) };
}

const compact = (v) => (v === undefined ? 0 : JSON.stringify(v).length);

// Bytes of the BIN chunk outside every bufferView (alignment padding, gaps, unreferenced tails).
function padding(file) {
    const views = [...(file.json.bufferViews ?? [])].filter((v) => v.buffer === 0)
        .sort((a, b) => (a.byteOffset ?? 0) - (b.byteOffset ?? 0));
    let covered = 0;
    let end = 0;
    for (const v of views) {
        const start = Math.max(end, v.byteOffset ?? 0);
        const stop = (v.byteOffset ?? 0) + v.byteLength;
        if (stop > start) covered += stop - start;
        end = Math.max(end, stop);
    }
    return file.binChunk - covered;
}

// Per element of a top-level array: properties present in `a` and absent in `b` (count and bytes). Arrays
// of different lengths (a tool merged duplicates) are not compared element by element.
function missingProperties(a, b, key) {
    const out = {};
    if ((a.json[key] ?? []).length !== (b.json[key] ?? []).length) return out;
    (a.json[key] ?? []).forEach((element, i) => {
        const other = b.json[key]?.[i] ?? {};
        for (const [k, v] of Object.entries(element)) {
            if (k in other) continue;
            out[k] ??= { count: 0, bytes: 0 };
            out[k].count += 1;
            out[k].bytes += JSON.stringify(k).length + 1 + compact(v) + 1; // "key":value,
        }
        for (const [k, v] of Object.entries(element.extensions ?? {})) {
            if (other.extensions && k in other.extensions) continue;
            const name = `extensions.${k}`;
            out[name] ??= { count: 0, bytes: 0 };
            out[name].count += 1;
            out[name].bytes += JSON.stringify(k).length + 1 + compact(v) + 1;
        }
    });
    return out;
}

const COMPARED = ['nodes', 'materials', 'meshes'];

// JSON bytes of the node, material and mesh properties (and top-level extensionsUsed) that `a` has and `b`
// lacks: data a tool dropped rather than compacted. Returns { bytes, what: ['nodes[].scale x44', ...] }.
export function droppedJsonBytes(a, b) {
    let bytes = 0;
    const what = [];
    for (const key of COMPARED) {
        for (const [k, m] of Object.entries(missingProperties(a, b, key))) {
            if (k === 'extensions') continue; // counted per extension below
            bytes += m.bytes;
            what.push(`${key}[].${k} x${m.count}`);
        }
        const emptied = missingProperties(a, b, key).extensions;
        if (emptied) bytes += emptied.count * '"extensions":{},'.length;
    }
    if (a.json.extensionsUsed && !b.json.extensionsUsed) {
        bytes += '"extensionsUsed":,'.length + compact(a.json.extensionsUsed);
        what.push('extensionsUsed');
    }
    return { bytes, what };
}

function main() {
    const [pathA, pathB] = process.argv.slice(2);
    if (!pathA || !pathB) {
        console.error('usage: node glb_byte_diff.mjs A.glb B.glb');
        process.exit(2);
    }
    let a, b;
    try {
        a = readChunks(pathA);
        b = readChunks(pathB);
    } catch (e) {
        console.error(e.message);
        process.exit(2);
    }
    const rows = [];
    const row = (what, x, y) => rows.push([what, x, y, x - y]);
    row('file bytes', a.size, b.size);
    row('JSON chunk', a.jsonChunk, b.jsonChunk);
    row('  number spelling + whitespace (chunk - compact JSON)', a.jsonChunk - compact(a.json), b.jsonChunk - compact(b.json));
    const keys = [...new Set([...Object.keys(a.json), ...Object.keys(b.json)])];
    for (const k of keys) row(`  ${k} (compact JSON)`, compact(a.json[k]), compact(b.json[k]));
    row('BIN chunk', a.binChunk, b.binChunk);
    row('  bytes outside bufferViews (padding)', padding(a), padding(b));
    row('bufferViews (count)', a.json.bufferViews?.length ?? 0, b.json.bufferViews?.length ?? 0);
    row('accessors (count)', a.json.accessors?.length ?? 0, b.json.accessors?.length ?? 0);
    row('animation samplers (count)', (a.json.animations ?? []).reduce((n, x) => n + x.samplers.length, 0),
        (b.json.animations ?? []).reduce((n, x) => n + x.samplers.length, 0));
    console.log(`| | ${pathA} | ${pathB} | difference |`);
    console.log('|---|---|---|---|');
    for (const [what, x, y, d] of rows) console.log(`| ${what} | ${x} | ${y} | ${d} |`);
    for (const key of COMPARED) {
        for (const [first, second, label] of [[a, b, pathB], [b, a, pathA]]) {
            const missing = missingProperties(first, second, key);
            for (const [k, m] of Object.entries(missing))
                console.log(`${label} lacks ${key}[].${k} in ${m.count} ${key} (${m.bytes} bytes of JSON)`);
        }
    }
}

if (process.argv[1] === fileURLToPath(import.meta.url)) main();
