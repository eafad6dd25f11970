// Cross-check of `rigscope-cli bounds --clip C --samples N --json` against three.js's own skinned bounds.
//
//   node bounds_three.mjs --cli PATH (--sample FILE | --synthetic | --assets DIR) [--samples N]
//   node bounds_three.mjs --cli PATH --timing FILE [--clip NAME] [--frames 600]
//
// Per clip and sampled time, three.js poses the character (its interpolants, Object3D.updateMatrixWorld)
// and skins it (SkinnedMesh.getVertexPosition / computeBoundingBox / computeBoundingSphere). With eps =
// 1e-4 of the rest-pose box diagonal:
//  - RigScope's per-frame box equals three.js's within eps;
//  - RigScope's sphere contains every vertex three.js skinned (within eps), is no larger than three.js's
//    grow-by-point sphere (+eps), and no smaller than half the farthest pair found from an extreme vertex;
//  - RigScope's outsideBindPose fraction lies between the fractions of vertices outside its bind-pose box
//    by more than eps and by more than -eps;
//  - the clip box equals the union of the frame boxes, the clip sphere contains every frame's vertices.
// --timing measures three.js doing the whole job for --frames evenly spaced frames (read, build, pose,
// computeBoundingBox + computeBoundingSphere) against the CLI's wall time for --samples frames; it prints
// the numbers and asserts nothing about them.
// Exit 0 all checks hold, 1 a mismatch, 2 bad usage, 77 (skip) when the real characters are absent.

import { writeFileSync } from 'node:fs';
import { basename, join } from 'node:path';

import { assetFiles, Checker, parseArgs, requireCli, runCli, runCliJson, skip, withTempDir } from './common.mjs';
import { Sphere, Vector3 } from 'three';

import { readGlb } from './glb.mjs';
import { syntheticSkinGlb } from './synthetic_skin.mjs';
import { ThreeCharacter } from './three_scene.mjs';

const ASSETS = ['Soldier.glb', 'Xbot.glb', 'RobotExpressive.glb', 'Fox.glb'];

function clipArgument(animations, a) {
    const name = animations[a].name;
    const unique = name && animations.filter((x) => x.name === name).length === 1 && !/^\d+$/.test(name);
    return unique ? name : String(a);
}

// The clip's duration: its latest key time (the input accessors' max, else read from the data).
function clipDuration(gltf, a) {
    const anim = gltf.json.animations[a];
    let duration = 0;
    for (const ch of anim.channels) {
        const times = gltf.accessorFloats(anim.samplers[ch.sampler].input).array;
        duration = Math.max(duration, times[times.length - 1]);
    }
    return duration;
}

function maxAbsDiff(a, b) {
    return Math.max(...a.map((x, i) => Math.abs(x - b[i])));
}

// Half the distance of the farthest pair reached from an extreme vertex: a lower bound of any enclosing
// sphere's radius.
function halfDiameterLowerBound(v, n) {
    let far = 0;
    let best = -1;
    for (let i = 0; i < n; ++i) {
        const d = v[3 * i] * v[3 * i] + v[3 * i + 1] * v[3 * i + 1] + v[3 * i + 2] * v[3 * i + 2];
        if (d > best) { best = d; far = i; }
    }
    best = 0;
    for (let i = 0; i < n; ++i) {
        const dx = v[3 * i] - v[3 * far];
        const dy = v[3 * i + 1] - v[3 * far + 1];
        const dz = v[3 * i + 2] - v[3 * far + 2];
        best = Math.max(best, dx * dx + dy * dy + dz * dz);
    }
    return Math.sqrt(best) / 2;
}

function maxDistanceFrom(v, n, c) {
    let best = 0;
    for (let i = 0; i < n; ++i) {
        const dx = v[3 * i] - c[0];
        const dy = v[3 * i + 1] - c[1];
        const dz = v[3 * i + 2] - c[2];
        best = Math.max(best, dx * dx + dy * dy + dz * dz);
    }
    return Math.sqrt(best);
}

function outsideCount(v, n, box, margin) {
    let count = 0;
    for (let i = 0; i < n; ++i) {
        for (let k = 0; k < 3; ++k) {
            const x = v[3 * i + k];
            if (x < box.min[k] - margin || x > box.max[k] + margin) { ++count; break; }
        }
    }
    return count;
}

function checkFile(cli, file, samples, checker) {
    const tag = basename(file);
    const gltf = readGlb(file);
    const character = new ThreeCharacter(gltf);
    if (!checker.check(character.meshes.length > 0, `${tag}: no skinned mesh`)) return;
    const rest = character.computeBounds();
    const eps = 1e-4 * rest.box.min.distanceTo(rest.box.max);
    const n = character.vertexCount;
    const verts = new Float64Array(3 * n);
    const ratios = [];
    const growRatios = [];
    const grow = new Sphere();
    const point = new Vector3();
    let frames = 0;
    let meshChecks = 0;
    let worstBox = 0;
    // Without a clip: one sample, the rest pose, and the bind-pose bounds (the bind shape placed by the
    // mesh nodes' rest world matrices).
    {
        const { json } = runCliJson(cli, ['bounds', file, '--json']);
        character.restPose();
        character.skinnedVertices(verts);
        const restDiff = Math.max(maxAbsDiff(json.samples[0].aabb.min, rest.box.min.toArray()),
            maxAbsDiff(json.samples[0].aabb.max, rest.box.max.toArray()));
        checker.check(json.samples.length === 1 && restDiff <= eps, `${tag} rest pose: ${json.samples.length} samples, ` +
            `box differs from three.js's by ${restDiff}`);
        checker.check(maxDistanceFrom(verts, n, json.samples[0].sphere.center) <= json.samples[0].sphere.radius + eps,
            `${tag} rest pose: sphere misses a vertex`);
        character.bindShapeVertices(verts);
        const bind = { min: [Infinity, Infinity, Infinity], max: [-Infinity, -Infinity, -Infinity] };
        for (let i = 0; i < n; ++i)
            for (let k = 0; k < 3; ++k) {
                bind.min[k] = Math.min(bind.min[k], verts[3 * i + k]);
                bind.max[k] = Math.max(bind.max[k], verts[3 * i + k]);
            }
        const bindDiff = Math.max(maxAbsDiff(json.bindPose.aabb.min, bind.min), maxAbsDiff(json.bindPose.aabb.max, bind.max));
        checker.check(bindDiff <= eps, `${tag} bind pose: box differs by ${bindDiff}: rigscope ${JSON.stringify(json.bindPose.aabb)} ` +
            `three.js ${JSON.stringify(bind)}`);
        const bindReach = maxDistanceFrom(verts, n, json.bindPose.sphere.center);
        checker.check(bindReach <= json.bindPose.sphere.radius + eps, `${tag} bind pose: sphere misses a vertex by ${bindReach - json.bindPose.sphere.radius}`);
        checker.check(json.bindPose.sphere.radius >= halfDiameterLowerBound(verts, n) - eps, `${tag} bind pose: sphere too small`);
    }
    const animations = gltf.json.animations ?? [];
    animations.forEach((anim, a) => {
        const clip = clipArgument(animations, a);
        const where = `${tag} clip '${clip}'`;
        const { json } = runCliJson(cli, ['bounds', file, '--clip', clip, '--samples', String(samples), '--json']);
        // N evenly spaced times from 0 to the clip's duration, duplicates removed (one for a 0 s clip).
        const duration = clipDuration(gltf, a);
        const expected = [...new Set(Array.from({ length: samples }, (_, i) => (samples > 1 ? (duration * i) / (samples - 1) : 0)))];
        if (!checker.check(json.samples.length === expected.length &&
            json.samples.every((s, i) => Math.abs(s.time - expected[i]) <= 1e-6 * Math.max(1, duration)),
            `${where}: sample times [${json.samples.map((s) => s.time).slice(0, 6)}...] (${json.samples.length}), ` +
            `expected ${expected.length} from 0 to ${duration}`)) return;
        const pose = character.clipSampler(a);
        const union = { min: [Infinity, Infinity, Infinity], max: [-Infinity, -Infinity, -Infinity] };
        let clipSphereWorst = 0;
        for (const s of json.samples) {
            const at = `${where} t=${s.time}`;
            pose(s.time);
            const { box, sphere } = character.computeBounds();
            character.skinnedVertices(verts);
            ++frames;
            const boxDiff = Math.max(maxAbsDiff(s.aabb.min, box.min.toArray()), maxAbsDiff(s.aabb.max, box.max.toArray()));
            worstBox = Math.max(worstBox, boxDiff);
            checker.check(boxDiff <= eps, `${at}: box differs from three.js's by ${boxDiff} (eps ${eps}): ` +
                `rigscope ${JSON.stringify(s.aabb)} three ${JSON.stringify({ min: box.min.toArray(), max: box.max.toArray() })}`);
            for (let k = 0; k < 3; ++k) {
                union.min[k] = Math.min(union.min[k], box.min.getComponent(k));
                union.max[k] = Math.max(union.max[k], box.max.getComponent(k));
            }
            const threeReach = maxDistanceFrom(verts, n, sphere.center.toArray());
            checker.check(threeReach <= sphere.radius + eps, `${at}: three.js's sphere misses a vertex by ${threeReach - sphere.radius}`);
            const reach = maxDistanceFrom(verts, n, s.sphere.center);
            checker.check(reach <= s.sphere.radius + eps,
                `${at}: rigscope's sphere (r ${s.sphere.radius}) misses a vertex at distance ${reach}`);
            checker.check(s.sphere.radius <= sphere.radius + eps,
                `${at}: rigscope's radius ${s.sphere.radius} exceeds three.js's grow-by-point radius ${sphere.radius}`);
            const lower = halfDiameterLowerBound(verts, n);
            checker.check(s.sphere.radius >= lower - eps, `${at}: rigscope's radius ${s.sphere.radius} is below ` +
                `half a vertex pair's distance ${lower}: it cannot contain both`);
            ratios.push(s.sphere.radius / sphere.radius);
            // One grow-by-point pass over all vertices of all meshes (three.js's Sphere.expandByPoint).
            grow.makeEmpty();
            for (let i = 0; i < n; ++i) grow.expandByPoint(point.set(verts[3 * i], verts[3 * i + 1], verts[3 * i + 2]));
            checker.check(s.sphere.radius <= grow.radius + eps,
                `${at}: rigscope's radius ${s.sphere.radius} exceeds one grow-by-point pass's ${grow.radius}`);
            growRatios.push(s.sphere.radius / grow.radius);
            const lo = outsideCount(verts, n, json.bindPose.aabb, eps) / n;
            const hi = outsideCount(verts, n, json.bindPose.aabb, -eps) / n;
            // The CLI reports the fraction in single precision.
            checker.check(s.outsideBindPose >= lo - 1e-6 && s.outsideBindPose <= hi + 1e-6,
                `${at}: outsideBindPose ${s.outsideBindPose} not within [${lo}, ${hi}] counted from three.js's vertices`);
            clipSphereWorst = Math.max(clipSphereWorst, maxDistanceFrom(verts, n, json.clipBounds.sphere.center) - json.clipBounds.sphere.radius);
        }
        // Per skinned mesh (--mesh NAME) at a few of the same times.
        for (const node of new Set(character.meshes.map((m) => m.userData.node))) {
            const meshName = gltf.json.meshes[gltf.json.nodes[node].mesh].name;
            const skinnedNodes = character.meshes.filter((m) => gltf.json.meshes[gltf.json.nodes[m.userData.node].mesh].name === meshName);
            if (!meshName || new Set(skinnedNodes.map((m) => m.userData.node)).size !== 1) continue;
            const times = json.samples.filter((_, i) => i % 8 === 3).map((s) => s.time);
            if (times.length === 0) continue;
            const per = runCliJson(cli, ['bounds', file, '--clip', clip, '--mesh', meshName, '--json',
                ...times.flatMap((t) => ['--time', String(t)])]).json;
            if (!checker.check(per.samples.length === times.length, `${where} --mesh ${meshName}: ${per.samples.length} samples`)) continue;
            per.samples.forEach((s, i) => {
                pose(times[i]);
                const { box } = character.computeBounds(undefined, undefined, node);
                const d = Math.max(maxAbsDiff(s.aabb.min, box.min.toArray()), maxAbsDiff(s.aabb.max, box.max.toArray()));
                checker.check(d <= eps, `${where} --mesh ${meshName} t=${times[i]}: box differs from three.js's by ${d}`);
            });
            ++meshChecks;
        }
        const clipDiff = Math.max(maxAbsDiff(json.clipBounds.aabb.min, union.min), maxAbsDiff(json.clipBounds.aabb.max, union.max));
        checker.check(clipDiff <= eps, `${where}: clip box differs from the union of three.js's frame boxes by ${clipDiff}`);
        checker.check(clipSphereWorst <= eps, `${where}: clip sphere misses a sampled vertex by ${clipSphereWorst}`);
    });
    const summary = (r) => {
        r.sort((x, y) => x - y);
        const mean = r.reduce((sum, x) => sum + x, 0) / Math.max(1, r.length);
        return `min ${r[0]?.toFixed(4)} mean ${mean.toFixed(4)} max ${r[r.length - 1]?.toFixed(4)}`;
    };
    console.log(`${tag}: ${character.meshes.length} skinned primitives, ${n} vertices, ${animations.length} clips, ` +
        `${frames} frames, ${meshChecks} per-mesh clip checks; max box difference ${worstBox.toExponential(2)} (eps ${eps.toExponential(2)}); ` +
        `rigscope radius / three.js computeBoundingSphere (Sphere.union over primitives): ${summary(ratios)}; ` +
        `/ one grow-by-point pass over all vertices: ${summary(growRatios)}`);
}

function timing(cli, file, clipName, frames) {
    const gltf0 = readGlb(file);
    const animations = gltf0.json.animations ?? [];
    const a = clipName === undefined ? 0 : animations.findIndex((x) => x.name === clipName);
    if (a < 0 || a >= animations.length) {
        console.error(`crosscheck: ${file} has no clip '${clipName}'`);
        process.exit(2);
    }
    const clip = clipArgument(animations, a);
    const cliArgs = ['bounds', file, '--clip', clip, '--samples', String(frames), '--json'];
    const cliMs = [];
    const cliCpu = [];
    for (let r = 0; r < 5; ++r) {
        const result = runCli(cli, cliArgs);
        if (result.status !== 0) throw new Error(`rigscope-cli ${cliArgs.join(' ')} exited ${result.status}: ${result.stderr}`);
        cliMs.push(result.ms);
        cliCpu.push(result.cpuMs);
    }
    const cpu0 = process.cpuUsage();
    const t0 = process.hrtime.bigint();
    const gltf = readGlb(file);
    const character = new ThreeCharacter(gltf);
    const pose = character.clipSampler(a);
    const duration = clipDuration(gltf, a);
    let checksum = 0;
    for (let i = 0; i < frames; ++i) {
        pose(frames > 1 ? (duration * i) / (frames - 1) : 0);
        const { box, sphere } = character.computeBounds();
        checksum += box.max.x + sphere.radius;
    }
    const threeMs = Number(process.hrtime.bigint() - t0) / 1e6;
    const cpu = process.cpuUsage(cpu0);
    const threeCpu = (cpu.user + cpu.system) / 1000;
    const best = Math.min(...cliMs);
    const bestCpu = Math.min(...cliCpu);
    console.log(`${basename(file)} clip '${clip}', ${character.vertexCount} vertices, ${frames} frames (checksum ${checksum.toFixed(3)})`);
    console.log(`  three.js: wall ${threeMs.toFixed(0)} ms, CPU ${threeCpu.toFixed(0)} ms ` +
        `(read + build + per frame pose, computeBoundingBox, computeBoundingSphere)`);
    console.log(`  rigscope-cli ${cliArgs.join(' ')} (stdout to a pipe), 5 runs: wall best ${best.toFixed(1)} ms ` +
        `[${cliMs.map((m) => m.toFixed(0)).join(', ')}], CPU best ${bestCpu.toFixed(0)} ms [${cliCpu.join(', ')}]`);
    console.log(`  rigscope-cli is ${(threeMs / best).toFixed(1)}x faster in wall time, ${(threeCpu / bestCpu).toFixed(1)}x in CPU time`);
}

function main() {
    const args = parseArgs(process.argv.slice(2));
    const cli = requireCli(args);
    if (args.timing) {
        timing(cli, args.timing, args.clip, Number(args.frames ?? 600));
        return;
    }
    const samples = Number(args.samples ?? 24);
    const checker = new Checker('crosscheck bounds');
    if (args.sample) {
        checkFile(cli, args.sample, samples, checker);
    } else if (args.synthetic) {
        withTempDir((dir) => {
            const file = join(dir, 'synthetic_skin.glb');
            writeFileSync(file, syntheticSkinGlb());
            checkFile(cli, file, samples, checker);
        });
    } else {
        const files = assetFiles(args, ASSETS);
        if (files.length === 0) skip('real characters not found (set RIGSCOPE_TEST_ASSETS or pass --assets DIR)');
        for (const f of files) checkFile(cli, f, samples, checker);
    }
    checker.finish();
}

main();
