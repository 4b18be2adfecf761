"""Soak through the Blender add-on: 50 renders of scenes/interior.blend in one
headless Blender, the process's resident memory after each (issue 6).

  blender -b scenes/interior.blend --python bench/blender_soak.py -- --zip build/lantern-blender-addon.zip

Writes bench/results/blender_soak.md and blender_soak.png.
"""
import argparse
import os
import sys

import addon_utils
import bpy

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def rss_mib():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4096 / (1 << 20)


def main():
    argv = sys.argv[sys.argv.index("--") + 1:]
    ap = argparse.ArgumentParser()
    ap.add_argument("--zip", required=True)
    ap.add_argument("--renders", type=int, default=50)
    args = ap.parse_args(argv)
    bpy.ops.preferences.addon_install(filepath=args.zip, overwrite=True)
    addon_utils.enable("lantern", default_set=True)
    sc = bpy.context.scene
    sc.render.engine = "LANTERN"
    sc.render.resolution_percentage = 10
    sc.lantern.samples = 2
    rss = []
    for i in range(args.renders):
        sc.lantern.integrator = "photon" if i % 2 else "path"
        sc.lantern.seed = i
        bpy.ops.render.render()
        rss.append(rss_mib())
    sys.path.insert(0, os.path.join(ROOT, "bench"))
    import soak_report
    text = soak_report.write(
        "blender_soak", rss, "%d Lantern renders in one Blender (interior.blend)" % len(rss),
        "Blender's resident memory after it (MiB)", "Soak through the Blender add-on",
        "bench/blender_soak.py: scenes/interior.blend at 10% (96x54), 2 spp, path and photon alternating, in one "
        "headless Blender 3.4.1.")
    print(text, flush=True)
    os._exit(0)


main()
