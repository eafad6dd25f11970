// A glTF character as three.js objects, without a browser or WebGL: one Bone per node (named n<index> so
// track bindings are unambiguous), SkinnedMesh + Skeleton per skinned primitive, and the clips as
// three.js interpolants that pose the nodes.
//
// The glTF rule that a skinned mesh's own node transform does not apply is met by keeping every
// SkinnedMesh outside the node hierarchy at the identity and binding it with an identity bind matrix:
// three.js's applyBoneTransform then yields sum(w * jointWorld * inverseBind * p), the glTF world position.
// Morph targets are not applied (RigScope's bounds skin POSITION only). Skin weights are normalized per
// vertex as GLTFLoader does.

import {
    Bone,
    BufferAttribute,
    BufferGeometry,
    Interpolant,
    Matrix4,
    Object3D,
    Skeleton,
    SkinnedMesh,
    Sphere,
    Box3,
    Vector3,
} from 'three';

import { channelTrack } from './three_tracks.mjs';

// glTF CUBICSPLINE (Hermite with [in-tangent, value, out-tangent] records), written from the glTF 2.0
// specification's interpolation appendix; rotations are normalized afterwards.
export class GltfCubicSplineInterpolant extends Interpolant {
    constructor(times, values, valueSize, result, isQuaternion) {
        super(times, values, valueSize, result);
        this.isQuaternion = isQuaternion;
    }

    copySampleValue_(index) {
        const n = this.valueSize;
        const base = index * n * 3 + n;
        for (let i = 0; i < n; ++i) this.resultBuffer[i] = this.sampleValues[base + i];
        return this.resultBuffer;
    }

    interpolate_(i1, t0, t, t1) {
        const out = this.resultBuffer;
        const v = this.sampleValues;
        const n = this.valueSize;
        const dt = t1 - t0;
        const s = (t - t0) / dt;
        const s2 = s * s;
        const s3 = s2 * s;
        const h00 = 2 * s3 - 3 * s2 + 1;
        const h10 = s3 - 2 * s2 + s;
        const h01 = -2 * s3 + 3 * s2;
        const h11 = s3 - s2;
        const a = (i1 - 1) * n * 3;
        const b = i1 * n * 3;
        for (let i = 0; i < n; ++i) {
            const p0 = v[a + n + i];
            const m0 = v[a + 2 * n + i] * dt;
            const p1 = v[b + n + i];
            const m1 = v[b + i] * dt;
            out[i] = h00 * p0 + h10 * m0 + h01 * p1 + h11 * m1;
        }
        if (this.isQuaternion) {
            const len = Math.hypot(out[0], out[1], out[2], out[3]) || 1;
            for (let i = 0; i < 4; ++i) out[i] /= len;
        }
        return out;
    }
}

export class ThreeCharacter {
    constructor(gltf) {
        const json = gltf.json;
        this.gltf = gltf;
        this.root = new Object3D();
        this.nodes = (json.nodes ?? []).map((def, i) => {
            const bone = new Bone();
            bone.name = `n${i}`;
            if (def.matrix) new Matrix4().fromArray(def.matrix).decompose(bone.position, bone.quaternion, bone.scale);
            if (def.translation) bone.position.fromArray(def.translation);
            if (def.rotation) bone.quaternion.fromArray(def.rotation);
            if (def.scale) bone.scale.fromArray(def.scale);
            return bone;
        });
        const hasParent = new Array(this.nodes.length).fill(false);
        (json.nodes ?? []).forEach((def, i) => {
            for (const c of def.children ?? []) {
                this.nodes[i].add(this.nodes[c]);
                hasParent[c] = true;
            }
        });
        this.nodes.forEach((n, i) => { if (!hasParent[i]) this.root.add(n); });
        this.rest = this.nodes.map((n) => [n.position.clone(), n.quaternion.clone(), n.scale.clone()]);

        this.meshes = [];
        (json.nodes ?? []).forEach((def, i) => {
            if (def.mesh === undefined || def.skin === undefined) return;
            const skinDef = json.skins[def.skin];
            const ibm = skinDef.inverseBindMatrices !== undefined ? gltf.accessor(skinDef.inverseBindMatrices).array : null;
            const bones = skinDef.joints.map((j) => this.nodes[j]);
            const inverses = skinDef.joints.map((_, k) => (ibm ? new Matrix4().fromArray(ibm, k * 16) : new Matrix4()));
            const skeleton = new Skeleton(bones, inverses);
            json.meshes[def.mesh].primitives.forEach((prim, p) => {
                const geometry = new BufferGeometry();
                const pos = gltf.accessorFloats(prim.attributes.POSITION, 'spec');
                geometry.setAttribute('position', new BufferAttribute(pos.array, 3));
                const joints = gltf.accessor(prim.attributes.JOINTS_0);
                geometry.setAttribute('skinIndex', new BufferAttribute(Uint16Array.from(joints.array), 4));
                const weights = gltf.accessor(prim.attributes.WEIGHTS_0);
                // three.js BufferAttribute denormalizes u8/u16 itself when told the data is normalized.
                geometry.setAttribute('skinWeight', new BufferAttribute(weights.array, 4, weights.normalized));
                const mesh = new SkinnedMesh(geometry);
                mesh.name = `${json.meshes[def.mesh].name ?? `meshes[${def.mesh}]`}/${p}`;
                mesh.userData.node = i;
                mesh.bind(skeleton, new Matrix4());
                // As three.js's GLTFLoader does: weights that do not sum to 1 (RobotExpressive's hands) are
                // rescaled, the same repair RigScope's importer makes.
                mesh.normalizeSkinWeights();
                this.meshes.push(mesh);
            });
        });
        this.vertexCount = this.meshes.reduce((n, m) => n + m.geometry.getAttribute('position').count, 0);
        this.root.updateMatrixWorld(true);
    }

    // Every node back to the file's transform.
    restPose() {
        this.nodes.forEach((n, i) => {
            n.position.copy(this.rest[i][0]);
            n.quaternion.copy(this.rest[i][1]);
            n.scale.copy(this.rest[i][2]);
        });
        this.root.updateMatrixWorld(true);
    }

    // Interpolants for one clip's node transforms (weights channels are not posed). Starts from the rest
    // pose: nodes the clip does not animate keep the file's transform.
    clipSampler(animationIndex) {
        this.restPose();
        const anim = this.gltf.json.animations[animationIndex];
        const entries = [];
        for (const channel of anim.channels) {
            if (channel.target.node === undefined || channel.target.path === 'weights') continue;
            const { track, interpolation, path } = channelTrack(this.gltf, anim, channel, 'issue', 'spec');
            const size = path === 'rotation' ? 4 : 3;
            const result = new Float32Array(size);
            const interpolant = interpolation === 'CUBICSPLINE'
                ? new GltfCubicSplineInterpolant(track.times, track.values, size, result, path === 'rotation')
                : track.createInterpolant(result);
            const object = this.nodes[channel.target.node];
            const target = path === 'translation' ? object.position : path === 'rotation' ? object.quaternion : object.scale;
            entries.push({ interpolant, target });
        }
        return (time) => {
            for (const e of entries) e.target.fromArray(e.interpolant.evaluate(time));
            this.root.updateMatrixWorld(true);
        };
    }

    // three.js's own per-frame skinned bounds: SkinnedMesh.computeBoundingBox/computeBoundingSphere per
    // primitive, combined with Box3.union and Sphere.union.
    // Only the primitives of skinned node `node` when given.
    computeBounds(box = new Box3(), sphere = new Sphere(), node = undefined) {
        box.makeEmpty();
        sphere.makeEmpty();
        for (const mesh of this.meshes) {
            if (node !== undefined && mesh.userData.node !== node) continue;
            mesh.computeBoundingBox();
            mesh.computeBoundingSphere();
            box.union(mesh.boundingBox);
            if (sphere.isEmpty()) sphere.copy(mesh.boundingSphere);
            else sphere.union(mesh.boundingSphere);
        }
        return { box, sphere };
    }

    // The bind shape as a static mesh: every POSITION placed by its node's current world matrix (what an
    // engine that never skins its bounds uses), into out (3 * vertexCount numbers).
    bindShapeVertices(out) {
        let k = 0;
        const p = new Vector3();
        for (const mesh of this.meshes) {
            const position = mesh.geometry.getAttribute('position');
            const world = this.nodes[mesh.userData.node].matrixWorld;
            for (let i = 0; i < position.count; ++i) {
                p.fromBufferAttribute(position, i).applyMatrix4(world);
                out[k++] = p.x;
                out[k++] = p.y;
                out[k++] = p.z;
            }
        }
        return out;
    }

    // Every skinned vertex (three.js's SkinnedMesh.getVertexPosition) into out (3 * vertexCount numbers).
    skinnedVertices(out) {
        let k = 0;
        const p = new Vector3();
        for (const mesh of this.meshes) {
            const n = mesh.geometry.getAttribute('position').count;
            for (let i = 0; i < n; ++i) {
                mesh.getVertexPosition(i, p);
                out[k++] = p.x;
                out[k++] = p.y;
                out[k++] = p.z;
            }
        }
        return out;
    }
}
