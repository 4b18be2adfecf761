#!/usr/bin/python3
"""Issue 8: OrientationTest.glb (tests/data/gltf-samples) places six arrows by
node transforms, three as TRS quaternions and three as matrices. A copy of the
file keeps only the arrows, makes each glow its own colour and adds an
orthographic camera looking from (1, 1, 1); Lantern renders it, and each
arrow's pixels must cover where this script predicts: it composes the nodes'
transforms itself (quaternions applied as q v q*, matrices read column-major,
both independent of Lantern's loader) and rasterises the arrows' triangles.
A transposed matrix or a wrong quaternion order tilts an arrow the other way:
the overlap (intersection over union) then falls far below the 0.8 asked.
  orientation_test.py LANTERN ORIENTATION_GLB WORK_DIR
"""
import json
import os
import struct
import subprocess
import sys

import numpy as np
import OpenImageIO as oiio

SIZE = 160
MAG = 8.0  # orthographic half-extent (xmag = ymag)
ARROWS = ["ArrowX1", "ArrowX2", "ArrowY1", "ArrowY2", "ArrowZ1", "ArrowZ2"]


def read_glb(path):
    data = open(path, "rb").read()
    n = struct.unpack("<I", data[12:16])[0]
    doc = json.loads(data[20:20 + n])
    off = 20 + n
    bin_len = struct.unpack("<I", data[off:off + 4])[0]
    return doc, data[off + 8:off + 8 + bin_len]


def accessor(doc, blob, index):
    a = doc["accessors"][index]
    v = doc["bufferViews"][a["bufferView"]]
    comps = {"SCALAR": 1, "VEC2": 2, "VEC3": 3}[a["type"]]
    dtype = {5126: np.float32, 5125: np.uint32, 5123: np.uint16, 5121: np.uint8}[a["componentType"]]
    start = v.get("byteOffset", 0) + a.get("byteOffset", 0)
    stride = v.get("byteStride", 0) or comps * np.dtype(dtype).itemsize
    rows = [np.frombuffer(blob, dtype, comps, start + i * stride) for i in range(a["count"])]
    return np.array(rows, dtype=np.float64 if dtype == np.float32 else np.int64)


def quat_rotate(q, v):
    """v rotated by the unit quaternion q = (x, y, z, w): q v q*."""
    x, y, z, w = q
    u = np.array([x, y, z])
    return v + 2 * np.cross(u, np.cross(u, v) + w * v)


def world_points(node, points):
    if "matrix" in node:
        m = np.array(node["matrix"], dtype=np.float64).reshape(4, 4).T  # glTF stores columns
        return points @ m[:3, :3].T + m[:3, 3]
    s = np.array(node.get("scale", [1, 1, 1]))
    q = node.get("rotation", [0, 0, 0, 1])
    t = np.array(node.get("translation", [0, 0, 0]))
    return np.array([quat_rotate(q, p * s) for p in points]) + t


def camera():
    eye = np.array([20.0, 20.0, 20.0])
    d = -eye / np.linalg.norm(eye)
    r = np.cross(d, [0, 1, 0])
    r /= np.linalg.norm(r)
    u = np.cross(r, d)
    return eye, r, u, d


def rasterise(tris2d):
    """Pixels (SIZE x SIZE, row 0 at the top) whose centres lie in any triangle."""
    mask = np.zeros((SIZE, SIZE), bool)
    ys, xs = np.mgrid[0:SIZE, 0:SIZE] + 0.5
    for a, b, c in tris2d:
        lo = np.floor(np.minimum(np.minimum(a, b), c)).astype(int).clip(0, SIZE - 1)
        hi = np.ceil(np.maximum(np.maximum(a, b), c)).astype(int).clip(0, SIZE)
        px, py = xs[lo[1]:hi[1], lo[0]:hi[0]], ys[lo[1]:hi[1], lo[0]:hi[0]]
        def edge(p, q):
            return (q[0] - p[0]) * (py - p[1]) - (q[1] - p[1]) * (px - p[0])
        e0, e1, e2 = edge(a, b), edge(b, c), edge(c, a)
        inside = ((e0 >= 0) & (e1 >= 0) & (e2 >= 0)) | ((e0 <= 0) & (e1 <= 0) & (e2 <= 0))
        mask[lo[1]:hi[1], lo[0]:hi[0]] |= inside
    return mask


def main():
    lantern, src, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    doc, blob = read_glb(src)
    eye, r, u, d = camera()
    predicted, colours = {}, {}
    for i, node in enumerate(doc["nodes"]):
        if node.get("name") not in ARROWS:
            continue
        prim = doc["meshes"][node["mesh"]]["primitives"][0]
        pts = world_points(node, accessor(doc, blob, prim["attributes"]["POSITION"]))
        idx = accessor(doc, blob, prim["indices"]).reshape(-1, 3)
        rel = pts - eye
        xy = np.stack([(rel @ r / MAG + 1) * 0.5 * SIZE, (1 - rel @ u / MAG) * 0.5 * SIZE], axis=1)
        predicted[node["name"]] = rasterise(xy[idx])
        colours[node["name"]] = np.array(doc["materials"][prim["material"]]["pbrMetallicRoughness"]["baseColorFactor"][:3])
    # The copy: arrows only, each material glowing its base colour, the camera added.
    keep = [i for i, n in enumerate(doc["nodes"]) if n.get("name") in ARROWS]
    for m in doc["materials"]:
        pbr = m.setdefault("pbrMetallicRoughness", {})
        m["emissiveFactor"] = pbr.get("baseColorFactor", [1, 1, 1, 1])[:3]
        pbr["baseColorFactor"] = [0, 0, 0, 1]
    doc["cameras"] = [{"type": "orthographic", "orthographic": {"xmag": MAG, "ymag": MAG, "znear": 0.01, "zfar": 100}}]
    cam_matrix = list(r) + [0] + list(u) + [0] + list(-d) + [0] + list(eye) + [1]
    doc["nodes"].append({"name": "test_camera", "camera": 0, "matrix": [float(v) for v in cam_matrix]})
    doc["scenes"] = [{"nodes": keep + [len(doc["nodes"]) - 1]}]
    doc["scene"] = 0
    js = json.dumps(doc).encode()
    js += b" " * ((4 - len(js) % 4) % 4)
    bin_chunk = blob + b"\0" * ((4 - len(blob) % 4) % 4)
    glb = os.path.join(work, "orientation.glb")
    with open(glb, "wb") as f:
        f.write(b"glTF" + struct.pack("<II", 2, 12 + 8 + len(js) + 8 + len(bin_chunk)))
        f.write(struct.pack("<I", len(js)) + b"JSON" + js + struct.pack("<I", len(bin_chunk)) + b"BIN\0" + bin_chunk)
    out = os.path.join(work, "orientation.exr")
    subprocess.run([lantern, "render", glb, "-o", out, "--width", str(SIZE), "--height", str(SIZE), "--spp", "4",
                    "--integrator", "path", "-q"], check=True)
    img = np.asarray(oiio.ImageBuf(out).get_pixels(oiio.FLOAT))[:, :, :3]
    lit = img.max(axis=2) > 0.2
    names = list(colours)
    palette = np.array([colours[n] for n in names])
    nearest = np.argmin(((img[:, :, None, :] - palette[None, None]) ** 2).sum(-1), axis=2)
    failed = 0
    for k, name in enumerate(names):
        seen = lit & (nearest == k)
        iou = (seen & predicted[name]).sum() / max(1, (seen | predicted[name]).sum())
        ok = iou >= 0.8 and predicted[name].sum() > 20
        failed += not ok
        print("%s %s: %d pixels predicted, %d rendered, overlap (IoU) %.3f (limit 0.8)"
              % ("PASS" if ok else "FAIL", name, predicted[name].sum(), seen.sum(), iou))
    print("%d passed, %d failed" % (len(names) - failed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
