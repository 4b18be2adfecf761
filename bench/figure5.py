#!/usr/bin/python3
"""Keller & Wald's Figure 5 reproduced: equal-time images without light-id
sampling (power), with unbiased and with biased light-id sampling.

  bench/figure5.py [--scene occluded-lights] [--seconds 4] [--integrator path]

Global illumination (`path` by default, the faster of Lantern's two on
these scenes), 256x192, seed 3, the same time for all three;
RMSE against the committed Cycles reference in each caption. Writes
bench/results/figure5_<scene>.png (tone-mapped: linear x exposure, clipped,
sRGB) and prints the errors.
"""
import argparse
import os
import sys

import numpy as np

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from benchlib import RESULTS, TMP, cycles_reference, read_rgb, render_lantern  # noqa: E402

VARIANTS = [("without light ids (power)", ["light.sampler=power"]),
            ("light ids, unbiased", ["light.sampler=photon-guided"]),
            ("light ids, biased", ["light.sampler=photon-guided", "light.biased=on"])]


def srgb(x):
    x = np.clip(x, 0, 1)
    return np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1 / 2.4) - 0.055)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scene", default="occluded-lights")
    ap.add_argument("--seconds", type=float, default=4)
    ap.add_argument("--exposure", type=float, default=4)
    ap.add_argument("--integrator", default="path")
    args = ap.parse_args()
    os.makedirs(TMP, exist_ok=True)
    ref, _ = cycles_reference(args.scene)
    fig, axes = plt.subplots(1, 4, figsize=(13, 2.9))
    for ax, (title, sets) in zip(axes, VARIANTS):
        out = os.path.join(TMP, "fig5_%s_%s.exr" % (args.scene, sets[-1].replace("=", "_")))
        st = render_lantern(args.scene, out, seconds=args.seconds, integrator=args.integrator, sets=sets)
        img = read_rgb(out)
        rmse = float(np.sqrt(np.mean((img - ref) ** 2)))
        print("%s: RMSE %.5f, %d spp, mean %.4f (reference %.4f)" % (title, rmse, st["spp_done"], img.mean(), ref.mean()))
        ax.imshow(srgb(img * args.exposure))
        ax.set_title("%s\n%d spp, RMSE %.4f" % (title, st["spp_done"], rmse), fontsize=8)
        ax.axis("off")
    axes[3].imshow(srgb(ref * args.exposure))
    axes[3].set_title("Cycles reference\n(two renders, make_references.sh)", fontsize=8)
    axes[3].axis("off")
    fig.suptitle("%s, %g s each (%s integrator)" % (args.scene, args.seconds, args.integrator), fontsize=9)
    fig.tight_layout()
    path = os.path.join(RESULTS, "figure5_%s.png" % args.scene)
    fig.savefig(path, dpi=110)
    print("wrote", path)


if __name__ == "__main__":
    sys.exit(main())
