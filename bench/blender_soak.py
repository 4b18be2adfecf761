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
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    plt.figure(figsize=(5, 3.2))
    plt.plot(range(len(rss)), rss)
    plt.xlabel("render")
    plt.ylabel("Blender's resident memory after it (MiB)")
    plt.title("%d Lantern renders in one Blender (interior.blend)" % len(rss), fontsize=9)
    plt.ylim(bottom=0)
    plt.grid(alpha=0.3)
    plt.tight_layout()
    plt.savefig(os.path.join(ROOT, "bench", "results", "blender_soak.png"), dpi=110)
    tenth = max(1, len(rss) // 10)
    early, late = sum(rss[tenth:2 * tenth]) / tenth, sum(rss[-tenth:]) / tenth
    text = "\n".join([
        "# Soak through the Blender add-on", "",
        "bench/blender_soak.py: scenes/interior.blend at 10% (96x54), 2 spp, path and photon alternating, in one "
        "headless Blender 3.4.1.", "",
        "| renders | mean RSS, renders %d-%d | mean RSS, last %d | growth | max |" % (tenth, 2 * tenth - 1, tenth),
        "|---|---|---|---|---|",
        "| %d | %.1f MiB | %.1f MiB | %+.1f MiB | %.1f MiB |" % (len(rss), early, late, late - early, max(rss))]) + "\n"
    with open(os.path.join(ROOT, "bench", "results", "blender_soak.md"), "w") as f:
        f.write(text)
    print(text, flush=True)
    os._exit(0)


main()
