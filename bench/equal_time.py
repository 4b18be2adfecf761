#!/usr/bin/python3
"""Equal-time error against the Cycles reference: Lantern vs Blender Cycles.

  bench/equal_time.py [--scenes cornell-box cornell-glass] [--budgets 1 2 4 8]
                      [--integrators path] [--seeds 3 4 5]

Both renderers get the same render time (Lantern's --time, Cycles'
cycles.time_limit) at 256x192 on this machine, in one run, seed 3 unless
--seeds says otherwise (the references used seeds 1 and 2, so errors and
reference noise are independent). With several seeds each renderer renders
once per seed, the table has a row per seed, and a second table compares the
renderers by their MSE averaged over the seeds: a single run's ratio moves by
10-15% with the seed and with this machine's speed from minute to minute. Start-up and scene load are excluded from the budget and
reported apart. Errors are measured against the mean of the two committed
reference renders (scenes/reference/<scene>.seed{1,2}.exr); the reference's
own noise (half the RMS of their difference) is printed beside them.

Writes bench/results/<name>.md, equal_time_<scene>.png (convergence)
and error_<scene>.png (false-colour error at the largest budget); prints the
table last.
"""
import argparse
import os
import sys

import numpy as np

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from benchlib import RESULTS, ROOT, TMP, cycles_reference, cycles_version, read_rgb, render_cycles, render_lantern, write_table  # noqa: E402


# Where each scene's caustic lives (pixel boxes x0, x1, y0, y1 at 256x192),
# chosen by looking at the references: under the glass sphere in
# cornell-glass; the floor on the camera side of the sphere in
# indirect-caustic (light reaches it only through the glass from the lit wall).
CAUSTIC_REGION = {"cornell-glass": (135, 195, 158, 186), "indirect-caustic": (100, 160, 105, 140)}


def region_mse(img, ref, scene):
    if scene not in CAUSTIC_REGION:
        return float("nan")
    x0, x1, y0, y1 = CAUSTIC_REGION[scene]
    return float(np.mean((img[y0:y1, x0:x1] - ref[y0:y1, x0:x1]) ** 2))


def region_ref_noise(scene):
    """The reference's own noise MSE in the caustic region: the MSE of half the
    two references' difference, which is what the noise of their mean adds
    (in expectation) to every error measured against it there."""
    if scene not in CAUSTIC_REGION:
        return float("nan")
    a = read_rgb(os.path.join(ROOT, "scenes", "reference", scene + ".seed1.exr"))
    b = read_rgb(os.path.join(ROOT, "scenes", "reference", scene + ".seed2.exr"))
    x0, x1, y0, y1 = CAUSTIC_REGION[scene]
    return float(np.mean(((a - b)[y0:y1, x0:x1] / 2) ** 2))


def less_ref_noise(cycles_mse, mse, noise_mse):
    """Cycles' MSE over this one's, the reference's own noise MSE taken out of both."""
    return "-" if mse <= noise_mse else "%.1fx" % ((cycles_mse - noise_mse) / (mse - noise_mse))


def errors(img, ref):
    rmse = float(np.sqrt(np.mean((img - ref) ** 2)))
    rel = float(np.mean((img - ref) ** 2 / (ref ** 2 + 0.01)))
    return rmse, rel


def false_colour(err, path, title, vmax):
    plt.figure(figsize=(4, 3.3))
    plt.imshow(err, cmap="inferno", vmin=0, vmax=vmax)
    plt.colorbar(fraction=0.046, pad=0.04)
    plt.title(title, fontsize=8)
    plt.axis("off")
    plt.tight_layout()
    plt.savefig(path, dpi=110)
    plt.close()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenes", nargs="+", default=["cornell-box", "cornell-glass"])
    ap.add_argument("--budgets", nargs="+", type=float, default=[1, 2, 4, 8])
    ap.add_argument("--integrators", nargs="+", default=["path"])
    ap.add_argument("--name", default="equal_time", help="results file name (without .md)")
    ap.add_argument("--set", dest="sets", action="append", default=[], help="renderer parameter for Lantern, name=value")
    ap.add_argument("--seeds", nargs="+", type=int, default=[3], help="one render per renderer and seed (not 1 or 2: the references')")
    args = ap.parse_args()
    os.makedirs(RESULTS, exist_ok=True)
    tmp = TMP
    os.makedirs(tmp, exist_ok=True)
    rows = []
    for scene in args.scenes:
        ref, ref_noise = cycles_reference(scene)
        curves = {}
        last = {}
        for budget in args.budgets:
            for seed in args.seeds:
                for name in args.integrators + ["cycles"]:
                    out = os.path.join(tmp, "%s_%s_%g_seed%d.exr" % (scene, name, budget, seed))
                    if name == "cycles":
                        render, wall = render_cycles(scene, out, budget, seed=seed)
                        spp = -1  # Cycles records only the requested count, not what a time limit reached
                    else:
                        st = render_lantern(scene, out, seconds=budget, integrator=name, sets=args.sets, seed=seed)
                        render, spp, wall = st["preprocess_seconds"] + st["render_seconds"], st["spp_done"], st["wall"]
                    img = read_rgb(out)
                    rmse, rel = errors(img, ref)
                    if seed == args.seeds[0]:  # the plots show the first seed
                        curves.setdefault(name, []).append((render, rmse))
                        last[name] = img
                    rows.append((scene, budget, name, render, wall - render, spp, rmse, rel, ref_noise,
                                 region_mse(img, ref, scene), seed, float(img.mean() / ref.mean())))
                    print("%s %gs seed %d %s: rmse %.5f relMSE %.5f spp %d" % (scene, budget, seed, name, rmse, rel, spp),
                          flush=True)
        plt.figure(figsize=(5, 3.6))
        for name, pts in curves.items():
            t, e = zip(*pts)
            plt.loglog(t, e, "o-", label="Lantern " + name if name != "cycles" else "Cycles " + cycles_version())
        plt.axhline(ref_noise, color="gray", ls=":", label="reference noise")
        plt.xlabel("render seconds")
        plt.ylabel("RMSE vs reference")
        plt.title(scene + ", 256x192, equal time")
        plt.legend(fontsize=8)
        plt.grid(True, which="both", alpha=0.3)
        plt.tight_layout()
        plt.savefig(os.path.join(RESULTS, "equal_time_%s.png" % scene), dpi=110)
        plt.close()
        vmax = max(float(np.percentile(np.abs(img - ref).mean(axis=2), 99)) for img in last.values())
        for name, img in last.items():
            false_colour(np.abs(img - ref).mean(axis=2), os.path.join(RESULTS, "error_%s_%s.png" % (scene, name)),
                         "%s %s |error| at %gs" % (scene, name, args.budgets[-1]), vmax)

    lines = ["# Equal-time error against the Cycles reference", "",
             "256x192, seed%s %s, both renderers on all cores of this machine in one run; Cycles is Blender %s's. " % (
                 "s" if len(args.seeds) > 1 else "", ", ".join(map(str, args.seeds)), cycles_version()) +
             "Error against the mean of two Cycles references (seeds 1, 2); 'ref noise' is that reference's own RMS noise. "
             "'overhead' is start-up and scene load outside the render budget. "
             "'Cycles MSE / this, less ref noise' takes the reference's own noise MSE (ref noise squared) out of both "
             "renderers' MSE before the ratio, as the last column does in the caustic region (%s): each error against the "
             "reference holds it in expectation, and where it is half of the error it hides how far apart the renderers are. "
             "The last column takes the reference's own noise MSE in the caustic region out of both "
             "renderers' caustic MSE before the ratio: each error against the reference holds it "
             "in expectation, and it hides how far apart the renderers are." % (
                 ", ".join("%s %.6f" % (sc, region_ref_noise(sc)) for sc in args.scenes if sc in CAUSTIC_REGION) or "none here"), "",
             "| scene | budget s | seed | renderer | render s | overhead s | spp | RMSE | relMSE | mean / ref mean | ref noise | RMSE / Cycles RMSE | Cycles MSE / this | Cycles MSE / this, less ref noise | caustic-region MSE | Cycles / this caustic MSE | same, less ref noise |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    cyc = {(r[0], r[1], r[10]): r[6] for r in rows if r[2] == "cycles"}
    cyc_region = {(r[0], r[1], r[10]): r[9] for r in rows if r[2] == "cycles"}
    for r in rows:
        ratio = r[6] / cyc[(r[0], r[1], r[10])]
        region = "-" if np.isnan(r[9]) else "%.6f" % r[9]
        region_ratio = "-" if np.isnan(r[9]) else "%.1fx" % (cyc_region[(r[0], r[1], r[10])] / r[9])
        noise = region_ref_noise(r[0])
        less_noise = "-" if np.isnan(r[9]) or r[9] <= noise else "%.1fx" % (
            (cyc_region[(r[0], r[1], r[10])] - noise) / (r[9] - noise))
        spp = str(r[5]) if r[5] >= 0 else "-"
        lines.append("| %s | %g | %d | %s | %.2f | %.2f | %s | %.5f | %.5f | %.4f | %.5f | %.2f | %.1fx | %s | %s | %s | %s |" % (
            r[0], r[1], r[10], r[2], r[3], r[4], spp, r[6], r[7], r[11], r[8], ratio, 1 / ratio ** 2,
            less_ref_noise(cyc[(r[0], r[1], r[10])] ** 2, r[6] ** 2, r[8] ** 2), region, region_ratio, less_noise))
    if len(args.seeds) > 1:
        lines += ["", "Over the %d seeds: RMSE from the MSE averaged over the seeds, and the range of the per-seed ratios." % len(args.seeds), "",
                  "| scene | budget s | renderer | mean spp | RMSE | mean / ref mean | RMSE / Cycles RMSE | per-seed ratios | Cycles MSE / this, less ref noise | caustic-region MSE | Cycles / this caustic MSE | same, less ref noise |",
                  "|---|---|---|---|---|---|---|---|---|---|---|---|"]
        groups = {}
        for r in rows:
            groups.setdefault((r[0], r[1], r[2]), []).append(r)
        for (scene, budget, name), rs in groups.items():
            rmse = np.sqrt(np.mean([r[6] ** 2 for r in rs]))
            cycles_rmse = np.sqrt(np.mean([cyc[(scene, budget, r[10])] ** 2 for r in rs]))
            per_seed = [r[6] / cyc[(scene, budget, r[10])] for r in rs]
            spp = "-" if rs[0][5] < 0 else "%.0f" % np.mean([r[5] for r in rs])
            region, region_ratio, less_noise = "-", "-", "-"
            if not np.isnan(rs[0][9]):
                mse = np.mean([r[9] for r in rs])
                cycles_mse = np.mean([cyc_region[(scene, budget, r[10])] for r in rs])
                noise = region_ref_noise(scene)
                region, region_ratio = "%.6f" % mse, "%.1fx" % (cycles_mse / mse)
                if mse > noise:
                    less_noise = "%.1fx" % ((cycles_mse - noise) / (mse - noise))
            lines.append("| %s | %g | %s | %s | %.5f | %.4f | %.2f | %.2f-%.2f | %s | %s | %s | %s |" % (
                scene, budget, name, spp, rmse, np.mean([r[11] for r in rs]), rmse / cycles_rmse, min(per_seed), max(per_seed),
                less_ref_noise(cycles_rmse ** 2, rmse ** 2, rs[0][8] ** 2), region, region_ratio, less_noise))
    write_table(args.name, lines)


if __name__ == "__main__":
    sys.exit(main())
