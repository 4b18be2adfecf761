#!/usr/bin/python3
"""Issue 8: every model of the Khronos glTF sample corpus (tests/data/gltf-samples,
licences in its README.md) renders through `lantern render` at 64x48 with two
samples: exit 0, finite and non-negative pixels (and no sample discarded as
NaN), no crash or hang (60 s each). Each model raises exactly the warnings
WARNINGS names for it, each once; `lantern info` sorts the extensions the file
uses into honoured and ignored as HONOURED says.
Prints one line per model and 'N passed, N failed'.
  corpus_smoke_test.py LANTERN CORPUS_DIR WORK_DIR
"""
import json
import os
import struct
import subprocess
import sys

import numpy as np
import OpenImageIO as oiio

NO_CAMERA = "the file has no camera: using a default camera"
DARK = "the scene has no lights and a black world"
TANGENTS = "ignoring TANGENT: normal maps use tangents generated"
# Per model (its folder): the start of every warning it must raise, and no others.
WARNINGS = {
    "Avocado": [TANGENTS, NO_CAMERA, DARK],
    "Box": [NO_CAMERA, DARK],
    "BoxInterleaved": [NO_CAMERA, DARK],
    "BoxTextured": [NO_CAMERA, DARK],
    "Cameras": [DARK],
    "CesiumMilkTruck": ["ignoring animations: rendering the rest pose", NO_CAMERA, DARK],
    "EmissiveStrengthTest": [NO_CAMERA],
    "LightsPunctualLamp": [TANGENTS, NO_CAMERA],
    "MetalRoughSpheresNoTextures": ["skipped 196 zero-area triangle(s) in 98 meshes", NO_CAMERA, DARK],
    "MultiUVTest": [TANGENTS],
    "NormalTangentTest": ["occlusionTexture is ignored", NO_CAMERA, DARK],
    "OrientationTest": [NO_CAMERA, DARK],
    "RecursiveSkeletons": ["ignoring animations", "ignoring skins: meshes are rendered unskinned",
                           "ignoring vertex colours (COLOR_0)", NO_CAMERA, DARK],
    "SimpleMeshes": [NO_CAMERA, DARK],
    "SimpleSparseAccessor": [NO_CAMERA, DARK],
    "TextureCoordinateTest": [NO_CAMERA, DARK],
    "TextureTransformTest": [NO_CAMERA, DARK],
    "TransmissionRoughnessTest": ["ignoring extension KHR_materials_volume", NO_CAMERA, DARK],
    "TransmissionTest": ["ignoring extension KHR_xmp"],
    "Triangle": [NO_CAMERA, DARK],
    "TriangleWithoutIndices": [NO_CAMERA, DARK],
}
HONOURED = {"KHR_materials_transmission", "KHR_materials_ior", "KHR_materials_emissive_strength", "KHR_lights_punctual",
            "KHR_materials_specular", "KHR_texture_transform"}


def extensions_used(path):
    if path.endswith(".glb"):
        data = open(path, "rb").read()
        doc = json.loads(data[20:20 + struct.unpack("<I", data[12:16])[0]])
    else:
        doc = json.load(open(path))
    return doc.get("extensionsUsed", [])


def check_warnings(model, log):
    lines = [l[len("lantern: warning: "):] for l in log.splitlines() if l.startswith("lantern: warning: ")]
    expected = WARNINGS.get(model)
    if expected is None:
        return "no warning table entry for this model"
    for w in expected:
        if not any(l.startswith(w) for l in lines):
            return "expected warning missing: '%s'" % w
    for l in lines:
        if not any(l.startswith(w) for w in expected):
            return "unexpected warning: '%s'" % l
    if len(set(lines)) != len(lines):
        return "a warning repeated (each feature once): %s" % lines
    return None


def check_info(lantern, path):
    p = subprocess.run([lantern, "info", path], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, timeout=60)
    if p.returncode != 0:
        return "lantern info: exit %d" % p.returncode
    out = p.stdout.splitlines()
    hon = next((l for l in out if l.startswith("extensions  honoured:")), None)
    ign = next((l for l in out if l.strip().startswith("ignored:")), None)
    if hon is None or ign is None:
        return "lantern info prints no extensions"
    hon_set, ign_set = set(hon.split(":", 1)[1].split()) - {"none"}, set(ign.split(":", 1)[1].split()) - {"none"}
    used = set(extensions_used(path))
    if hon_set != used & HONOURED or ign_set != used - HONOURED:
        return "lantern info lists honoured %s, ignored %s for extensionsUsed %s" % (sorted(hon_set), sorted(ign_set), sorted(used))
    return None


def main():
    lantern, corpus, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    files = sorted(os.path.join(d, f) for d, _, fs in os.walk(corpus) for f in fs if f.endswith((".gltf", ".glb")))
    passed = failed = 0
    for path in files:
        name = os.path.relpath(path, corpus)
        model = name.split(os.sep)[0]
        out = os.path.join(work, name.replace("/", "_") + ".exr")
        log = ""
        try:
            p = subprocess.run([lantern, "render", path, "-o", out, "--width", "64", "--height", "48", "--spp", "2", "-q"],
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=60)
            log = p.stdout
            why = None if p.returncode == 0 else "exit %d" % p.returncode
            if why is None:
                px = np.asarray(oiio.ImageBuf(out).get_pixels(oiio.FLOAT))
                if not (np.all(np.isfinite(px)) and np.all(px >= 0)) or "were NaN/Inf/negative" in log:
                    why = "NaN, Inf or negative samples"
            why = why or check_warnings(model, log.replace("lantern: warning: ", "\nlantern: warning: "))
            why = why or check_info(lantern, path)
        except subprocess.TimeoutExpired:
            why = "timed out"
        ok = why is None
        print("%s %s (%s)" % ("PASS" if ok else "FAIL", name, why or "finite pixels, the expected warnings once each, extensions listed"))
        if not ok:
            print(log[-1500:])
        passed += ok
        failed += not ok
    print("%d passed, %d failed" % (passed, failed))
    return 0 if failed == 0 and passed > 20 else 1


if __name__ == "__main__":
    sys.exit(main())
