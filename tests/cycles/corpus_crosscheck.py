#!/usr/bin/python3
"""Issue 8: Lantern against Cycles on Khronos sample models, as Blender's
glTF importer brings them in (tests/cycles/render_imported.py): mean per
channel within 5%. Models without lights get the same sun added for both
renderers (a copy of the file with a KHR_lights_punctual directional light,
2000 lux from above and in front); LightsPunctualLamp keeps its own lamps.
  corpus_crosscheck.py --lantern BIN --corpus DIR --work DIR [--models ...]
Prints one line per check and 'N passed, N failed'."""
import argparse
import json
import os
import shutil
import struct
import subprocess
import sys

import numpy as np
import OpenImageIO as oiio

HERE = os.path.dirname(os.path.abspath(__file__))
MODELS = {  # model: file inside the corpus, whether to add a sun, samples per pixel
    "Box": ("Box/glTF-Binary/Box.glb", True, 256),
    "BoxTextured": ("BoxTextured/glTF-Binary/BoxTextured.glb", True, 256),
    "EmissiveStrengthTest": ("EmissiveStrengthTest/glTF-Binary/EmissiveStrengthTest.glb", True, 256),
    "MetalRoughSpheresNoTextures": ("MetalRoughSpheresNoTextures/glTF/MetalRoughSpheresNoTextures.gltf", True, 256),
    "TransmissionRoughnessTest": ("TransmissionRoughnessTest/glTF-Binary/TransmissionRoughnessTest.glb", True, 256),
    "LightsPunctualLamp": ("LightsPunctualLamp/glTF/LightsPunctualLamp.gltf", False, 256),
    "TextureTransformTest": ("TextureTransformTest/glTF/TextureTransformTest.gltf", True, 256),
    # Beyond the seven: generated tangents (MikkTSpace), TEXCOORD_1, transmission with alpha MASK.
    "NormalTangentTest": ("NormalTangentTest/glTF-Binary/NormalTangentTest.glb", True, 256),
    "MultiUVTest": ("MultiUVTest/glTF-Binary/MultiUVTest.glb", True, 256),
    "TransmissionTest": ("TransmissionTest/glTF-Binary/TransmissionTest.glb", True, 256),
}
# Also rendered with the photon integrator: textured transmission (single
# glass sheets), cut-outs and rough metals must hold photons where, and only
# where, the point's textured values say so.
PHOTON_TOO = {"LightsPunctualLamp", "TransmissionTest", "MetalRoughSpheresNoTextures"}
SUN = {"type": "directional", "intensity": 2000.0, "color": [1, 1, 1]}
SUN_ROTATION = [-0.3826834, 0.0, 0.0, 0.9238795]  # 45 degrees down from looking along -Z


def add_sun(doc):
    doc.setdefault("extensions", {}).setdefault("KHR_lights_punctual", {}).setdefault("lights", []).append(SUN)
    if "KHR_lights_punctual" not in doc.setdefault("extensionsUsed", []):
        doc["extensionsUsed"].append("KHR_lights_punctual")
    light = len(doc["extensions"]["KHR_lights_punctual"]["lights"]) - 1
    doc.setdefault("nodes", []).append({"name": "lantern_sun", "rotation": SUN_ROTATION,
                                        "extensions": {"KHR_lights_punctual": {"light": light}}})
    scene = doc.get("scene", 0)
    doc["scenes"][scene].setdefault("nodes", []).append(len(doc["nodes"]) - 1)


def prepared(src, work, sun):
    """A copy of the model (with its folder, for external files), sun added."""
    dst_dir = os.path.join(work, os.path.basename(os.path.dirname(src)) + "_" + os.path.splitext(os.path.basename(src))[0])
    shutil.rmtree(dst_dir, ignore_errors=True)
    shutil.copytree(os.path.dirname(src), dst_dir)
    dst = os.path.join(dst_dir, os.path.basename(src))
    if not sun:
        return dst
    if dst.endswith(".glb"):
        data = open(dst, "rb").read()
        length = struct.unpack("<I", data[12:16])[0]
        doc = json.loads(data[20:20 + length])
        rest = data[20 + length:]
        add_sun(doc)
        js = json.dumps(doc).encode()
        js += b" " * ((4 - len(js) % 4) % 4)
        out = b"glTF" + struct.pack("<II", 2, 12 + 8 + len(js) + len(rest)) + struct.pack("<I", len(js)) + b"JSON" + js + rest
        open(dst, "wb").write(out)
    else:
        doc = json.load(open(dst))
        add_sun(doc)
        json.dump(doc, open(dst, "w"))
    return dst


def read(path):
    return np.asarray(oiio.ImageBuf(path).get_pixels(oiio.FLOAT), dtype=np.float64)[:, :, :3]


def run(cmd):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if p.returncode != 0:
        print(p.stdout[-2000:])
        raise SystemExit("failed: " + " ".join(cmd))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--lantern", required=True)
    ap.add_argument("--corpus", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--models", nargs="+", default=list(MODELS))
    ap.add_argument("--width", type=int, default=96)
    ap.add_argument("--height", type=int, default=72)
    ap.add_argument("--spp", type=int, default=0, help="samples per pixel (default: each model's own)")
    args = ap.parse_args()
    os.makedirs(args.work, exist_ok=True)
    passed = failed = 0
    for name in args.models:
        rel, sun, spp = MODELS[name]
        spp = args.spp or spp
        model = prepared(os.path.join(args.corpus, rel), args.work, sun)
        co = os.path.join(args.work, name + ".cycles.exr")
        run(["blender", "-b", "--factory-startup", "--python", os.path.join(HERE, "render_imported.py"), "--", model, co,
             "--width", str(args.width), "--height", str(args.height), "--samples", str(spp)])
        C = read(co)
        for integrator in ["path"] + (["photon"] if name in PHOTON_TOO else []):
            lo = os.path.join(args.work, "%s.lantern.%s.exr" % (name, integrator))
            run([args.lantern, "render", model, "-o", lo, "--width", str(args.width), "--height", str(args.height),
                 "--spp", str(spp), "--integrator", integrator, "-q"])
            L = read(lo)
            label = name if integrator == "path" else name + " photon"
            for c, ch in enumerate("RGB"):
                # Sun glints reached through caustic paths (a diffuse bounce,
                # then a glossy or glass surface, then the 0.5-degree sun) are
                # rare, bright samples in both renderers: one such pixel moved
                # a 96x72 mean by up to 14% (TransmissionTest,
                # NormalTangentTest). Both images are clamped alike, at 8 x the
                # 99.5th percentile of the two together, before the means are
                # compared; a bias that touches many pixels (a wrong BSDF
                # term) passes through intact.
                both = np.concatenate([L[:, :, c].ravel(), C[:, :, c].ravel()])
                cap = 8 * max(np.percentile(both, 99.5), 1e-6)
                ml, mc = np.minimum(L[:, :, c], cap).mean(), np.minimum(C[:, :, c], cap).mean()
                rel_diff = abs(ml - mc) / max(mc, 1e-6)
                ok = rel_diff <= 0.05
                print("%s %s mean %s: Lantern %.5f, Cycles %.5f, difference %.1f%% (limit 5%%; unclamped %.5f / %.5f)"
                      % ("PASS" if ok else "FAIL", label, ch, ml, mc, 100 * rel_diff, L[:, :, c].mean(), C[:, :, c].mean()))
                passed += ok
                failed += not ok
    print("%d passed, %d failed" % (passed, failed))
    return 0 if failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
