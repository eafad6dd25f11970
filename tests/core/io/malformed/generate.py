#!/usr/bin/env python3
"""Writes the malformed-file corpus next to this script: one small file per bug class of issue 12.

Run it again after changing a case (python3 generate.py); the files are committed so that the tests and the
fuzzers' seed corpus do not need Python. README.md in this folder lists what each file is for.
"""
import base64
import json
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def triangle_bytes():
    return struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)


def base_document(uri=None):
    """One node, one triangle mesh, one buffer (a data URI unless `uri` is given)."""
    data = triangle_bytes()
    buffer = {"byteLength": len(data)}
    buffer["uri"] = uri if uri is not None else "data:application/octet-stream;base64," + base64.b64encode(data).decode()
    return {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "tri", "mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                       "min": [0, 0, 0], "max": [1, 1, 0]}],
        "bufferViews": [{"buffer": 0, "byteLength": len(data)}],
        "buffers": [buffer],
    }


def write_json(name, document):
    with open(os.path.join(HERE, name), "w", encoding="utf-8") as f:
        json.dump(document, f, indent=1)
        f.write("\n")


def write_glb(name, document, bin_bytes):
    text = json.dumps(document, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    bin_bytes += b"\0" * (-len(bin_bytes) % 4)
    total = 12 + 8 + len(text) + 8 + len(bin_bytes)
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(struct.pack("<4sII", b"glTF", 2, total))
        f.write(struct.pack("<I4s", len(text), b"JSON") + text)
        f.write(struct.pack("<I4s", len(bin_bytes), b"BIN\0") + bin_bytes)


def main():
    # Memory amplification: 40 primitives share one accessor without a bufferView (zeros). Each use decodes
    # 2,000,000 x 12 bytes = 24 MB, so the third use crosses the 64 MiB total.
    d = base_document()
    d["accessors"].append({"componentType": 5126, "count": 2000000, "type": "VEC3"})
    d["meshes"][0]["primitives"] = [{"attributes": {"POSITION": 1}} for _ in range(40)]
    write_json("shared_virtual_accessor.gltf", d)

    # The accepted side of sharing: three primitives share one accessor, decoded once, each gets the data.
    d = base_document()
    d["meshes"][0]["primitives"] = [{"attributes": {"POSITION": 0}} for _ in range(3)]
    write_json("shared_accessor.gltf", d)

    # Invalid output: a second scene without properties; tinygltf 2.7 wrote it back as null.
    d = base_document()
    d["scenes"].append({})
    write_json("scene_without_properties.gltf", d)

    # Messages: an external buffer the test replaces by a directory, a FIFO, a symbolic link out of the folder
    # or a file over the size limit (the test creates "payload.bin" for each case).
    write_json("external_buffer.gltf", base_document(uri="payload.bin"))

    # Messages: a URI with an embedded NUL (JSON escape) keeps its reason, and the NUL is shown, not cut.
    write_json("uri_with_nul.gltf", base_document(uri="pay\u0000load.bin"))

    # Messages: bad base64 in a data URI of about 100 kB; the message must not echo it.
    d = base_document()
    # tinygltf stops decoding at the first non-base64 character; the length then differs from byteLength.
    d["buffers"][0]["byteLength"] = 75003
    d["buffers"][0]["uri"] = "data:application/octet-stream;base64," + "A" * 100000 + "!!!!"
    write_json("bad_base64.gltf", d)

    # Messages: tinygltf's own refusals, which must name the element.
    d = base_document()
    del d["accessors"][0]["componentType"]
    write_json("accessor_without_component_type.gltf", d)
    d = base_document()
    del d["bufferViews"][0]["buffer"]
    write_json("buffer_view_without_buffer.gltf", d)
    d = base_document()
    del d["buffers"][0]["byteLength"]
    write_json("buffer_without_byte_length.gltf", d)

    # Messages: tinygltf's check of the asset comes before any array; the place is the asset, not buffers[0].
    d = base_document()
    del d["asset"]["version"]
    write_json("asset_without_version.gltf", d)

    # Messages: not JSON (balanced brackets, so only the JSON parser sees it): a trailing comma, line 3,
    # column 14.
    with open(os.path.join(HERE, "invalid_json.gltf"), "w", encoding="utf-8") as f:
        f.write('{\n "asset": {"version": "2.0"},\n "nodes": [1,]\n}\n')

    # Lenient: buffers[0].byteLength (36) shorter than the BIN chunk (72) with bufferViews[1] inside the
    # chunk (Godot); and the same with bufferViews[1] past the chunk, still refused.
    d = base_document()
    del d["buffers"][0]["uri"]
    data = triangle_bytes() * 2
    d["bufferViews"].append({"buffer": 0, "byteOffset": 36, "byteLength": 36})
    d["accessors"].append({"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"})
    d["meshes"][0]["primitives"].append({"attributes": {"POSITION": 1}})
    write_glb("glb_buffer_shorter_than_bin.glb", d, data)
    d["bufferViews"][1]["byteLength"] = 40
    write_glb("glb_view_past_bin.glb", d, data)

    # Non-finite values: a translation beyond the float range, a NaN-free but infinite matrix entry.
    d = base_document()
    d["nodes"][0]["translation"] = [1e39, 0, 0]
    write_json("translation_beyond_float.gltf", d)
    d = base_document()
    d["nodes"][0]["matrix"] = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1e300, 0, 1]
    write_json("matrix_beyond_float.gltf", d)
    # A float normal that is infinite: 0x7f800000 in the buffer.
    d = base_document()
    normals = struct.pack("<9f", 0, 0, 1, 0, 0, 1, 0, 0, 1)[:28] + struct.pack("<I", 0x7F800000) + struct.pack("<f", 1)
    data = triangle_bytes() + normals
    d["buffers"][0] = {"byteLength": len(data),
                       "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}
    d["bufferViews"].append({"buffer": 0, "byteOffset": 36, "byteLength": 36})
    d["accessors"].append({"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"})
    d["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 1
    write_json("normal_infinite.gltf", d)

    # Issue 18: a number beyond a double (Python would write it as Infinity, so it is put in as text).
    d = base_document()
    d["nodes"][0]["translation"] = [0, 12345.5, 0]
    write_json("number_beyond_double.gltf", d)
    path = os.path.join(HERE, "number_beyond_double.gltf")
    with open(path, encoding="utf-8") as f:
        text = f.read().replace("12345.5", "1e400")
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)
    # Issue 18: VRM humanoid node indices that tinygltf would wrap into valid-looking ones, or cannot be one.
    for name, version, node in (("vrm1_node_wraps_to_valid.gltf", 1, 4294967296),
                                ("vrm0_node_past_int_max.gltf", 0, 2147483648),
                                ("vrm0_node_negative.gltf", 0, -1),
                                ("vrm1_node_fraction.gltf", 1, 0.5),
                                ("vrm1_node_past_node_count.gltf", 1, 1)):
        d = base_document()
        if version == 1:
            d["extensionsUsed"] = ["VRMC_vrm"]
            d["extensions"] = {"VRMC_vrm": {"specVersion": "1.0", "humanoid": {"humanBones": {"hips": {"node": node}}}}}
        else:
            d["extensionsUsed"] = ["VRM"]
            d["extensions"] = {"VRM": {"humanoid": {"humanBones": [{"bone": "hips", "node": node}]}}}
        write_json(name, d)
    # Issue 18: a scene listing its root twice (glTF requires unique entries): one root, with a warning.
    d = base_document()
    d["scenes"][0]["nodes"] = [0, 0]
    write_json("scene_root_listed_twice.gltf", d)


if __name__ == "__main__":
    main()
