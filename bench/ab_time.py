#!/usr/bin/python3
"""Render time of this build against another build of Lantern, same scenes,
same settings, alternating, in one run.

  bench/ab_time.py --baseline OTHER/build/bin/lantern [--scenes cornell-box cornell-glass]
                   [--spp 64] [--runs 3] [--set name=value ...] [--name ab_time]

For a change that should cost nothing (or a named few percent), the two
binaries render each scene in turn, `--runs` times, so that the machine's
drift from minute to minute falls on both. Prints the preprocess and render
seconds of each run, and the ratio of the medians. Writes
bench/results/<name>.md and prints the table last.
"""
import argparse
import os
import statistics
import sys

from benchlib import LANTERN, TMP, render_lantern, write_table  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--baseline", required=True, help="the other build's lantern binary")
    ap.add_argument("--scenes", nargs="+", default=["cornell-box", "cornell-glass"])
    ap.add_argument("--spp", type=int, default=64)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--set", dest="sets", action="append", default=[])
    ap.add_argument("--integrator", default="photon")
    ap.add_argument("--name", default="ab_time")
    ap.add_argument("--label", default="this build", help="what the run compares, for the table's header")
    args = ap.parse_args()
    os.makedirs(TMP, exist_ok=True)
    rows = []
    for scene in args.scenes:
        times = {"baseline": [], "this": []}
        for i in range(args.runs):
            for who, binary in (("baseline", args.baseline), ("this", LANTERN)):
                st = render_lantern(scene, os.path.join(TMP, "ab_%s_%s.exr" % (scene, who)), spp=args.spp,
                                    integrator=args.integrator, sets=args.sets, binary=binary)
                times[who].append((st["preprocess_seconds"], st["render_seconds"]))
                print("%s %s run %d: preprocess %.3f s, render %.3f s" % (scene, who, i, st["preprocess_seconds"],
                                                                            st["render_seconds"]), flush=True)
        med = {w: (statistics.median(p for p, _ in t), statistics.median(r for _, r in t)) for w, t in times.items()}
        rows.append((scene, med["baseline"], med["this"], times))
    lines = ["# Render time: %s against a baseline build" % args.label, "",
             "256x192, %d spp, seed 3, integrator %s (%s), both binaries alternating, %d runs each, medians; all cores of "
             "this machine." % (args.spp, args.integrator, " ".join(args.sets) or "defaults", args.runs), "",
             "| scene | baseline preprocess s | this preprocess s | baseline render s | this render s | render this / baseline | total this / baseline |",
             "|---|---|---|---|---|---|---|"]
    for scene, b, t, _ in rows:
        lines.append("| %s | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f |" % (scene, b[0], t[0], b[1], t[1], t[1] / b[1],
                                                                      (t[0] + t[1]) / (b[0] + b[1])))
    write_table(args.name, lines)


if __name__ == "__main__":
    sys.exit(main())
