// Checks that the cross-checks' own glTF reader hands three.js the same animation tracks as three.js's
// GLTFLoader does (times, values, and what optimize() keeps), on a file GLTFLoader can parse in node:
// no textures (its image decoding needs a browser) and no morph targets (it splits weights channels
// per primitive, so tracks no longer line up with channels).

import { readFileSync } from 'node:fs';
import { basename } from 'node:path';

import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

import { readGlb } from './glb.mjs';
import { channelTrack } from './three_tracks.mjs';

function sameArray(a, b) {
    return a.length === b.length && a.every((x, i) => Object.is(x, b[i]));
}

export async function checkLoaderParity(file, checker) {
    const tag = basename(file);
    const json = readGlb(file).json;
    if ((json.images ?? []).length > 0 || (json.meshes ?? []).some((m) => m.primitives.some((p) => p.targets))) {
        console.log(`${tag}: has images or morph targets, GLTFLoader parity not checked`);
        return;
    }
    const bytes = readFileSync(file);
    const data = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
    const loaded = await new Promise((resolve, reject) => new GLTFLoader().parse(data, '', resolve, reject));
    const gltf = readGlb(file);
    let compared = 0;
    loaded.animations.forEach((clip, a) => {
        const anim = gltf.json.animations[a];
        if (!checker.check(clip.tracks.length === anim.channels.length,
            `${tag} clip ${a}: GLTFLoader made ${clip.tracks.length} tracks for ${anim.channels.length} channels`)) return;
        clip.tracks.forEach((loaderTrack, k) => {
            const own = channelTrack(gltf, anim, anim.channels[k], 'gltfloader', 'three').track;
            const where = `${tag} clip ${a} channel ${k}`;
            checker.check(sameArray(loaderTrack.times, own.times) && sameArray(loaderTrack.values, own.values),
                `${where}: GLTFLoader's times/values differ from the cross-check reader's`);
            checker.check(loaderTrack.clone().optimize().times.length === own.clone().optimize().times.length,
                `${where}: optimize() keeps a different count on GLTFLoader's track`);
            ++compared;
        });
    });
    console.log(`${tag}: ${compared} GLTFLoader tracks equal to the cross-check reader's`);
}
