#!/usr/bin/env python3
"""Writes the fuzzers' own seeds into seeds/: a small skinned, animated character (three joints, a clip
with LINEAR, STEP and CUBICSPLINE channels), as .gltf and .glb, so that the pipeline target reaches the
mapper, the bounds and the optimizer from its first input; the same with VRM 1.0 and 0.x humanoids for the
VRM target, and a .ht and a .tres with names in every quoting style for the engine mapping target. run_fuzzers.sh adds the malformed corpus and the
profile golden file. The seeds are committed; run this again after changing it.
"""
import base64
import json
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def character():
    blobs = []

    def add(fmt, values, component, kind, count, extra=None):
        data = struct.pack("<" + fmt * len(values), *values)
        offset = sum(len(b) for b in blobs)
        blobs.append(data + b"\0" * (-len(data) % 4))
        views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(data)})
        accessor = {"bufferView": len(views) - 1, "componentType": component, "count": count, "type": kind}
        accessor.update(extra or {})
        accessors.append(accessor)
        return len(accessors) - 1

    views, accessors = [], []
    positions = add("f", [0, 0, 0, 1, 0, 0, 0, 2, 0, 1, 2, 0], 5126, "VEC3", 4, {"min": [0, 0, 0], "max": [1, 2, 0]})
    joints = add("B", [0, 1, 0, 0, 1, 2, 0, 0, 2, 0, 0, 0, 1, 2, 0, 0], 5121, "VEC4", 4)
    weights = add("f", [0.5, 0.5, 0, 0, 0.7, 0.3, 0, 0, 1, 0, 0, 0, 0.25, 0.75, 0, 0], 5126, "VEC4", 4)
    indices = add("H", [0, 1, 2, 2, 1, 3], 5123, "SCALAR", 6)
    identity = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]
    ibm = add("f", identity * 2 + [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1], 5126, "MAT4", 3)
    times = add("f", [0, 0.5, 1], 5126, "SCALAR", 3, {"min": [0], "max": [1]})
    rotations = add("f", [0, 0, 0, 1, 0, 0, 0.3826834, 0.9238795, 0, 0, 0, 1], 5126, "VEC4", 3)
    translations = add("f", [0, 1, 0, 0, 1.1, 0, 0, 1, 0], 5126, "VEC3", 3)
    scales = add("f", [0, 0, 0, 1, 1, 1, 0, 0, 0] * 3, 5126, "VEC3", 9)
    data = b"".join(blobs)
    return {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0, 3]}],
        "nodes": [
            {"name": "Hips", "children": [1]},
            {"name": "Spine", "translation": [0, 1, 0], "children": [2]},
            {"name": "Head", "translation": [0, 1, 0]},
            {"name": "Body", "mesh": 0, "skin": 0},
        ],
        "meshes": [{"primitives": [{"attributes": {"POSITION": positions, "JOINTS_0": joints, "WEIGHTS_0": weights},
                                    "indices": indices}]}],
        "skins": [{"joints": [0, 1, 2], "inverseBindMatrices": ibm, "skeleton": 0}],
        "animations": [{"name": "Nod", "samplers": [
            {"input": times, "output": rotations, "interpolation": "LINEAR"},
            {"input": times, "output": translations, "interpolation": "STEP"},
            {"input": times, "output": scales, "interpolation": "CUBICSPLINE"}],
            "channels": [{"sampler": 0, "target": {"node": 1, "path": "rotation"}},
                         {"sampler": 1, "target": {"node": 1, "path": "translation"}},
                         {"sampler": 2, "target": {"node": 2, "path": "scale"}}]}],
        "accessors": accessors,
        "bufferViews": views,
        "buffers": [{"byteLength": len(data)}],
    }, data


def main():
    os.makedirs(os.path.join(HERE, "seeds"), exist_ok=True)
    document, data = character()
    text = dict(document)
    text["buffers"] = [{"byteLength": len(data),
                        "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}]
    with open(os.path.join(HERE, "seeds", "skinned_clip.gltf"), "w") as f:
        json.dump(text, f, indent=1)
    body = json.dumps(document, separators=(",", ":")).encode()
    body += b" " * (-len(body) % 4)
    total = 12 + 8 + len(body) + 8 + len(data)
    with open(os.path.join(HERE, "seeds", "skinned_clip.glb"), "wb") as f:
        f.write(struct.pack("<4sII", b"glTF", 2, total))
        f.write(struct.pack("<I4s", len(body), b"JSON") + body)
        f.write(struct.pack("<I4s", len(data), b"BIN\0") + data)

    # The VRM humanoid target: the same character with a VRM 1.0 and a VRM 0.x humanoid on its joints.
    vrm1 = dict(text, extensionsUsed=["VRMC_vrm"], extensions={"VRMC_vrm": {"specVersion": "1.0", "humanoid": {
        "humanBones": {"hips": {"node": 0}, "spine": {"node": 1}, "head": {"node": 2}}}}})
    with open(os.path.join(HERE, "seeds", "skinned_vrm1.gltf"), "w") as f:
        json.dump(vrm1, f, indent=1)
    vrm0 = dict(text, extensionsUsed=["VRM"], extensions={"VRM": {"humanoid": {"humanBones": [
        {"bone": "hips", "node": 0}, {"bone": "spine", "node": 1}, {"bone": "head", "node": 2}]}}})
    with open(os.path.join(HERE, "seeds", "skinned_vrm0.gltf"), "w") as f:
        json.dump(vrm0, f, indent=1)
    # The engine mapping target: names in every quoting style and escape the formats have.
    with open(os.path.join(HERE, "seeds", "quoted_names.ht"), "w", encoding="utf-8") as f:
        f.write("%YAML 1.1\n%TAG !u! tag:unity3d.com,2011:\n--- !u!1105 &110500000\nHumanTemplate:\n"
                "  m_Name: quoted\n  m_BoneTemplate:\n"
                "    Hips: plain_hips\n"
                "    Spine: 'single '' quote: #x'\n"
                "    Chest: \"line\\nbreak \\\"q\\\" \\\\ \\x1b \\u202e \\U0001F600 \\N \\t\"\n"
                "    Head: \"  edge  \"\n")
    with open(os.path.join(HERE, "seeds", "quoted_names.tres"), "w", encoding="utf-8") as f:
        f.write("[gd_resource type=\"BoneMap\" load_steps=2 format=3]\n\n[resource]\n"
                "bone_map/Root = &\"\"\n"
                "bone_map/Hips = &\"plain_hips\"\n"
                "bone_map/Spine = &\"line\\nbreak \\\"q\\\" \\\\ \\u001b \\t\"\n"
                "bone_map/Head = &\"\u00dcn\u00efc\u00f6d\u00e9 \u202e\"\n")


if __name__ == "__main__":
    main()
