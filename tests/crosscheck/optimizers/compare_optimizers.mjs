// rigscope-cli's lossy reduction against gltf-transform's resample() + dedup(), and with --quantize against
// gltfpack, at equal measured error: each tool's output is sampled against the input by the same
// three.js-based sampler (curve_error.mjs); rigscope is then run with its tolerances set to the errors
// the other tool really introduced, measured again, and the file sizes are compared.
//
//   node compare_optimizers.mjs --cli PATH (--assets DIR | --file F.glb) [--gltfpack] [--table]
//
// Checks: rigscope's file is no larger than gltf-transform's, with no larger measured error per path
// (translation, rotation, scale, weights), on every character; where gltf-transform's file no longer holds
// data that rigscope keeps (its writer omits node rotations and scales within 1e-5 of identity, and
// extensions it has no handler for, such as KHR_materials_specular), those JSON bytes are added to its size
// for the check (glb_byte_diff.mjs counts them) and reported in the table. gltfpack rows are reported, not checked
// (gltfpack also re-encodes meshes, so its file sizes are not comparable as they stand).
// Exit 0 all hold, 1 a check failed, 2 bad usage, 77 skip (no characters).

import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { createRequire } from 'node:module';
import { basename, join } from 'node:path';

import { NodeIO } from '@gltf-transform/core';
import { dedup, resample } from '@gltf-transform/functions';

import { assetFiles, Checker, parseArgs, requireCli, runCliJson, skip } from '../common.mjs';
import { curveErrors } from '../curve_error.mjs';
import { readGlb } from '../glb.mjs';
import { droppedJsonBytes, readChunks } from './glb_byte_diff.mjs';

const ASSETS = ['Soldier.glb', 'Xbot.glb', 'RobotExpressive.glb', 'Fox.glb'];
const PATHS = ['translation', 'rotation', 'scale', 'weights'];
// Float32 keys sampled by two implementations differ by rounding alone; errors below this are equal.
const SLACK = 1e-6;

const size = (f) => statSync(f).size;
const fmt = (e) => PATHS.map((p) => `${p[0]}=${e[p].toExponential(2)}`).join(' ');

async function gltfTransform(input, output) {
    const io = new NodeIO();
    const document = await io.read(input);
    await document.transform(resample({ tolerance: 1e-4 }), dedup());
    await io.write(output, document);
}

function gltfpack(input, output) {
    const require = createRequire(import.meta.url);
    const cli = join(require.resolve('gltfpack/package.json'), '..', 'cli.js');
    const r = spawnSync(process.execPath, [cli, '-i', input, '-o', output], { encoding: 'utf8' });
    if (r.status !== 0) throw new Error(`gltfpack failed: ${r.stderr}`);
}

// rigscope at tolerances equal to the given measured errors (translation/scale/weights share one).
function rigscope(cli, input, output, errors, quantize) {
    const linear = Math.max(errors.translation, errors.scale, errors.weights, 1e-7);
    const degrees = Math.max(errors.rotation, 1e-7) * 180 / Math.PI;
    const args = ['optimize', input, '--mode', 'lossy', '--tolerance', String(linear), '--tolerance-rotation',
        String(degrees), '-o', output, '--json'];
    if (quantize) args.push('--quantize');
    return runCliJson(cli, args).json;
}

async function compareFile(cli, file, dir, checker, rows, withGltfpack) {
    const tag = basename(file, '.glb');
    const input = readGlb(file);
    const theirs = join(dir, `${tag}.gltf-transform.glb`);
    await gltfTransform(file, theirs);
    const theirErrors = curveErrors(input, readGlb(theirs));
    const ours = join(dir, `${tag}.rigscope.glb`);
    const json = rigscope(cli, file, ours, theirErrors, false);
    const ourErrors = curveErrors(input, readGlb(ours));
    const dropped = droppedJsonBytes(readChunks(ours), readChunks(theirs));
    rows.push({ file: tag, tool: 'gltf-transform resample(1e-4)+dedup()', bytes: size(theirs), errors: theirErrors,
        dropped: dropped.bytes ? `${dropped.bytes} (${dropped.what.join(', ')})` : '0' });
    rows.push({ file: tag, tool: 'rigscope lossy (same error)', bytes: size(ours), errors: ourErrors, dropped: '0' });
    checker.check(json.fileBytesAfter === size(ours), `${tag}: JSON fileBytesAfter ${json.fileBytesAfter}, file ${size(ours)}`);
    checker.check(size(ours) <= size(theirs) + dropped.bytes,
        `${tag}: rigscope ${size(ours)} bytes > gltf-transform ${size(theirs)} + ${dropped.bytes} bytes it dropped`);
    for (const p of PATHS)
        checker.check(ourErrors[p] <= theirErrors[p] + SLACK,
            `${tag}: rigscope ${p} error ${ourErrors[p]} > gltf-transform's ${theirErrors[p]}`);
    if (!withGltfpack) return;
    const packed = join(dir, `${tag}.gltfpack.glb`);
    gltfpack(file, packed);
    const packErrors = curveErrors(input, readGlb(packed));
    const quantized = join(dir, `${tag}.rigscope-q.glb`);
    rigscope(cli, file, quantized, packErrors, true);
    rows.push({ file: tag, tool: 'gltfpack (defaults)', bytes: size(packed), errors: packErrors });
    rows.push({ file: tag, tool: 'rigscope lossy --quantize (same error)', bytes: size(quantized),
        errors: curveErrors(input, readGlb(quantized)) });
}

async function main() {
    const args = parseArgs(process.argv.slice(2));
    const cli = requireCli(args);
    const files = args.file ? [args.file] : assetFiles(args, ASSETS);
    if (files.length === 0) skip('real characters not found (set RIGSCOPE_TEST_ASSETS or pass --assets DIR)');
    const checker = new Checker('compare optimizers');
    const rows = [];
    const tmp = mkdtempSync(join(tmpdir(), 'rigscope-compare-'));
    try {
        for (const f of files) await compareFile(cli, f, tmp, checker, rows, Boolean(args.gltfpack));
    } finally {
        rmSync(tmp, { recursive: true, force: true });
    }
    if (args.table) {
        console.log('| file | tool | bytes | max error (t, r rad, s, w) | JSON bytes of data dropped |');
        console.log('|---|---|---|---|---|');
        for (const r of rows) console.log(`| ${r.file} | ${r.tool} | ${r.bytes} | ${fmt(r.errors)} | ${r.dropped ?? ''} |`);
    } else {
        for (const r of rows)
            console.log(`${r.file}: ${r.tool}: ${r.bytes} bytes, ${fmt(r.errors)}${r.dropped ? `, dropped ${r.dropped}` : ''}`);
    }
    checker.finish();
}

main();
