#!/usr/bin/python3
"""Cost per shading point against the number of lights (issue 4).

  bench/light_scaling.py [--counts 10 100 1000 10000] [--spp 16] [--runs 5]

rooms-lights-N (scenes/generate.py --scaling): the rooms-10x10 building, the
camera's room keeps 4 lamps and the other N - 4 hang in rooms that share no
door with it, so what the camera sees is lit the same at every N. Direct
light only (path.max_depth=1), 256x192, default light.shadow_rays. The cost
per shading point is render seconds (pixels only; the light-id photons are
the preprocess, reported apart) / shading points, best of 5 runs.

Writes bench/results/light_scaling.md and light_scaling.png.
"""
import argparse
import os
import subprocess
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from benchlib import RESULTS, ROOT, TMP, render_lantern  # noqa: E402

SAMPLERS = ["uniform", "power", "bvh", "photon", "photon-guided"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--counts", nargs="+", type=int, default=[10, 100, 1000, 10000])
    ap.add_argument("--spp", type=int, default=16)
    ap.add_argument("--runs", type=int, default=5, help="runs per point; the fastest counts (this machine is shared)")
    args = ap.parse_args()
    scenes = os.path.join(ROOT, "build", "bench_scenes")
    os.makedirs(scenes, exist_ok=True)
    os.makedirs(TMP, exist_ok=True)
    subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "scenes", "generate.py"), "--scaling", scenes], check=True,
                   stdout=subprocess.DEVNULL)
    cost = {s: [] for s in SAMPLERS}
    rows = []
    for n in args.counts:
        path = os.path.join(scenes, "rooms-lights-%d.gltf" % n)
        for s in SAMPLERS:
            best = None
            for _ in range(args.runs):
                st = render_lantern(path, os.path.join(TMP, "scaling.exr"), spp=args.spp,
                                    sets=["path.max_depth=1", "light.sampler=" + s])
                ns = 1e9 * st["render_seconds"] / max(1, st["shading_points"])
                if best is None or ns < best[0]:
                    best = (ns, st)
            ns, st = best
            cost[s].append(ns)
            rows.append((n, s, ns, st["preprocess_seconds"], st["average_lights_on"], st["shading_points"]))
            print("%d lights, %s: %.0f ns per shading point, preprocess %.2f s" % (n, s, ns, st["preprocess_seconds"]),
                  flush=True)
    plt.figure(figsize=(5, 3.6))
    for s in SAMPLERS:
        plt.semilogx(args.counts, cost[s], "o-", label=s)
    plt.xlabel("lights in the scene")
    plt.ylabel("ns per shading point (2 threads)")
    plt.title("Direct light cost against the number of lights", fontsize=9)
    plt.legend(fontsize=8)
    plt.grid(True, which="both", alpha=0.3)
    plt.ylim(bottom=0)
    plt.tight_layout()
    plt.savefig(os.path.join(RESULTS, "light_scaling.png"), dpi=110)
    plt.close()
    lines = ["# Cost per shading point against the number of lights", "",
             "rooms-lights-N, direct light only, 256x192, %d spp, default light.shadow_rays, best of %d; "
             "render seconds / shading points on this 2-core machine (the light-id photons are preprocess)." % (args.spp, args.runs),
             "", "| lights | sampler | ns / shading point | x cost at %d lights | preprocess s | mean L_on |" % args.counts[0],
             "|---|---|---|---|---|---|"]
    for n, s, ns, pre, lon, _ in rows:
        lines.append("| %d | %s | %.0f | %.2fx | %.2f | %s |" % (n, s, ns, ns / cost[s][0], pre,
                                                             "%.2f" % lon if s.startswith("photon") else "-"))
    text = "\n".join(lines) + "\n"
    with open(os.path.join(RESULTS, "light_scaling.md"), "w") as f:
        f.write(text)
    print()
    print(text)


if __name__ == "__main__":
    sys.exit(main())
