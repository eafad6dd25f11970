// Cross-check of `rigscope-cli optimize --mode meep` against three.js's KeyframeTrack.optimize().
//
//   node optimize_meep.mjs --cli PATH (--sample FILE | --synthetic | --assets DIR)
//
// For every channel of every clip, in file order: the kept key count (keysAfter) and the removed counts in
// the CLI's JSON must be three.js's optimized track's, with no exemption; the file the CLI writes with -o
// must store fileKeysAfter keys, bit for bit three.js's kept times and values, or the input's own where
// three.js's would cost more bytes than sharing a time array. CUBICSPLINE channels follow the issue's rule
// (smooth: no value test); how three.js's GLTFLoader would differ is printed for information. With
// --sample, the tracks are also checked to be exactly those GLTFLoader itself makes (loader_parity.mjs).
// Exit 0 all equal, 1 a mismatch, 2 bad usage, 77 (skip) when the real characters are absent.

import { existsSync, writeFileSync } from 'node:fs';
import { basename, join } from 'node:path';

import { assetFiles, Checker, parseArgs, requireCli, runCli, runCliJson, skip, withTempDir } from './common.mjs';
import { readGlb } from './glb.mjs';
import { checkLoaderParity } from './loader_parity.mjs';
import { NORMALIZED_EDGE_CASES, SAME_TIME_CASES, TRICKY_CASES, trickyGlb } from './synthetic_files.mjs';
import { channelTrack } from './three_tracks.mjs';

const ASSETS = ['Soldier.glb', 'Xbot.glb', 'RobotExpressive.glb', 'Fox.glb'];

function sameBits(a, b) {
    if (a.length !== b.length) return false;
    const ua = new Uint32Array(Float32Array.from(a).buffer);
    const ub = new Uint32Array(Float32Array.from(b).buffer);
    for (let i = 0; i < ua.length; ++i) if (ua[i] !== ub[i]) return false;
    return true;
}

// Keys the issue's time rule removes (counted on the input; three.js does not report the split).
function sameTimeRemovals(times) {
    let n = 0;
    for (let i = 1; i < times.length - 1; ++i) if (times[i] === times[i + 1] || (i === 1 && times[i] === times[0])) ++n;
    return n;
}

function compareFile(cli, file, dir, checker, labels = []) {
    const out = join(dir, `${basename(file, '.glb')}.meep.glb`);
    const { json } = runCliJson(cli, ['optimize', file, '--mode', 'meep', '-o', out, '--json']);
    const gltf = readGlb(file);
    const animations = gltf.json.animations ?? [];
    const tag = basename(file);
    if (!checker.check(json.mode === 'meep', `${tag}: JSON mode is '${json.mode}'`)) return;
    if (!checker.check(json.clips.length === animations.length,
        `${tag}: ${json.clips.length} clips in the JSON, ${animations.length} animations in the file`)) return;
    const exported = existsSync(out) ? readGlb(out) : null;
    checker.check(exported !== null, `${tag}: -o ${out} was not written`);

    let tracks = 0;
    let keysBefore = 0;
    let keysThree = 0;
    let loaderDiffers = 0;
    let keptInFile = 0; // tracks whose file keeps the input's keys
    animations.forEach((anim, a) => {
        const clip = json.clips[a];
        const clipTag = `${tag} clip ${a} '${anim.name ?? ''}'`;
        checker.check((clip.name ?? '') === (anim.name ?? '') || !anim.name, `${clipTag}: JSON names it '${clip.name}'`);
        const channels = anim.channels.filter((c) => c.target.node !== undefined);
        if (!checker.check(clip.tracks.length === channels.length,
            `${clipTag}: ${clip.tracks.length} tracks in the JSON, ${channels.length} channels`)) return;
        const outAnim = exported?.json.animations?.[a];
        checker.check(!exported || (outAnim && outAnim.channels.length === channels.length),
            `${clipTag}: exported animation has ${outAnim?.channels.length} channels, expected ${channels.length}`);
        channels.forEach((channel, k) => {
            const t = clip.tracks[k];
            const label = labels[k] ? ` (${labels[k]})` : '';
            const where = `${clipTag} channel ${k}${label} node ${channel.target.node} ${channel.target.path}`;
            // Normalized integer outputs are decoded by the glTF rule (clamped at -1): three.js's loader
            // does not clamp, which only matters for the minimum integer and is reported below as info.
            const { track, interpolation } = channelTrack(gltf, anim, channel, 'issue', 'spec');
            const before = track.times.length;
            const expectSameTime = sameTimeRemovals(track.times);
            track.optimize();
            ++tracks;
            keysBefore += before;
            keysThree += track.times.length;
            checker.check(t.path === channel.target.path, `${where}: JSON path '${t.path}'`);
            checker.check(t.interpolation === interpolation, `${where}: JSON interpolation '${t.interpolation}'`);
            checker.check(t.keysBefore === before, `${where}: keysBefore ${t.keysBefore}, file has ${before}`);
            // The statistics are three.js's, track for track, with no exemption.
            checker.check(t.keysAfter === track.times.length,
                `${where}: rigscope keysAfter ${t.keysAfter}, three.js KeyframeTrack.optimize keeps ${track.times.length}`);
            checker.check(t.removedSameTime === expectSameTime && t.removedByTolerance === 0 &&
                t.removedSameTime + t.removedConstant === t.keysBefore - t.keysAfter,
                `${where}: removed counts sameTime=${t.removedSameTime} constant=${t.removedConstant} ` +
                `tolerance=${t.removedByTolerance} do not add up (expected sameTime ${expectSameTime})`);
            // The written file stores fileKeysAfter keys: three.js's, or, where those would cost more bytes
            // than sharing the file's time array, exactly the input's.
            const source = channelTrack(gltf, anim, channel, 'issue', 'spec').track;
            const expected = t.fileKeysAfter === track.times.length ? track : source;
            checker.check(t.fileKeysAfter === track.times.length || t.fileKeysAfter === before,
                `${where}: rigscope's file stores ${t.fileKeysAfter} keys, neither three.js's ${track.times.length} ` +
                `nor the input's ${before}`);
            if (t.fileKeysAfter !== t.keysAfter) ++keptInFile;
            const unclamped = channelTrack(gltf, anim, channel, 'issue', 'three').track.optimize();
            if (unclamped.times.length !== track.times.length) {
                ++loaderDiffers;
                console.log(`info: ${where}: with GLTFLoader's unclamped decoding of normalized integers three.js ` +
                    `would keep ${unclamped.times.length}; with the glTF rule ${track.times.length}`);
            }
            if (interpolation === 'CUBICSPLINE') {
                const loader = channelTrack(gltf, anim, channel, 'gltfloader').track.optimize();
                if (loader.times.length !== track.times.length) {
                    ++loaderDiffers;
                    console.log(`info: ${where}: three.js GLTFLoader's cubic track would keep ${loader.times.length} ` +
                        `(value test on whole records); the issue's smooth rule keeps ${track.times.length}`);
                }
            }
            const outChannel = outAnim?.channels[k];
            if (!outChannel) return;
            checker.check(outChannel.target.node === channel.target.node && outChannel.target.path === channel.target.path,
                `${where}: exported channel targets node ${outChannel.target.node} ${outChannel.target.path}`);
            const exportedTrack = channelTrack(exported, outAnim, outChannel, 'issue', 'spec').track;
            checker.check(exportedTrack.times.length === t.fileKeysAfter,
                `${where}: the file stores ${exportedTrack.times.length} keys, JSON fileKeysAfter ${t.fileKeysAfter}`);
            checker.check(sameBits(exportedTrack.times, expected.times),
                `${where}: exported key times [${Array.from(exportedTrack.times).slice(0, 12)}] differ from the expected ` +
                `[${Array.from(expected.times).slice(0, 12)}]`);
            checker.check(sameBits(exportedTrack.values, expected.values),
                `${where}: exported key values differ from the expected kept values ` +
                `([${Array.from(exportedTrack.values).slice(0, 8)}] vs [${Array.from(expected.values).slice(0, 8)}])`);
        });
    });
    checker.check(json.totals.keysAfter === keysThree, `${tag}: totals keysAfter ${json.totals.keysAfter}, three.js ${keysThree}`);
    console.log(`${tag}: ${tracks} tracks compared, keys ${keysBefore} -> three.js ${keysThree}, ` +
        `rigscope ${json.totals.keysAfter} (file ${json.totals.fileKeysAfter}, ${keptInFile} tracks keep the input's keys)` +
        `${loaderDiffers ? `, ${loaderDiffers} tracks differ under GLTFLoader's conventions (info)` : ''}`);
}

async function main() {
    const args = parseArgs(process.argv.slice(2));
    const cli = requireCli(args);
    const checker = new Checker('crosscheck optimize meep');
    if (args.sample) await checkLoaderParity(args.sample, checker);
    withTempDir((dir) => {
        if (args.sample) {
            compareFile(cli, args.sample, dir, checker);
        } else if (args.synthetic) {
            const tricky = join(dir, 'tricky.glb');
            writeFileSync(tricky, trickyGlb(TRICKY_CASES));
            compareFile(cli, tricky, dir, checker, TRICKY_CASES.map((c) => c.name));

            // Not comparable through the CLI: glTF forbids equal key times, so the importer must refuse
            // (exit 3, one line naming the file). three.js's rule for them is covered by core tests.
            const sameTime = join(dir, 'same_time.glb');
            writeFileSync(sameTime, trickyGlb(SAME_TIME_CASES));
            const r = runCli(cli, ['optimize', sameTime, '--mode', 'meep', '--json']);
            const lines = r.stderr.trim().split('\n');
            checker.check(r.status === 3 && lines.length === 1 && lines[0].includes('same_time.glb'),
                `same-time keys: expected exit 3 with one stderr line naming the file, got ${r.status}: ${r.stderr.trim()}`);
            console.log(`same-time file refused as glTF requires (exit ${r.status}): ${lines[0]}`);

            const edge = join(dir, 'normalized_edge.glb');
            writeFileSync(edge, trickyGlb(NORMALIZED_EDGE_CASES));
            compareFile(cli, edge, dir, checker, NORMALIZED_EDGE_CASES.map((c) => c.name));
        } else {
            const files = assetFiles(args, ASSETS);
            if (files.length === 0) skip('real characters not found (set RIGSCOPE_TEST_ASSETS or pass --assets DIR)');
            for (const f of files) compareFile(cli, f, dir, checker);
        }
    });
    checker.finish();
}

await main();
