#!/usr/bin/python3
"""What the photons stored at the eps floor of deposition add to an image.

  bench/eps_photons.py [--scenes shop-hall occluded-lights ...] [--spp 64] [--seeds 3 4 5]

Importance-driven deposition (Keller-Wald 2.1) stores a photon with
probability p = min(1, f W) and power Phi / p. Below photon.eps, `clamp`
(the default) keeps p = eps, so such a photon carries up to 1/eps times its
power; `discard` drops it (biased). At one seed both modes trace the same
trajectories and draw the same numbers, so the two images differ exactly by
what the eps photons contribute: the difference's mean is the light they
carry (unbiasedly), its per-pixel RMS bounds the noise they add. Both are
printed against the image's own error against the reference, where the
scene has one, and the path tracer's image otherwise (--spp-path).

Writes bench/results/eps_photons.md and prints the table last.
"""
import argparse
import os
import sys

import numpy as np

from benchlib import LANTERN, RESULTS, ROOT, TMP, read_rgb, render_lantern, write_table  # noqa: E402


def reference(scene, spp_path, seed):
    ref_dir = os.path.join(ROOT, "scenes", "reference")
    a, b = (os.path.join(ref_dir, "%s.seed%d.exr" % (scene, s)) for s in (1, 2))
    if os.path.exists(a) and os.path.exists(b):
        return (read_rgb(a) + read_rgb(b)) / 2, "Cycles reference"
    out = os.path.join(TMP, "%s_eps_path.exr" % scene)
    render_lantern(scene, out, spp=spp_path, integrator="path", seed=seed)
    return read_rgb(out), "path, %d spp" % spp_path


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenes", nargs="+", default=["shop-hall", "occluded-lights", "rooms-10x10", "door-slit", "cornell-box"])
    ap.add_argument("--spp", type=int, default=64)
    ap.add_argument("--spp-path", type=int, default=1024)
    ap.add_argument("--seeds", nargs="+", type=int, default=[3, 4, 5])
    ap.add_argument("--binary", default=LANTERN, help="another build's lantern, to measure it the same way")
    ap.add_argument("--name", default="eps_photons")
    args = ap.parse_args()
    os.makedirs(TMP, exist_ok=True)
    os.makedirs(RESULTS, exist_ok=True)
    rows = []
    for scene in args.scenes:
        ref, ref_name = reference(scene, args.spp_path, 99)
        for seed in args.seeds:
            img = {}
            for mode in ("clamp", "discard"):
                out = os.path.join(TMP, "%s_eps_%s_%d.exr" % (scene, mode, seed))
                st = render_lantern(scene, out, spp=args.spp, integrator="photon", seed=seed,
                                    sets=["photon.eps_mode=" + mode], binary=args.binary)
                img[mode] = read_rgb(out)
                if mode == "clamp":
                    stored = st["global_photons"] + st["caustic_photons"]
            diff = img["clamp"] - img["discard"]
            share = diff.mean() / max(img["clamp"].mean(), 1e-30)
            rms = float(np.sqrt(np.mean(diff ** 2)))
            peak = float(np.abs(diff).mean(axis=2).max())
            rmse = float(np.sqrt(np.mean((img["clamp"] - ref) ** 2)))
            rows.append((scene, seed, stored, share, rms, peak, rmse, ref_name))
            print("%s seed %d: eps photons carry %.3f%% of the light, RMS %.5f, RMSE %.5f" % (scene, seed, 100 * share, rms, rmse),
                  flush=True)
    lines = ["# What photons stored at the eps floor add to the image", "",
             "256x192, photon integrator, %d spp, photon.eps 0.01 (the default); the same seed renders with photon.eps_mode "
             "clamp (default: kept with p = eps, up to 100x their power) and discard (dropped). The difference is exactly the "
             "eps photons' contribution: 'share' is the light they carry, 'RMS' and 'peak' its per-pixel size (RGB mean), "
             "against the clamp image's own RMSE. Binary: %s." % (args.spp, args.binary), "",
             "| scene | seed | stored photons | share of the light | RMS of their contribution | peak pixel | image RMSE | against | RMS / RMSE |",
             "|---|---|---|---|---|---|---|---|---|"]
    for scene, seed, stored, share, rms, peak, rmse, ref_name in rows:
        lines.append("| %s | %d | %d | %.3f%% | %.5f | %.4f | %.5f | %s | %.2f |" % (
            scene, seed, stored, 100 * share, rms, peak, rmse, ref_name, rms / rmse if rmse > 0 else float("nan")))
    write_table(args.name, lines)


if __name__ == "__main__":
    sys.exit(main())
