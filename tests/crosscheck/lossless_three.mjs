// Cross-check of `rigscope-cli optimize --mode lossless -o OUT`: three.js samples every channel of the
// input and of the written file at every input key time, every segment midpoint and a few hundred
// pseudo-random times, and the two must agree.
//
//   node lossless_three.mjs --cli PATH (--sample FILE | --synthetic | --assets DIR)
//
// "Agree" is within 2e-6 of max(1, |value|), not bit for bit: three.js's linear blend a*w0 + a*w1 of a
// constant segment is itself off by an ulp for some weights, and how far depends on the segment, so the
// merged segment of a removed constant key may round differently. A key removed that did change the
// curve changes it by far more than that. Exit 0 equal, 1 a difference, 2 bad usage, 77 skip.

import { writeFileSync } from 'node:fs';
import { basename, join } from 'node:path';

import { assetFiles, Checker, parseArgs, requireCli, runCliJson, skip, withTempDir } from './common.mjs';
import { readGlb } from './glb.mjs';
import { TRICKY_CASES, trickyGlb } from './synthetic_files.mjs';
import { channelSampler, probeTimes } from './curve_error.mjs';

const ASSETS = ['Soldier.glb', 'Xbot.glb', 'RobotExpressive.glb', 'Fox.glb'];
const TOLERANCE = 2e-6;

function compareFile(cli, file, dir, checker) {
    const tag = basename(file);
    const out = join(dir, `${basename(file, '.glb')}.lossless.glb`);
    const { json } = runCliJson(cli, ['optimize', file, '--mode', 'lossless', '-o', out, '--json']);
    const before = readGlb(file);
    const after = readGlb(out);
    let tracks = 0;
    let samples = 0;
    let worst = 0;
    (before.json.animations ?? []).forEach((anim, a) => {
        const outAnim = after.json.animations?.[a];
        if (!checker.check(outAnim && outAnim.channels.length === anim.channels.length, `${tag} clip ${a}: channel count changed`)) return;
        anim.channels.forEach((channel, k) => {
            const where = `${tag} clip ${a} channel ${k} node ${channel.target.node} ${channel.target.path}`;
            const original = channelSampler(before, anim, channel);
            const reduced = channelSampler(after, outAnim, outAnim.channels[k]);
            checker.check(reduced.times.length === json.clips[a].tracks[k].fileKeysAfter,
                `${where}: file has ${reduced.times.length} keys, JSON fileKeysAfter ${json.clips[a].tracks[k].fileKeysAfter}`);
            const t = original.times;
            const times = probeTimes(t, 200, 12345 + k);
            let bad = 0;
            for (const time of times) {
                const x = Array.from(original.interpolant.evaluate(time));
                const y = reduced.interpolant.evaluate(time);
                for (let c = 0; c < x.length; ++c) {
                    const d = Math.abs(x[c] - y[c]);
                    worst = Math.max(worst, d / Math.max(1, Math.abs(x[c])));
                    if (d > TOLERANCE * Math.max(1, Math.abs(x[c]))) ++bad;
                }
            }
            samples += times.length;
            ++tracks;
            checker.check(bad === 0, `${where}: ${bad} sampled components differ after lossless reduction ` +
                `(${t.length} -> ${reduced.times.length} keys)`);
        });
    });
    console.log(`${tag}: ${tracks} tracks, keys ${json.totals.keysBefore} -> ${json.totals.keysAfter}, ` +
        `${samples} times sampled by three.js, largest relative difference ${worst.toExponential(2)}`);
}

function main() {
    const args = parseArgs(process.argv.slice(2));
    const cli = requireCli(args);
    const checker = new Checker('crosscheck optimize lossless');
    withTempDir((dir) => {
        if (args.sample) {
            compareFile(cli, args.sample, dir, checker);
        } else if (args.synthetic) {
            const tricky = join(dir, 'tricky.glb');
            writeFileSync(tricky, trickyGlb(TRICKY_CASES));
            compareFile(cli, tricky, dir, checker);
        } else {
            const files = assetFiles(args, ASSETS);
            if (files.length === 0) skip('real characters not found (set RIGSCOPE_TEST_ASSETS or pass --assets DIR)');
            for (const f of files) compareFile(cli, f, dir, checker);
        }
    });
    checker.finish();
}

main();
