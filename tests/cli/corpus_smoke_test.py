#!/usr/bin/python3
"""Every model of the Khronos glTF sample corpus (tests/data/gltf-samples,
licences in its README.md) renders through `lantern render` at 64x48 with two
samples: exit 0, finite and non-negative pixels, no crash or hang (60 s each).
Which warnings each model should raise is issue 8's table; here a model may
warn freely but must not fail.
Prints one line per model and 'N passed, N failed'.
  corpus_smoke_test.py LANTERN CORPUS_DIR WORK_DIR
"""
import os
import subprocess
import sys

import numpy as np
import OpenImageIO as oiio


def main():
    lantern, corpus, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    files = sorted(os.path.join(d, f) for d, _, fs in os.walk(corpus) for f in fs if f.endswith((".gltf", ".glb")))
    passed = failed = 0
    for path in files:
        name = os.path.relpath(path, corpus)
        out = os.path.join(work, name.replace("/", "_") + ".exr")
        log = ""
        try:
            p = subprocess.run([lantern, "render", path, "-o", out, "--width", "64", "--height", "48", "--spp", "2", "-q"],
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=60)
            log = p.stdout
            ok, why = p.returncode == 0, "exit %d" % p.returncode
            if ok:
                px = np.asarray(oiio.ImageBuf(out).get_pixels(oiio.FLOAT))
                ok = bool(np.all(np.isfinite(px)) and np.all(px >= 0))
                why = "pixels finite and >= 0" if ok else "NaN, Inf or negative pixels"
        except subprocess.TimeoutExpired:
            ok, why = False, "timed out"
        print("%s %s (%s)" % ("PASS" if ok else "FAIL", name, why))
        if not ok:
            print(log[-1500:])
        passed += ok
        failed += not ok
    print("%d passed, %d failed" % (passed, failed))
    return 0 if failed == 0 and passed > 20 else 1


if __name__ == "__main__":
    sys.exit(main())
