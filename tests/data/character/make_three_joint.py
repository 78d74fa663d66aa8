#!/usr/bin/env python3
"""Writes three-joint.gltf: a skinned column in metres (glTF's unit) standing 0.5 m to the
side of the origin, with a three-joint skin named "rig:HIPS", "rig:Spine", "rig:head" (a
namespace prefix and other letter case than three-joint.bvh's Hips, Spine, Head), for the
tests of the Assimp character import. Run from this folder: python3 make_three_joint.py"""
import base64, json, math, struct

HALF = 0.15          # half the column's width (m)
RINGS = [i * 0.25 for i in range(7)]  # heights of the square rings, 0 to 1.5 m
JOINT_HEIGHTS = [0.0, 0.5, 1.0]
SIDE = 0.5           # the column stands at x = 0.5 m

def weights(y):
    """Smooth weights over the three joints by height: full at a segment's middle."""
    raw = [max(0.0, 1.0 - abs(y - (h + 0.25)) / 0.5) for h in JOINT_HEIGHTS]
    total = sum(raw) or 1.0
    return [w / total for w in raw] + [0.0]

positions, normals, joints, weight_list = [], [], [], []
corners = [(-1, -1), (1, -1), (1, 1), (-1, 1)]
for y in RINGS:
    for cx, cz in corners:
        positions.append((SIDE + cx * HALF, y, cz * HALF))
        length = math.sqrt(2.0)
        normals.append((cx / length, 0.0, cz / length))
        joints.append((0, 1, 2, 0))
        weight_list.append(weights(y))
indices = []
for r in range(len(RINGS) - 1):
    for k in range(4):
        a, b = r * 4 + k, r * 4 + (k + 1) % 4
        c, d = a + 4, b + 4
        indices += [a, b, c, b, d, c]
# caps: bottom (facing down) and top (facing up)
indices += [0, 2, 1, 0, 3, 2]
top = (len(RINGS) - 1) * 4
indices += [top, top + 1, top + 2, top, top + 2, top + 3]

def pack(fmt, rows):
    return b"".join(struct.pack(fmt, *row) for row in rows)

def inverse_bind(height):
    # column-major 4x4: translation by -(SIDE, height, 0)
    return (1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -SIDE, -height, 0, 1)

chunks = [
    pack("<3f", positions), pack("<3f", normals), pack("<4B", joints),
    pack("<4f", weight_list), pack("<H", [(i,) for i in indices]),
    pack("<16f", [inverse_bind(h) for h in JOINT_HEIGHTS]),
]
views, offset, data = [], 0, b""
for chunk in chunks:
    padding = (-len(data)) % 4
    data += b"\0" * padding
    offset = len(data)
    views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(chunk)})
    data += chunk
xs = [p[0] for p in positions]; ys = [p[1] for p in positions]; zs = [p[2] for p in positions]
n = len(positions)
gltf = {
    "asset": {"version": "2.0", "generator": "tests/data/character/make_three_joint.py"},
    "scene": 0,
    "scenes": [{"nodes": [0, 3]}],
    "nodes": [
        {"name": "rig:HIPS", "translation": [SIDE, 0.0, 0.0], "children": [1]},
        {"name": "rig:Spine", "translation": [0.0, 0.5, 0.0], "children": [2]},
        {"name": "rig:head", "translation": [0.0, 0.5, 0.0]},
        {"name": "column", "mesh": 0, "skin": 0},
    ],
    "skins": [{"joints": [0, 1, 2], "inverseBindMatrices": 5, "skeleton": 0}],
    "meshes": [{"name": "column", "primitives": [{
        "attributes": {"POSITION": 0, "NORMAL": 1, "JOINTS_0": 2, "WEIGHTS_0": 3},
        "indices": 4}]}],
    "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": n, "type": "VEC3",
         "min": [min(xs), min(ys), min(zs)], "max": [max(xs), max(ys), max(zs)]},
        {"bufferView": 1, "componentType": 5126, "count": n, "type": "VEC3"},
        {"bufferView": 2, "componentType": 5121, "count": n, "type": "VEC4"},
        {"bufferView": 3, "componentType": 5126, "count": n, "type": "VEC4"},
        {"bufferView": 4, "componentType": 5123, "count": len(indices), "type": "SCALAR"},
        {"bufferView": 5, "componentType": 5126, "count": 3, "type": "MAT4"},
    ],
    "bufferViews": views,
    "buffers": [{"byteLength": len(data),
                 "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}],
}
with open("three-joint.gltf", "w") as out:
    json.dump(gltf, out, indent=1)
    out.write("\n")
