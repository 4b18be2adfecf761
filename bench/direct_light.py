#!/usr/bin/python3
"""Direct light from many lights at equal time (Keller & Wald 3; issue 4).

  bench/direct_light.py [--scenes occluded-lights rooms-10x10 rooms-1000]
                        [--budgets 2 4 8]

Direct light only (Lantern path.max_depth=1, Cycles max_bounces=0), 256x192,
seed 3, every light.sampler with the same light.shadow_rays (the default),
and Cycles 3.4 with the same render time; Lantern's budget includes its
preprocess (the light-id photons). Errors are MSE against a reference
rendered once by Lantern (photon-guided, 16 shadow rays, 1024 spp, seed 101,
cached in build/bench_refs/); the table also gives Cycles' mean against it, as
an independent check of that reference. Pixels where the camera sees a lamp
(and 2 px around) are left out of the MSE: that is emission, not direct light,
and its noise is the pixel filter's, the same for every sampler.

Writes bench/results/direct_light.md and direct_light_<scene>.png.
"""
import argparse
import os
import sys

import numpy as np

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from benchlib import RESULTS, ROOT, TMP, read_rgb, render_cycles, render_lantern  # noqa: E402

SAMPLERS = ["uniform", "power", "bvh", "photon", "photon-guided"]
DIRECT = ["path.max_depth=1"]


def reference(scene):
    path = os.path.join(ROOT, "build", "bench_refs", "direct_%s.exr" % scene)
    if not os.path.exists(path):
        os.makedirs(os.path.dirname(path), exist_ok=True)
        print("rendering the reference for %s (a few minutes)" % scene, flush=True)
        render_lantern(scene, path, spp=1024, seed=101,
                       sets=DIRECT + ["light.sampler=photon-guided", "light.shadow_rays=16", "light.photons=1000000"])
    return read_rgb(path)


def lamp_mask(ref):
    """True where the MSE counts: not a lamp seen by the camera, nor 2 px around one."""
    bright = ref.max(axis=2) >= 1.0
    grown = bright.copy()
    for dy in range(-2, 3):
        for dx in range(-2, 3):
            grown |= np.roll(np.roll(bright, dy, 0), dx, 1)
    return ~grown


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenes", nargs="+", default=["occluded-lights", "rooms-10x10", "rooms-1000"])
    ap.add_argument("--budgets", nargs="+", type=float, default=[2, 4, 8])
    args = ap.parse_args()
    os.makedirs(RESULTS, exist_ok=True)
    os.makedirs(TMP, exist_ok=True)
    rows = []
    for scene in args.scenes:
        ref = reference(scene)
        mask = lamp_mask(ref)
        curves = {}
        for budget in args.budgets:
            for name in SAMPLERS + ["cycles"]:
                out = os.path.join(TMP, "direct_%s_%s_%g.exr" % (scene, name, budget))
                if name == "cycles":
                    seconds, _ = render_cycles(scene, out, budget, max_bounces=0)
                    spp, lights_on = "-", "-"
                else:
                    st = render_lantern(scene, out, seconds=budget, sets=DIRECT + ["light.sampler=" + name])
                    seconds = st["preprocess_seconds"] + st["render_seconds"]
                    spp = str(st["spp_done"])
                    lights_on = "%.2f" % st["average_lights_on"] if name.startswith("photon") else "-"
                img = read_rgb(out)
                mse = float(np.mean(((img - ref) ** 2)[mask]))
                mean_ratio = float(img[mask].mean() / ref[mask].mean())
                curves.setdefault(name, []).append((seconds, mse))
                rows.append(dict(scene=scene, budget=budget, name=name, seconds=seconds, spp=spp, mse=mse,
                                 mean=mean_ratio, lights_on=lights_on))
                print("%s %gs %s: MSE %.3g, mean/ref %.4f, spp %s" % (scene, budget, name, mse, mean_ratio, spp),
                      flush=True)
        plt.figure(figsize=(5, 3.6))
        for name, pts in curves.items():
            t, e = zip(*pts)
            plt.loglog(t, e, "o-", label=("Lantern " + name) if name != "cycles" else "Cycles 3.4")
        plt.xlabel("seconds (Lantern: preprocess + render)")
        plt.ylabel("MSE vs reference (lamps masked)")
        plt.title("%s, direct light only, 256x192" % scene, fontsize=9)
        plt.legend(fontsize=7)
        plt.grid(True, which="both", alpha=0.3)
        plt.tight_layout()
        plt.savefig(os.path.join(RESULTS, "direct_light_%s.png" % scene), dpi=110)
        plt.close()

    by = {(r["scene"], r["budget"], r["name"]): r for r in rows}
    lines = ["# Direct light from many lights at equal time", "",
             "Direct light only, 256x192, seed 3, light.shadow_rays at its default for every sampler; "
             "Cycles 3.4 (max_bounces 0) with the same time limit. MSE against Lantern's photon-guided "
             "reference (16 shadow rays, 1024 spp), lamp pixels masked; 'mean/ref' checks the reference "
             "against Cycles. 'L_on' is the mean number of lights the photons found per shading point.", "",
             "| scene | budget s | sampler | seconds | spp | L_on | MSE | mean/ref | power / this | bvh / this | Cycles / this |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        k = (r["scene"], r["budget"])
        lines.append("| %s | %g | %s | %.2f | %s | %s | %.3g | %.4f | %.1fx | %.1fx | %.1fx |" % (
            r["scene"], r["budget"], r["name"], r["seconds"], r["spp"], r["lights_on"], r["mse"], r["mean"],
            by[k + ("power",)]["mse"] / r["mse"], by[k + ("bvh",)]["mse"] / r["mse"],
            by[k + ("cycles",)]["mse"] / r["mse"]))
    text = "\n".join(lines) + "\n"
    with open(os.path.join(RESULTS, "direct_light.md"), "w") as f:
        f.write(text)
    print()
    print(text)


if __name__ == "__main__":
    sys.exit(main())
