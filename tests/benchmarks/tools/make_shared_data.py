#!/usr/bin/env python3
"""Writes the shared-data inputs of the peak-memory measurements (issue 12) into a folder:

  shared_vertices.glb  a skinned mesh of PRIMS primitives that all read one POSITION, JOINTS_0 and WEIGHTS_0
                       accessor of VERTICES vertices (and no indices): the data is in the file once.
  shared_sampler.glb   CHANNELS channels (one per node) sharing one LINEAR translation sampler of KEYS keys.

  python3 make_shared_data.py OUTPUT_DIR [--prims 10 --vertices 2000000 --channels 300 --keys 1000000]

Measure with: /usr/bin/time -v rigscope-cli info OUTPUT_DIR/shared_vertices.glb (Maximum resident set size).
"""
import argparse
import json
import os
import struct


def write_glb(path, document, bin_bytes):
    bin_bytes += b"\0" * (-len(bin_bytes) % 4)
    document["buffers"] = [{"byteLength": len(bin_bytes)}]
    text = json.dumps(document, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    with open(path, "wb") as f:
        f.write(struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(text) + 8 + len(bin_bytes)))
        f.write(struct.pack("<I4s", len(text), b"JSON") + text)
        f.write(struct.pack("<I4s", len(bin_bytes), b"BIN\0") + bin_bytes)


def shared_vertices(path, prims, vertices):
    # Positions on a line (finite, distinct), every vertex fully on joint 0.
    positions = b"".join(struct.pack("<3f", float(v % 1000), float(v // 1000) * 0.001, 0.0) for v in range(vertices))
    joints = bytes(4 * vertices)
    weights = struct.pack("<4f", 1.0, 0.0, 0.0, 0.0) * vertices
    views, offset = [], 0
    for data in (positions, joints, weights):
        views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(data)})
        offset += len(data)
    document = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0, 1]}],
        "nodes": [{"name": "root"}, {"name": "body", "mesh": 0, "skin": 0}],
        "skins": [{"joints": [0]}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "JOINTS_0": 1, "WEIGHTS_0": 2}}
                                   for _ in range(prims)]}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": vertices, "type": "VEC3",
             "min": [0, 0, 0], "max": [999, (vertices - 1) // 1000 * 0.001, 0]},
            {"bufferView": 1, "componentType": 5121, "count": vertices, "type": "VEC4"},
            {"bufferView": 2, "componentType": 5126, "count": vertices, "type": "VEC4"},
        ],
        "bufferViews": views,
    }
    write_glb(path, document, positions + joints + weights)


def shared_sampler(path, channels, keys):
    times = struct.pack("<%df" % keys, *(k / 30.0 for k in range(keys)))
    values = struct.pack("<%df" % (3 * keys), *(float(k % 7) for k in range(3 * keys)))
    document = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": list(range(channels))}],
        "nodes": [{"name": "n%d" % i} for i in range(channels)],
        "animations": [{"samplers": [{"input": 0, "output": 1, "interpolation": "LINEAR"}],
                        "channels": [{"sampler": 0, "target": {"node": i, "path": "translation"}}
                                     for i in range(channels)]}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": keys, "type": "SCALAR",
             "min": [0], "max": [(keys - 1) / 30.0]},
            {"bufferView": 1, "componentType": 5126, "count": keys, "type": "VEC3"},
        ],
        "bufferViews": [{"buffer": 0, "byteLength": len(times)},
                        {"buffer": 0, "byteOffset": len(times), "byteLength": len(values)}],
    }
    write_glb(path, document, times + values)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("output_dir")
    parser.add_argument("--prims", type=int, default=10)
    parser.add_argument("--vertices", type=int, default=2000000)
    parser.add_argument("--channels", type=int, default=300)
    parser.add_argument("--keys", type=int, default=1000000)
    args = parser.parse_args()
    os.makedirs(args.output_dir, exist_ok=True)
    shared_vertices(os.path.join(args.output_dir, "shared_vertices.glb"), args.prims, args.vertices)
    shared_sampler(os.path.join(args.output_dir, "shared_sampler.glb"), args.channels, args.keys)


if __name__ == "__main__":
    main()
