// rigscope-cli optimize --mode lossy --quantize against gltfpack (npm, pinned in package.json) at equal error
// measured in WORLD space, where both files are compared on what the viewer sees. gltfpack rebuilds the scene
// (it moves transforms between nodes, re-bases meshes and skins for its vertex quantisation, resamples clips),
// so comparing local node curves says nothing; instead, at the same times of every clip, the same three.js
// evaluation (../three_scene.mjs) of the input and of each output gives
//   - joint: the world position of every skin joint, matched by node name (file units of the scene root,
//     metres for these characters), and the world rotation angle of each joint (radians);
//   - box: the skinned mesh's axis-aligned box (three.js SkinnedMesh.computeBoundingBox), largest corner
//     distance: bind-pose and vertex-order independent, and it includes gltfpack's mesh quantisation.
// rigscope's --tolerance T is then bisected (log scale) to the largest T whose joint-position error and box
// error are both no larger than gltfpack's, and the sizes at that equal error are reported, beside gltfpack with -noq (no mesh
// quantisation: its mesh data stays float, as rigscope leaves meshes as they are).
//
//   node compare_gltfpack.mjs --cli PATH [--assets DIR | --file F.glb] [--table] [--frames N]
//
// gltfpack runs with -kn -km -ke (named nodes, named materials and extras kept) and its default animation
// settings (-at 16 -ar 12 -as 16 -af 30). Reports, checks nothing about sizes; exit 0, 2 bad usage, 77 skip
// (no characters: set RIGSCOPE_TEST_ASSETS or pass --assets DIR).

import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, statSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { basename, join } from 'node:path';

import { Box3, Quaternion, Sphere, Vector3 } from 'three';

import { assetFiles, parseArgs, requireCli, runCliJson, skip } from '../common.mjs';
import { readGlb } from '../glb.mjs';
import { ThreeCharacter } from '../three_scene.mjs';

const ASSETS = ['Soldier.glb', 'Xbot.glb', 'RobotExpressive.glb', 'Fox.glb'];
const GLTFPACK_KEEP = ['-kn', '-km', '-ke'];

function gltfpack(input, output, extra) {
    const require = createRequire(import.meta.url);
    const cli = join(require.resolve('gltfpack/package.json'), '..', 'cli.js');
    const r = spawnSync(process.execPath, [cli, '-i', input, '-o', output, ...GLTFPACK_KEEP, ...extra], { encoding: 'utf8' });
    if (r.status !== 0) throw new Error(`gltfpack ${extra.join(' ')} failed: ${r.stderr}`);
}

function rigscope(cli, input, output, tolerance) {
    return runCliJson(cli, ['optimize', input, '--mode', 'lossy', '--quantize', '--tolerance', String(tolerance),
        '-o', output, '--json']).json;
}

// Bytes of the accessors animation samplers read (each once): the animation data the file holds.
function animationBytes(gltf) {
    const seen = new Set();
    let bytes = 0;
    for (const anim of gltf.json.animations ?? []) {
        for (const s of anim.samplers) {
            for (const a of [s.input, s.output]) {
                if (seen.has(a)) continue;
                seen.add(a);
                const acc = gltf.accessor(a);
                bytes += acc.array.byteLength;
            }
        }
    }
    return bytes;
}

// Node index of every skin joint by name (names used once only), and the clips by name.
function jointsByName(gltf) {
    const count = new Map();
    for (const n of gltf.json.nodes ?? []) if (n.name) count.set(n.name, (count.get(n.name) ?? 0) + 1);
    const out = new Map();
    for (const skin of gltf.json.skins ?? [])
        for (const j of skin.joints) {
            const name = gltf.json.nodes[j].name;
            if (name && count.get(name) === 1) out.set(name, j);
        }
    return out;
}

// The input's poses at `frames` evenly spaced times of every clip (last key included), as world joint
// positions and rotations by name and the skinned box, so outputs are measured against the same numbers.
class PoseProbe {
    constructor(gltf, frames) {
        this.character = new ThreeCharacter(gltf);
        this.joints = jointsByName(gltf);
        this.clips = (gltf.json.animations ?? []).map((anim, index) => {
            let end = 0;
            for (const s of anim.samplers) {
                const acc = gltf.json.accessors[s.input];
                end = Math.max(end, acc.max?.[0] ?? 0);
            }
            const times = Array.from({ length: frames }, (_, i) => (end * i) / Math.max(frames - 1, 1));
            return { index, name: anim.name ?? `animations[${index}]`, times };
        });
    }

    // [{ positions: Map(name -> Vector3), rotations: Map(name -> Quaternion), box: Box3 }] per clip and time.
    poses(clipIndex, times) {
        const pose = this.character.clipSampler(clipIndex);
        return times.map((t) => {
            pose(t);
            const positions = new Map();
            const rotations = new Map();
            for (const [name, j] of this.joints) {
                const node = this.character.nodes[j];
                positions.set(name, new Vector3().setFromMatrixPosition(node.matrixWorld));
                rotations.set(name, node.getWorldQuaternion(new Quaternion()));
            }
            const box = this.character.computeBounds(new Box3(), new Sphere()).box.clone();
            return { positions, rotations, box };
        });
    }
}

function boxError(a, b) {
    return Math.max(a.min.distanceTo(b.min), a.max.distanceTo(b.max));
}

// World-space error of `output` against the input probe: { joint, rotation, box, joints (matched) }.
function worldErrors(reference, referencePoses, output, frames) {
    const probe = new PoseProbe(output, frames);
    const worst = { joint: 0, rotation: 0, box: 0, joints: 0 };
    for (const clip of reference.clips) {
        const match = probe.clips.find((c) => c.name === clip.name);
        if (!match) throw new Error(`clip '${clip.name}' is missing from the output`);
        const theirs = probe.poses(match.index, clip.times);
        referencePoses[clip.index].forEach((ours, i) => {
            for (const [name, p] of ours.positions) {
                const q = theirs[i].positions.get(name);
                if (!q) continue;
                const d = p.distanceTo(q);
                if (d > worst.joint) [worst.joint, worst.jointAt] = [d, `${name} t=${clip.times[i].toFixed(3)}`];
                const angle = ours.rotations.get(name).angleTo(theirs[i].rotations.get(name));
                if (angle > worst.rotation) [worst.rotation, worst.rotationAt] = [angle, `${name} t=${clip.times[i].toFixed(3)}`];
            }
            worst.box = Math.max(worst.box, boxError(ours.box, theirs[i].box));
        });
        worst.joints = [...reference.joints.keys()].filter((n) => probe.joints.has(n)).length;
    }
    return worst;
}

async function compareFile(cli, file, dir, frames, rows) {
    const tag = basename(file, '.glb');
    const input = readGlb(file);
    const reference = new PoseProbe(input, frames);
    const referencePoses = reference.clips.map((c) => reference.poses(c.index, c.times));
    const measure = (path) => worldErrors(reference, referencePoses, readGlb(path), frames);
    const row = (tool, path, errors, extra = {}) =>
        rows.push({ file: tag, tool, bytes: statSync(path).size, animation: animationBytes(readGlb(path)), errors, ...extra });

    // rigscope at one tolerance, measured; the bisections of both variants often visit the same points.
    const runs = new Map();
    const runAt = (tolerance) => {
        const ours = join(dir, `${tag}.rigscope-${runs.size}.glb`);
        rigscope(cli, file, ours, tolerance);
        return { errors: measure(ours), bytes: statSync(ours).size, animation: animationBytes(readGlb(ours)) };
    };
    const variants = [
        { tool: 'gltfpack -kn -km -ke (defaults)', extra: [] },
        { tool: 'gltfpack -kn -km -ke -noq', extra: ['-noq'] },
    ];
    for (const v of variants) {
        const packed = join(dir, `${tag}.gltfpack${v.extra.join('')}.glb`);
        gltfpack(file, packed, v.extra);
        const target = measure(packed);
        row(v.tool, packed, target);
        // Largest T (log-bisected over [1e-7, 1]) whose joint and box errors are no larger than gltfpack's.
        let lo = Math.log(1e-7);
        let hi = Math.log(1);
        let best = null;
        for (let step = 0; step < 14; ++step) {
            const mid = (lo + hi) / 2;
            const tolerance = Math.exp(mid);
            const run = runs.get(tolerance) ?? runAt(tolerance);
            runs.set(tolerance, run);
            if (run.errors.joint <= target.joint && run.errors.box <= target.box) {
                best = { tolerance, ...run };
                lo = mid;
            } else {
                hi = mid;
            }
        }
        if (best) {
            rows.push({ file: tag, tool: `rigscope lossy --quantize --tolerance ${best.tolerance.toPrecision(3)} (errors <= ${v.extra.length ? '-noq' : 'defaults'})`,
                bytes: best.bytes, animation: best.animation, errors: best.errors });
        } else {
            rows.push({ file: tag, tool: 'rigscope: no tolerance >= 1e-7 reaches gltfpack\'s error', bytes: NaN, animation: NaN,
                errors: { joint: NaN, rotation: NaN, box: NaN, joints: 0 } });
        }
    }
    rows.push({ file: tag, tool: 'input', bytes: statSync(file).size, animation: animationBytes(input),
        errors: { joint: 0, rotation: 0, box: 0, joints: reference.joints.size } });
}

async function main() {
    const args = parseArgs(process.argv.slice(2));
    const cli = requireCli(args);
    const files = args.file ? [args.file] : assetFiles(args, ASSETS);
    if (files.length === 0) skip('real characters not found (set RIGSCOPE_TEST_ASSETS or pass --assets DIR)');
    const frames = Number(args.frames ?? 61);
    if (!(frames >= 2)) {
        console.error('compare_gltfpack: --frames must be at least 2');
        process.exit(2);
    }
    const rows = [];
    const tmp = mkdtempSync(join(tmpdir(), 'rigscope-gltfpack-'));
    try {
        for (const f of files) await compareFile(cli, f, tmp, frames, rows);
    } finally {
        rmSync(tmp, { recursive: true, force: true });
    }
    const e = (x) => (Number.isFinite(x) ? x.toExponential(2) : '-');
    if (args.table) {
        console.log('| file | tool | file bytes | animation bytes | joint position error | joint rotation error (rad) | skinned box error | joints matched |');
        console.log('|---|---|---|---|---|---|---|---|');
        for (const r of rows)
            console.log(`| ${r.file} | ${r.tool} | ${r.bytes} | ${r.animation} | ${e(r.errors.joint)} | ${e(r.errors.rotation)} | ${e(r.errors.box)} | ${r.errors.joints} |`);
    } else {
        for (const r of rows)
            console.log(`${r.file}: ${r.tool}: ${r.bytes} bytes (animation ${r.animation}), joint ${e(r.errors.joint)}, ` +
                `rotation ${e(r.errors.rotation)}, box ${e(r.errors.box)}, ${r.errors.joints} joints` +
                (r.errors.jointAt ? ` (largest: position ${r.errors.jointAt}, rotation ${r.errors.rotationAt})` : ''));
    }
}

main();
