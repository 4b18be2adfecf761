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

import soak_report
from benchlib import ROOT, scene_path


def main():
    renders = int(sys.argv[1]) if len(sys.argv) > 1 else 200
    exe = os.path.join(ROOT, "build", "bin", "soak")
    out = subprocess.run([exe, scene_path("occluded-lights"), str(renders)], check=True, stdout=subprocess.PIPE,
                         text=True).stdout
    rows = list(csv.DictReader(io.StringIO(out)))
    rss = [float(r["rss_mib"]) for r in rows]
    text = soak_report.write(
        "soak", rss, "%d renders in one process (occluded-lights)" % len(rss), "resident memory after it (MiB)",
        "Soak: renders in one process through the C API",
        "bench/soak.cpp on occluded-lights, 64x48, 2 spp, photon.count 50000; each render makes and releases its "
        "own device, scene and renderer; path/photon alternate with photon-guided, power and bvh light selection.")
    print(text)


if __name__ == "__main__":
    sys.exit(main())
