// Shared helpers for the cross-check scripts: arguments, running rigscope-cli, reporting, skipping.

import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

// CTest maps this exit code to "Skipped" (SKIP_RETURN_CODE in CMakeLists.txt); never used under CI=true.
export const SKIP = 77;

// --name value pairs; a bare --name is true.
export function parseArgs(argv) {
    const out = {};
    for (let i = 0; i < argv.length; ++i) {
        const a = argv[i];
        if (!a.startsWith('--')) throw new Error(`unexpected argument '${a}'`);
        const key = a.slice(2);
        if (i + 1 < argv.length && !argv[i + 1].startsWith('--')) out[key] = argv[++i];
        else out[key] = true;
    }
    return out;
}

// In CI (CI=true) nothing may pass unchecked: a cross-check that cannot run is a failure there.
export function skip(message) {
    if (process.env.CI === 'true') {
        console.error(`FAIL: ${message} (CI=true: a cross-check that cannot run fails)`);
        process.exit(1);
    }
    console.log(`SKIP: ${message}`);
    process.exit(SKIP);
}

export function requireCli(args) {
    if (!args.cli || !existsSync(args.cli)) {
        console.error(`crosscheck: rigscope-cli not found at '${args.cli}' (pass --cli PATH)`);
        process.exit(2);
    }
    return args.cli;
}

// The real characters: env RIGSCOPE_TEST_ASSETS, else --assets DIR. Returns the existing files or [].
export function assetFiles(args, names) {
    const dir = process.env.RIGSCOPE_TEST_ASSETS || args.assets;
    if (typeof dir !== 'string' || dir === '') return []; // a bare --assets: CMake passed an empty path
    return names.map((n) => join(dir, n)).filter((p) => existsSync(p));
}

// CPU time (user + system, ms) of this process's finished children, from /proc (Linux); NaN elsewhere.
export function childrenCpuMs() {
    try {
        const stat = readFileSync('/proc/self/stat', 'utf8');
        const fields = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
        // fields[0] is field 3 (state); cutime and cstime are fields 16 and 17, in clock ticks (100 Hz).
        return (Number(fields[13]) + Number(fields[14])) * 10;
    } catch {
        return NaN;
    }
}

// Runs rigscope-cli; returns { status, stdout, stderr, ms, cpuMs } (wall and CPU time in milliseconds).
export function runCli(cli, args) {
    const cpu0 = childrenCpuMs();
    const t0 = process.hrtime.bigint();
    const r = spawnSync(cli, args, { encoding: 'utf8', maxBuffer: 1 << 30, env: { ...process.env, QT_QPA_PLATFORM: 'offscreen' } });
    const ms = Number(process.hrtime.bigint() - t0) / 1e6;
    if (r.error) throw r.error;
    return { status: r.status, stdout: r.stdout, stderr: r.stderr, ms, cpuMs: childrenCpuMs() - cpu0 };
}

export function runCliJson(cli, args) {
    const r = runCli(cli, args);
    if (r.status !== 0) throw new Error(`rigscope-cli ${args.join(' ')} exited ${r.status}: ${r.stderr.trim()}`);
    try {
        return { json: JSON.parse(r.stdout), ms: r.ms };
    } catch (e) {
        throw new Error(`rigscope-cli ${args.join(' ')}: output is not JSON (${e.message})`);
    }
}

export function withTempDir(fn) {
    const dir = mkdtempSync(join(tmpdir(), 'rigscope-crosscheck-'));
    try {
        return fn(dir);
    } finally {
        rmSync(dir, { recursive: true, force: true });
    }
}

// Collects failures; `finish` prints the summary line CTest shows and sets the exit code.
export class Checker {
    constructor(name) {
        this.name = name;
        this.passed = 0;
        this.failures = [];
    }

    check(condition, message) {
        if (condition) ++this.passed;
        else {
            this.failures.push(message);
            if (this.failures.length <= 50) console.log(`FAIL: ${message}`);
        }
        return condition;
    }

    finish() {
        if (this.failures.length > 50) console.log(`... and ${this.failures.length - 50} more failures`);
        console.log(`${this.name}: ${this.passed} passed, ${this.failures.length} failed`);
        process.exit(this.failures.length === 0 ? 0 : 1);
    }
}
