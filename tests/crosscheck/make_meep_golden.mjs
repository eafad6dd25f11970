// Golden cases for RigScope's core meep pass (test_crosscheck_meep_golden.cpp), made by three.js's
// KeyframeTrack.optimize() on pseudo-random tracks that a glTF file cannot hold: same-time keys (the
// i == 1 rule, runs of equal times, equal times at the end), constant runs, duplicates, strides 1-12,
// smooth and not.
//
//   node make_meep_golden.mjs --write   rewrites meep_three_golden.json
//   node make_meep_golden.mjs --check   exits 1 when the committed file is not what this three.js gives

import { readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { InterpolateLinear, InterpolateSmooth, VectorKeyframeTrack } from 'three';

import { parseArgs } from './common.mjs';

const GOLDEN = join(dirname(fileURLToPath(import.meta.url)), 'meep_three_golden.json');

// mulberry32: a small deterministic generator, so the cases never change with the environment.
function random(seed) {
    let a = seed >>> 0;
    return () => {
        a = (a + 0x6d2b79f5) >>> 0;
        let t = a;
        t = Math.imul(t ^ (t >>> 15), t | 1);
        t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
        return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
    };
}

function makeCases() {
    const rnd = random(20261213);
    const pick = (list) => list[Math.floor(rnd() * list.length)];
    const cases = [];
    for (let c = 0; c < 250; ++c) {
        const count = 1 + Math.floor(rnd() * 14);
        const stride = pick([1, 1, 2, 3, 3, 4, 4, 9, 12]);
        const smooth = stride >= 9 ? rnd() < 0.8 : rnd() < 0.15;
        const times = [];
        const values = [];
        let t = 0;
        for (let k = 0; k < count; ++k) {
            if (k > 0 && rnd() >= 0.3) t += pick([0.5, 1, 1.5]);
            times.push(t);
            const copy = k > 0 && rnd() < 0.55;
            for (let j = 0; j < stride; ++j) {
                const previous = values[(k - 1) * stride + j];
                values.push(copy ? (rnd() < 0.1 ? previous + 1 : previous) : pick([-1, 0, 0.5, 1, 2]));
            }
        }
        const track = new VectorKeyframeTrack('n.position', times, values, smooth ? InterpolateSmooth : InterpolateLinear);
        track.optimize();
        cases.push({ times, values, stride, smooth, keptTimes: Array.from(track.times), keptValues: Array.from(track.values) });
    }
    return cases;
}

const args = parseArgs(process.argv.slice(2));
const text = `${JSON.stringify({ generator: 'three.js KeyframeTrack.optimize (make_meep_golden.mjs)', cases: makeCases() })}\n`;
if (args.write) {
    writeFileSync(GOLDEN, text);
    console.log(`wrote ${GOLDEN}`);
} else {
    const same = readFileSync(GOLDEN, 'utf8') === text;
    console.log(same ? 'meep golden: 1 passed, 0 failed' : 'meep golden: 0 passed, 1 failed (run with --write and review the diff)');
    process.exit(same ? 0 : 1);
}
