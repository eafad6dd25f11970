import { readFileSync } from 'node:fs';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { readGlb } from './glb.mjs';
import { channelTrack } from './three_tracks.mjs';
const file = process.argv[2];
const buf = readFileSync(file);
const ab = buf.buffer.slice(buf.byteOffset, buf.byteOffset + buf.byteLength);
const origWarn = console.warn; console.warn = () => {}; const origErr = console.error; console.error = () => {};
new GLTFLoader().parse(ab, '', (gltf) => {
  console.warn = origWarn; console.error = origErr;
  const g = readGlb(file); let tracks = 0, diff = 0;
  gltf.animations.forEach((clip, a) => {
    const anim = g.json.animations[a];
    const mine = anim.channels.map((ch) => channelTrack(g, anim, ch, 'gltfloader', 'three').track);
    if (clip.tracks.length !== mine.length) { console.log('clip', a, 'track count', clip.tracks.length, mine.length); diff++; return; }
    clip.tracks.forEach((t, k) => { tracks++; const m = mine[k];
      const same = t.times.length === m.times.length && t.times.every((x, i) => x === m.times[i]) && t.values.length === m.values.length && t.values.every((x, i) => Object.is(x, m.values[i]));
      const o1 = t.clone().optimize().times.length, o2 = m.clone().optimize().times.length;
      if (!same || o1 !== o2) { diff++; console.log('clip', a, 'track', k, t.name, same, o1, o2); } });
  });
  console.log(file, 'GLTFLoader tracks', tracks, 'differences from own reader', diff);
}, (e) => { console.warn = origWarn; console.log('GLTFLoader error', e.message); });
