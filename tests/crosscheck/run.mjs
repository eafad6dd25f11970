// Runs one cross-check script when three.js is installed (npm ci in this folder), else reports a skip.
//   node run.mjs SCRIPT.mjs ARGS...
// Exit 77 (CTest SKIP_RETURN_CODE) when node_modules/three is missing, 1 then under CI=true; otherwise the
// script's exit code.

import { existsSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

import { skip } from './common.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const [script, ...rest] = process.argv.slice(2);
if (!script) {
    console.error('usage: node run.mjs SCRIPT.mjs ARGS...');
    process.exit(2);
}
if (!existsSync(join(here, 'node_modules', 'three', 'package.json')))
    skip(`three.js is not installed: run 'npm ci' in tests/crosscheck to enable the three.js cross-checks`);
process.argv = [process.argv[0], join(here, script), ...rest];
await import(pathToFileURL(join(here, script)).href);
