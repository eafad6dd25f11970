#!/usr/bin/env node
// Usage: node validate.mjs FILE.glb|FILE.gltf
// Prints the validator's issue counts as one JSON line {"errors":N,"warnings":N,"messages":[...]} and
// exits 0 when the file has no errors, 1 when it has, 2 when it could not be read.
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import validator from 'gltf-validator';

const file = process.argv[2];
if (!file) {
  console.error('usage: validate.mjs FILE');
  process.exit(2);
}
try {
  const bytes = new Uint8Array(await readFile(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 100,
    externalResourceFunction: (uri) =>
      readFile(path.resolve(path.dirname(file), decodeURIComponent(uri))).then((b) => new Uint8Array(b)),
  });
  const messages = report.issues.messages
    .filter((m) => m.severity === 0)
    .map((m) => `${m.code} ${m.pointer ?? ''} ${m.message}`);
  console.log(JSON.stringify({ errors: report.issues.numErrors, warnings: report.issues.numWarnings, messages }));
  process.exit(report.issues.numErrors === 0 ? 0 : 1);
} catch (e) {
  console.error(`validate.mjs: ${file}: ${e.message ?? e}`);
  process.exit(2);
}
