#!/usr/bin/env python3
"""Writes the generated sample files of this folder (the hand-written OBJ, PLY, STL, DAE stay as they are):
skin.png (a 4x4 texture), textured.gltf (a material and an external texture, two nodes with transforms) and
embedded.glb (the same with the texture inside the file). Run from anywhere; the outputs are committed."""
import base64, json, os, struct, zlib

HERE = os.path.dirname(os.path.abspath(__file__))


def png(width, height, pixels):
    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)
    raw = b"".join(b"\0" + bytes(pixels[y * width * 4:(y + 1) * width * 4]) for y in range(height))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def skin():
    pixels = []
    for y in range(4):
        for x in range(4):
            pixels += [60 * x + 10, 60 * y + 10, 200, 255]
    return png(4, 4, pixels)


def mesh_buffer():
    # A square of two triangles split along a uv seam (vertices 1 and 4, 2 and 5 share positions) and a
    # triangle for the second node.
    positions = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 0, 0), (1, 1, 0), (0, 1, 0),
                 (0, 0, 0), (0.5, 0, 0.25), (0, 0.5, 0.25)]
    normals = [(0, 0, 1)] * 9
    uvs = [(0, 0), (1, 0), (1, 1), (0.5, 0), (1, 0.5), (0, 1), (0, 0), (1, 0), (0, 1)]
    indices = [0, 1, 2, 3, 4, 5, 0, 1, 2]
    data = b"".join(struct.pack("<3f", *p) for p in positions)
    data += b"".join(struct.pack("<3f", *n) for n in normals)
    data += b"".join(struct.pack("<2f", *t) for t in uvs)
    data += b"".join(struct.pack("<H", i) for i in indices) + b"\0\0"
    return data, len(positions)


def gltf(image):
    data, n = mesh_buffer()
    views = [
        {"buffer": 0, "byteOffset": 0, "byteLength": 12 * n},
        {"buffer": 0, "byteOffset": 12 * n, "byteLength": 12 * n},
        {"buffer": 0, "byteOffset": 24 * n, "byteLength": 8 * n},
        {"buffer": 0, "byteOffset": 32 * n, "byteLength": 2 * n},
    ]
    accessors = [
        {"bufferView": 0, "componentType": 5126, "count": 6, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
        {"bufferView": 1, "componentType": 5126, "count": 6, "type": "VEC3"},
        {"bufferView": 2, "componentType": 5126, "count": 6, "type": "VEC2"},
        {"bufferView": 3, "componentType": 5123, "count": 6, "type": "SCALAR"},
        {"bufferView": 0, "byteOffset": 72, "componentType": 5126, "count": 3, "type": "VEC3",
         "min": [0, 0, 0], "max": [0.5, 0.5, 0.25]},
        {"bufferView": 1, "byteOffset": 72, "componentType": 5126, "count": 3, "type": "VEC3"},
        {"bufferView": 3, "byteOffset": 12, "componentType": 5123, "count": 3, "type": "SCALAR"},
    ]
    doc = {
        "asset": {"version": "2.0", "generator": "fdpedit tests/data/formats/make_samples.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [
            {"name": "head", "mesh": 0, "translation": [0, 0, 2], "children": [1]},
            {"name": "jaw", "mesh": 1, "scale": [2, 2, 2]},
        ],
        "meshes": [
            {"name": "headMesh", "primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
                                                  "indices": 3, "material": 0}]},
            {"name": "jawMesh", "primitives": [{"attributes": {"POSITION": 4, "NORMAL": 5}, "indices": 6,
                                                 "material": 1}]},
        ],
        "materials": [
            {"name": "skin", "pbrMetallicRoughness": {"baseColorFactor": [0.9, 0.7, 0.6, 1.0],
                                                      "baseColorTexture": {"index": 0}, "metallicFactor": 0.0}},
            {"name": "tooth", "pbrMetallicRoughness": {"baseColorFactor": [1.0, 1.0, 0.9, 1.0],
                                                       "metallicFactor": 0.0},
             "emissiveFactor": [0.1, 0.1, 0.1]},
        ],
        "textures": [{"source": 0}],
        "images": [image],
        "accessors": accessors,
        "bufferViews": views,
        "buffers": [{"byteLength": len(data)}],
    }
    return doc, data


def main():
    texture = skin()
    with open(os.path.join(HERE, "skin.png"), "wb") as f:
        f.write(texture)
    doc, data = gltf({"uri": "skin.png"})
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(data).decode()
    with open(os.path.join(HERE, "textured.gltf"), "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")

    # GLB: the mesh data, then the PNG in one binary chunk; the image names its buffer view.
    doc, data = gltf({"bufferView": 4, "mimeType": "image/png"})
    offset = len(data)
    data += texture + b"\0" * ((4 - len(texture) % 4) % 4)
    doc["bufferViews"].append({"buffer": 0, "byteOffset": offset, "byteLength": len(texture)})
    doc["buffers"][0]["byteLength"] = len(data)
    text = json.dumps(doc).encode()
    text += b" " * ((4 - len(text) % 4) % 4)
    body = struct.pack("<I4s", len(text), b"JSON") + text + struct.pack("<I4s", len(data), b"BIN\0") + data
    with open(os.path.join(HERE, "embedded.glb"), "wb") as f:
        f.write(struct.pack("<4sII", b"glTF", 2, 12 + len(body)) + body)


if __name__ == "__main__":
    main()
