#!/usr/bin/python3
"""Photon memory at equal error: standard photon map vs importance-driven
deposition (Keller & Wald Figures 1, 2, 4), in `photon.visualize` mode (the
maps' radiance estimate at the first diffuse hit, no gathering).

  bench/photon_memory.py [--scenes rooms-10x10 door-slit]

For several trajectory counts N, each mode renders 256x192 at 4 spp; the
table gives stored photons, their bytes and RMSE against the Cycles reference.
'photons for equal RMSE' interpolates the standard map's (stored, RMSE) curve
in log-log at each importance-driven point: how many stored photons the
standard map needs for the same error; the ratio is the memory saving
(target >= 20x on rooms-10x10). Also writes the top views of both maps
(Figure 1/2) and the caustic map on cornell-glass for q = 1, 1/2, 1/4
(Figure 3), and a plot. Prints the table last.
"""
import argparse
import json
import os
import re
import subprocess
import sys

import numpy as np
import OpenImageIO as oiio

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from benchlib import LANTERN, RESULTS, ROOT, TMP, cycles_reference, read_rgb, run  # noqa: E402


def reference(scene):
    return cycles_reference(scene)[0]


def visualize(scene, n, importance):
    out = os.path.join(TMP, "vis_%s_%d_%s.exr" % (scene, n, importance))
    text = run([LANTERN, "render", os.path.join(ROOT, "scenes", scene + ".gltf"), "-o", out, "--width", "256",
                "--height", "192", "--spp", "4", "--integrator", "photon", "-q", "--set", "photon.visualize=on",
                "--set", "photon.count=%d" % n, "--set", "photon.importance=" + importance])
    m = re.search(r"(\d+) global \+ (\d+) caustic stored \((\d+) B each", text)
    stored = int(m.group(1)) + int(m.group(2))
    return stored, stored * int(m.group(3)), read_rgb(out)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenes", nargs="+", default=["rooms-10x10", "door-slit"])
    ap.add_argument("--counts", nargs="+", type=int, default=[100000, 300000, 1000000, 3000000, 10000000])
    ap.add_argument("--table-only", action="store_true", help="rebuild the table from photon_memory.json")
    args = ap.parse_args()
    raw_path = os.path.join(RESULTS, "photon_memory.json")
    raw = json.load(open(raw_path)) if args.table_only else {}
    os.makedirs(RESULTS, exist_ok=True)
    os.makedirs(TMP, exist_ok=True)
    lines = ["# Photon memory at equal error: standard vs importance-driven deposition", "",
             "photon.visualize (maps' estimate at the first diffuse hit), 256x192, 4 spp, RMSE against the Cycles reference.", "",
             "| scene | deposition | trajectories N | stored photons | bytes | RMSE | standard map photons for equal RMSE | memory ratio |",
             "|---|---|---|---|---|---|---|---|"]
    for scene in args.scenes:
        curves = raw.get(scene, {})
        if not args.table_only:
            ref = reference(scene)
            for mode in ("off", "on"):
                for n in args.counts:
                    stored, nbytes, img = visualize(scene, n, mode)
                    rmse = float(np.sqrt(np.mean((img - ref) ** 2)))
                    curves.setdefault(mode, []).append((n, stored, nbytes, rmse))
                    print("%s importance=%s N=%d: stored %d, rmse %.5f" % (scene, mode, n, stored, rmse), flush=True)
            raw[scene] = curves
        std = sorted(curves["off"], key=lambda r: r[1])
        xs = np.log([r[1] for r in std])
        ys = np.log([r[3] for r in std])
        for mode in ("off", "on"):
            for n, stored, nbytes, rmse in curves[mode]:
                equal = ratio = "-"
                if mode == "on":
                    # standard RMSE falls with stored photons: find where it reaches this RMSE
                    # (np.interp wants increasing sample points: sort by RMSE)
                    order = np.argsort(ys)
                    ly = np.log(rmse)
                    if ys.min() <= ly <= ys.max():
                        need = float(np.exp(np.interp(ly, ys[order], xs[order])))
                        equal, ratio = "%d" % need, "%.1fx" % (need / stored)
                    elif ly < ys.min():
                        equal, ratio = "> %d (beyond the largest N)" % std[-1][1], "> %.1fx" % (std[-1][1] / stored)
                lines.append("| %s | %s | %d | %d | %.1f MiB | %.5f | %s | %s |" % (
                    scene, "importance" if mode == "on" else "standard", n, stored, nbytes / 2 ** 20, rmse, equal, ratio))
        plt.figure(figsize=(5, 3.6))
        for mode, label in (("off", "standard"), ("on", "importance-driven")):
            pts = sorted(curves[mode], key=lambda r: r[1])
            plt.loglog([p[1] for p in pts], [p[3] for p in pts], "o-", label=label)
        plt.xlabel("stored photons")
        plt.ylabel("RMSE (visualize) vs reference")
        plt.title(scene)
        plt.legend()
        plt.grid(True, which="both", alpha=0.3)
        plt.tight_layout()
        plt.savefig(os.path.join(RESULTS, "photon_memory_%s.png" % scene), dpi=110)
        plt.close()
        for mode in ("off", "on") if not args.table_only else ():
            run([LANTERN, "photons", os.path.join(ROOT, "scenes", scene + ".gltf"), "--top-view",
                 os.path.join(RESULTS, "topview_%s_importance_%s.png" % (scene, mode)), "--size", "600",
                 "--set", "photon.count=1000000", "--set", "photon.importance=" + mode])
    if not args.table_only:
        json.dump(raw, open(raw_path, "w"), indent=1)
    for q in ("1", "0.5", "0.25") if not args.table_only else ():
        run([LANTERN, "photons", os.path.join(ROOT, "scenes", "cornell-glass.gltf"), "--top-view",
             os.path.join(RESULTS, "caustic_q%s.png" % q), "--size", "400", "--set", "photon.importance=off",
             "--set", "photon.q=" + q, "--set", "photon.count=%d" % int(100000 / float(q))])
    text = "\n".join(lines) + "\n"
    with open(os.path.join(RESULTS, "photon_memory.md"), "w") as f:
        f.write(text)
    print()
    print(text)


if __name__ == "__main__":
    sys.exit(main())
