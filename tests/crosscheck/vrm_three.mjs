// rigscope-cli map --write-vrm against @pixiv/three-vrm (pinned in package-lock.json): every written .vrm, VRM 1.0
// and 0.x, loads through three.js's GLTFLoader with the VRMLoaderPlugin, and every bone RigScope mapped is the
// humanoid bone three-vrm puts on the node RigScope chose.
//   node run.mjs vrm_three.mjs --cli PATH (--assets DIR | --sample FILE)

import { readFileSync, existsSync } from 'node:fs';
import { join } from 'node:path';

import { assetFiles, parseArgs, requireCli, runCliJson, skip, withTempDir } from './common.mjs';

const args = parseArgs(process.argv.slice(2));
const cli = requireCli(args);
const files = args.sample ? [args.sample].filter((f) => existsSync(f)) : assetFiles(args, ['Xbot.glb', 'Soldier.glb']);
if (files.length === 0) skip('no character to export (pass --assets DIR or --sample FILE)');
if (!existsSync(new URL('./node_modules/@pixiv/three-vrm/package.json', import.meta.url)))
    skip("@pixiv/three-vrm is not installed: run 'npm ci' in tests/crosscheck");

// GLTFLoader only needs these browser names to parse a binary glTF without decoding images.
globalThis.self ??= globalThis;
const { GLTFLoader } = await import('three/examples/jsm/loaders/GLTFLoader.js');
const { VRMLoaderPlugin } = await import('@pixiv/three-vrm');

// RigScope's seed types by their VRM 1.0 names, from the VRM 1.0 humanoid specification; fingers and the other
// second-tier bones follow VRM's camelCase of the same words ("index-intermediate-left" -> "leftIndexIntermediate").
const SEED = {
    hips: 'hips', spine: 'spine', chest: 'chest', neck: 'neck', head: 'head', shoulder: 'Shoulder',
    'upper-arm': 'UpperArm', forearm: 'LowerArm', hand: 'Hand', thigh: 'UpperLeg', shin: 'LowerLeg', foot: 'Foot',
    toe: 'Toes', 'upper-chest': 'upperChest', jaw: 'jaw', eye: 'Eye',
};
function vrmName(type) {
    const side = type.endsWith('-left') ? 'left' : type.endsWith('-right') ? 'right' : '';
    const base = side ? type.slice(0, -side.length - 1) : type;
    if (SEED[base] !== undefined) return side ? side + SEED[base] : SEED[base];
    const words = base.split('-').map((w) => w[0].toUpperCase() + w.slice(1));
    return side + words.join('');
}

function loadVrm(path) {
    const bytes = readFileSync(path);
    const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
    const loader = new GLTFLoader();
    loader.register((parser) => new VRMLoaderPlugin(parser));
    return new Promise((resolve, reject) => loader.parse(buffer, '', resolve, reject));
}

let failures = 0;
let checked = 0;
const originalError = console.error;
console.error = () => {}; // GLTFLoader reports each texture it cannot decode without a DOM; textures are not checked
const originalWarn = console.warn;
console.warn = () => {};
for (const file of files) {
    for (const version of ['1', '0']) {
        // withTempDir removes the folder when the callback returns its promise: the file is read before the first await.
        await withTempDir(async (dir) => {
            const out = join(dir, `model${version}.vrm`);
            const { json } = runCliJson(cli, ['map', file, '--write-vrm', out, '--vrm-version', version, '--json']);
            const gltf = await loadVrm(out);
            const vrm = gltf.userData.vrm;
            const label = `${file} (VRM ${version === '1' ? '1.0' : '0.x'})`;
            if (!vrm || !vrm.humanoid) {
                originalError(`FAIL ${label}: three-vrm found no VRM humanoid`);
                ++failures;
                return;
            }
            const nodeOf = (object) => gltf.parser.associations.get(object)?.nodes;
            for (const bone of json.bones) {
                if (bone.type === null) continue;
                const object = vrm.humanoid.getRawBoneNode(vrmName(bone.type));
                const node = object ? nodeOf(object) : undefined;
                ++checked;
                if (node !== bone.node) {
                    originalError(`FAIL ${label}: ${bone.type} is node ${bone.node} in RigScope, ${node} in three-vrm`);
                    ++failures;
                }
            }
        });
    }
}
console.error = originalError;
console.warn = originalWarn;
console.log(`vrm_three: ${checked} bones checked over ${files.length} files and 2 VRM versions`);
console.log(`${checked - failures} passed, ${failures} failed`);
process.exit(failures === 0 ? 0 : 1);
