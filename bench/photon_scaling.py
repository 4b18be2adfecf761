#!/usr/bin/python3
"""Photon tracing and kd-tree build time, and map memory, against the number
of trajectories N (1e5 .. 1e7), standard photon map on cornell-glass.
Writes bench/results/photon_scaling.md and photon_scaling.png; prints the table.
  bench/photon_scaling.py [--counts ...] [--scene cornell-glass]
"""
import argparse
import os
import re
import subprocess
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RESULTS = os.path.join(ROOT, "bench", "results")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scene", default="cornell-glass")
    ap.add_argument("--counts", nargs="+", type=int, default=[100000, 300000, 1000000, 3000000, 10000000])
    args = ap.parse_args()
    os.makedirs(RESULTS, exist_ok=True)
    rows = []
    for n in args.counts:
        q = subprocess.run([os.path.join(ROOT, "build", "bin", "lantern"), "render", os.path.join(ROOT, "scenes", args.scene + ".gltf"),
                            "-o", os.path.join(ROOT, "build", "scaling.exr"), "--width", "32", "--height", "24", "--spp", "1",
                            "--integrator", "photon", "--set", "photon.gather_rays=0", "--set", "photon.importance=off",
                            "--set", "photon.count=%d" % n], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        m = re.search(r"(\d+) global \+ (\d+) caustic stored \((\d+) B each, maps ([\d.]+) (MiB|GiB)\).*tracing ([\d.]+) s, kd-trees ([\d.]+) s", q.stdout)
        if not m:
            raise SystemExit(q.stdout)
        stored = int(m.group(1)) + int(m.group(2))
        mib = float(m.group(4)) * (1024 if m.group(5) == "GiB" else 1)
        rows.append((n, stored, mib, float(m.group(6)), float(m.group(7))))
        print(rows[-1], flush=True)
    lines = ["# Photon pass scaling (%s, standard photon map, all cores of this machine)" % args.scene, "",
             "| trajectories N | stored photons | maps MiB (incl. radiance cache) | tracing s | kd-tree build s | tracing Mtraj/s |",
             "|---|---|---|---|---|---|"]
    for n, stored, mib, tr, bu in rows:
        lines.append("| %d | %d | %.1f | %.3f | %.3f | %.2f |" % (n, stored, mib, tr, bu, n / tr * 1e-6))
    fig, ax = plt.subplots(1, 2, figsize=(8, 3.4))
    ax[0].loglog([r[0] for r in rows], [r[3] for r in rows], "o-", label="tracing")
    ax[0].loglog([r[0] for r in rows], [r[4] for r in rows], "s-", label="kd-tree build")
    ax[0].set_xlabel("trajectories N")
    ax[0].set_ylabel("seconds")
    ax[0].legend()
    ax[0].grid(True, which="both", alpha=0.3)
    ax[1].loglog([r[0] for r in rows], [r[2] for r in rows], "o-")
    ax[1].set_xlabel("trajectories N")
    ax[1].set_ylabel("photon maps MiB")
    ax[1].grid(True, which="both", alpha=0.3)
    plt.tight_layout()
    plt.savefig(os.path.join(RESULTS, "photon_scaling.png"), dpi=110)
    text = "\n".join(lines) + "\n"
    open(os.path.join(RESULTS, "photon_scaling.md"), "w").write(text)
    print()
    print(text)


if __name__ == "__main__":
    sys.exit(main())
