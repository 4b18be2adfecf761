#!/usr/bin/python3
"""Texture filtering (issue 7): error against the converged image and render
time, with texture.filter on (OIIO TextureSystem reads the MIP level a
pixel's footprint covers) and off (full resolution, bilinear, as Cycles), on
checker-horizon, where hundreds of checks fall into one distant pixel.

The reference is the unfiltered render at many samples: the exact average of
the texture over each pixel (the box filter), which filtering approaches only
as its footprint narrows with the sample count (max(1/8, 1/sqrt(spp))
pixels). A second table renders the same floor with one large texture
(a 4096 x 4096 PNG file): load and pyramid time, render time and memory.
Writes bench/results/texture_filter.md and texture_filter.png.

    /usr/bin/python3 bench/texture_filter.py [--ref-spp 1024] [--large 4096]
"""
import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchlib  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scene", default="checker-horizon")
    ap.add_argument("--spp", type=int, nargs="+", default=[1, 4, 16, 64])
    ap.add_argument("--ref-spp", type=int, default=1024)
    ap.add_argument("--width", type=int, default=320)
    ap.add_argument("--height", type=int, default=240)
    ap.add_argument("--large", type=int, default=4096, help="edge of the large texture (0: skip)")
    args = ap.parse_args()
    os.makedirs(benchlib.TMP, exist_ok=True)
    size = dict(width=args.width, height=args.height)

    ref_path = os.path.join(benchlib.TMP, "texfilter_ref.exr")
    benchlib.render_lantern(args.scene, ref_path, spp=args.ref_spp, sets=["texture.filter=0"], seed=99, **size)
    ref = benchlib.read_rgb(ref_path)

    rows, images = [], {}
    for spp in args.spp:
        for filt in (0, 1):
            out = os.path.join(benchlib.TMP, "texfilter_%d_%d.exr" % (spp, filt))
            st = benchlib.render_lantern(args.scene, out, spp=spp, sets=["texture.filter=%d" % filt], seed=3, **size)
            img = benchlib.read_rgb(out)
            rmse = float(np.sqrt(np.mean((img - ref) ** 2)))
            bias = float(np.mean(img) / np.mean(ref) - 1)
            rows.append((spp, filt, st["render_seconds"], rmse, bias))
            images[(spp, filt)] = img
            print("spp %4d filter %d: render %.2f s, RMSE %.5f, mean %+.2f%%" % (spp, filt, st["render_seconds"], rmse, 100 * bias))

    md = os.path.join(benchlib.RESULTS, "texture_filter.md")
    with open(md, "w") as f:
        f.write("# Texture filtering: OIIO TextureSystem MIP lookups vs full-resolution bilinear\n\n")
        f.write("`bench/texture_filter.py` on `%s`, %d x %d, path integrator, seed 3; reference: `texture.filter=0` "
                "at %d spp (seed 99). RMSE over all pixels (linear radiance); mean: the image mean against the reference's. "
                "This machine's render times drift by about 10%%.\n\n" % (args.scene, args.width, args.height, args.ref_spp))
        f.write("| spp | footprint (pixels) | render s, filter off | render s, filter on | RMSE off | RMSE on | off / on | mean off | mean on |\n")
        f.write("|---|---|---|---|---|---|---|---|---|\n")
        for spp in args.spp:
            off = next(r for r in rows if r[0] == spp and r[1] == 0)
            on = next(r for r in rows if r[0] == spp and r[1] == 1)
            f.write("| %d | %.3g | %.2f | %.2f | %.5f | %.5f | %.2fx | %+.2f%% | %+.2f%% |\n"
                    % (spp, max(0.125, 1 / np.sqrt(spp)), off[2], on[2], off[3], on[3], off[3] / on[3], 100 * off[4], 100 * on[4]))
        f.write("\n![1 spp without and with filtering, and the reference](texture_filter.png)\n")
        if args.large:
            f.write(large_texture_table(args))
    print("wrote", md)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    show = lambda x: np.clip(x, 0, 1) ** (1 / 2.2)
    panels = [(images[(args.spp[0], 0)], "%d spp, filter off (as Cycles)" % args.spp[0]),
              (images[(args.spp[0], 1)], "%d spp, filter on (MIP)" % args.spp[0]),
              (ref, "reference, %d spp" % args.ref_spp)]
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.2))
    for ax, (img, title) in zip(axes, panels):
        ax.imshow(show(img), interpolation="nearest")
        ax.set_title(title)
        ax.axis("off")
    fig.tight_layout()
    png = os.path.join(benchlib.RESULTS, "texture_filter.png")
    fig.savefig(png, dpi=80)
    print("wrote", png)


def large_texture_table(args):
    """The floor with one n x n PNG (random texels, 32-texel checks darkened):
    what a large texture costs to load, build and read."""
    import OpenImageIO as oiio
    n = args.large
    png = os.path.join(benchlib.TMP, "large_%d.png" % n)
    if not os.path.exists(png):
        rng = np.random.default_rng(1)
        img = (rng.random((n, n, 3)) * 255).astype(np.uint8)
        y, x = np.mgrid[0:n, 0:n]
        img[((x // 32 + y // 32) % 2) == 0] //= 4
        out = oiio.ImageOutput.create(png)
        out.open(png, oiio.ImageSpec(n, n, 3, oiio.UINT8))
        out.write_image(img)
        out.close()
    with open(benchlib.scene_path(args.scene)) as f:
        doc = json.load(f)
    doc["images"] = [{"uri": os.path.basename(png)}]
    gltf = os.path.join(benchlib.TMP, "large_%d.gltf" % n)
    with open(gltf, "w") as f:
        json.dump(doc, f)
    text = ("\n## One %d x %d texture\n\nThe same floor with a %d x %d PNG (%.0f MB on disk), 640 x 480, 16 spp, path. "
            "Load: the command's wall time less preprocess and render (PNG decoding, level 0, the BVH); preprocess: "
            "the coarser MIP levels (built by the first render that filters) and the light-id photons. "
            "Peak memory: the process's, as the statistics report it.\n\n" % (n, n, n, n, os.path.getsize(png) / 1e6))
    text += "| texture.filter | load s | preprocess s | render s | scene MiB | peak memory MiB |\n|---|---|---|---|---|---|\n"
    for filt in (0, 1):
        out = os.path.join(benchlib.TMP, "large_%d_%d.exr" % (n, filt))
        st = benchlib.render_lantern(gltf, out, spp=16, sets=["texture.filter=%d" % filt], width=640, height=480)
        load = st["wall"] - st["render_seconds"] - st["preprocess_seconds"]
        text += "| %s | %.2f | %.2f | %.2f | %.0f | %.0f |\n" % ("on" if filt else "off", load, st["preprocess_seconds"], st["render_seconds"],
                                                      st["scene_bytes"] / 2**20, st["peak_memory_bytes"] / 2**20)
        print("large texture, filter %d: load %.2f s, render %.2f s, peak %.0f MiB" % (filt, load, st["render_seconds"], st["peak_memory_bytes"] / 2**20))
    return text


if __name__ == "__main__":
    main()
