#!/usr/bin/python3
"""Soak: 200 renders in one process through the C API (bench/soak.cpp), with
resident memory after each, plotted; on occluded-lights (100 lights, so the
light-id photons run) alternating path/photon and three light samplers.
Writes bench/results/soak.md and soak.png."""
import csv
import io
import os
import subprocess
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from benchlib import RESULTS, ROOT, scene_path  # noqa: E402


def main():
    renders = int(sys.argv[1]) if len(sys.argv) > 1 else 200
    exe = os.path.join(ROOT, "build", "bin", "soak")
    out = subprocess.run([exe, scene_path("occluded-lights"), str(renders)], check=True, stdout=subprocess.PIPE,
                         text=True).stdout
    rows = list(csv.DictReader(io.StringIO(out)))
    rss = [float(r["rss_mib"]) for r in rows]
    plt.figure(figsize=(5, 3.2))
    plt.plot(range(len(rss)), rss)
    plt.xlabel("render")
    plt.ylabel("resident memory after it (MiB)")
    plt.title("%d renders in one process (occluded-lights)" % len(rss), fontsize=9)
    plt.ylim(bottom=0)
    plt.grid(alpha=0.3)
    plt.tight_layout()
    plt.savefig(os.path.join(RESULTS, "soak.png"), dpi=110)
    tenth = max(1, len(rss) // 10)
    early, late = sum(rss[tenth:2 * tenth]) / tenth, sum(rss[-tenth:]) / tenth
    text = "\n".join([
        "# Soak: renders in one process through the C API", "",
        "bench/soak.cpp on occluded-lights, 64x48, 2 spp, photon.count 50000; each render makes and releases its "
        "own device, scene and renderer; path/photon alternate with photon-guided, power and bvh light selection.", "",
        "| renders | RSS after render %d | mean RSS, renders %d-%d | mean RSS, last %d | growth | max |" % (
            tenth, tenth, 2 * tenth - 1, tenth),
        "|---|---|---|---|---|---|",
        "| %d | %.1f MiB | %.1f MiB | %.1f MiB | %+.1f MiB | %.1f MiB |" % (len(rss), rss[tenth], early, late, late - early,
                                                                        max(rss))]) + "\n"
    with open(os.path.join(RESULTS, "soak.md"), "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    sys.exit(main())
