#!/usr/bin/python3
"""Scale (issue 6): time and peak memory of each phase for 10M triangles,
10,000 lights and 1e8 traced photons on this machine, with the smaller steps
on the way; what is past the limits is refused (tests/api MemoryBudget).

  bench/scale.py [--max-photons 1e8]

Writes bench/results/scale.md and scale.png.
"""
import argparse
import csv
import io
import os
import subprocess
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from benchlib import RESULTS, ROOT, TMP, render_lantern  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--max-photons", type=float, default=1e8)
    args = ap.parse_args()
    os.makedirs(TMP, exist_ok=True)
    rows = []  # (case, phase seconds dict, peak MiB)
    for n in (1e5, 1e6, 1e7):
        out = subprocess.run([os.path.join(ROOT, "build", "bin", "scale_mesh"), str(n)], check=True,
                             stdout=subprocess.PIPE, text=True).stdout
        r = next(csv.DictReader(io.StringIO(out)))
        rows.append(("%s triangles" % r["triangles"], {"scene commit (BVH)": float(r["commit_s"]),
                                                       "render 64x48 1 spp": float(r["render_s"])},
                     float(r["peak_mib"])))
        print(rows[-1], flush=True)
    scenes = os.path.join(ROOT, "build", "bench_scenes")
    subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "scenes", "generate.py"), "--scaling", scenes], check=True,
                   stdout=subprocess.DEVNULL)
    for lights in (100, 10000):
        st = render_lantern(os.path.join(scenes, "rooms-lights-%d.gltf" % lights), os.path.join(TMP, "scale.exr"),
                            spp=16)
        rows.append(("%d lights (path, photon-guided)" % lights,
                     {"light-id photons": st["preprocess_seconds"], "render 256x192 16 spp": st["render_seconds"]},
                     st["peak_memory_bytes"] / 2 ** 20))
        print(rows[-1], flush=True)
    n = 1e6
    while n <= args.max_photons * 1.001:
        st = render_lantern("cornell-glass", os.path.join(TMP, "scale.exr"), spp=1, width=128, height=96,
                            integrator="photon", sets=["photon.count=%d" % n])
        other = st["preprocess_seconds"] - st["photon_trace_seconds"] - st["photon_build_seconds"]
        rows.append(("%.0e photons (%d stored)" % (n, st["global_photons"] + st["caustic_photons"]),
                     {"photon tracing": st["photon_trace_seconds"], "kd-trees": st["photon_build_seconds"],
                      "importons + precomputed radiance": other, "render 128x96 1 spp": st["render_seconds"]},
                     st["peak_memory_bytes"] / 2 ** 20))
        print(rows[-1], flush=True)
        n *= 10
    lines = ["# Scale: time and peak memory per phase", "",
             "This 2-core machine; peak memory is the process's peak resident set. Past the limits (100000 x 100000 "
             "pixels, 1e10 photons) renders are refused at commit: tests/api/misuse_test.cpp MemoryBudget.", "",
             "| case | phase | seconds | peak memory |", "|---|---|---|---|"]
    for case, phases, peak in rows:
        for k, (phase, sec) in enumerate(phases.items()):
            lines.append("| %s | %s | %.3f | %s |" % (case if k == 0 else "", phase, sec, "%.0f MiB" % peak if k == 0 else ""))
    text = "\n".join(lines) + "\n"
    with open(os.path.join(RESULTS, "scale.md"), "w") as f:
        f.write(text)
    fig, ax = plt.subplots(1, 2, figsize=(10, 3.6))
    names = [r[0] for r in rows]
    bottom = [0.0] * len(rows)
    phases = sorted({p for r in rows for p in r[1]})
    for p in phases:
        vals = [r[1].get(p, 0.0) for r in rows]
        ax[0].barh(names, vals, left=bottom, label=p)
        bottom = [b + v for b, v in zip(bottom, vals)]
    ax[0].set_xscale("symlog", linthresh=0.1)
    ax[0].set_xlabel("seconds (stacked by phase)")
    ax[0].legend(fontsize=6)
    ax[0].tick_params(axis="y", labelsize=7)
    ax[1].barh(names, [r[2] for r in rows], color="gray")
    ax[1].set_xlabel("peak memory (MiB)")
    ax[1].tick_params(axis="y", labelsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(RESULTS, "scale.png"), dpi=110)
    print(text)


if __name__ == "__main__":
    sys.exit(main())
