"""What the benchmark scripts share: paths, image reading, the references,
and running Lantern's CLI and Blender Cycles with a time budget."""
import json
import os
import re
import subprocess
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RESULTS = os.path.join(ROOT, "bench", "results")
TMP = os.path.join(ROOT, "build", "bench_tmp")
LANTERN = os.path.join(ROOT, "build", "bin", "lantern")
CYCLES_SCRIPT = os.path.join(ROOT, "scenes", "reference", "render_cycles.py")


def scene_path(scene):
    return scene if scene.endswith((".gltf", ".glb")) else os.path.join(ROOT, "scenes", scene + ".gltf")


def read_rgb(path):
    import OpenImageIO as oiio  # here: interpreters without it (bench/peers.py's) use the rest
    buf = oiio.ImageBuf(path)
    if buf.has_error:
        raise SystemExit("cannot read %s: %s" % (path, buf.geterror()))
    return np.asarray(buf.get_pixels(oiio.FLOAT), dtype=np.float64)[:, :, :3]


def cycles_reference(scene, read=None):
    """Mean of the two committed Cycles references, and their own RMS noise.
    `read` reads an EXR as linear RGB (read_rgb unless given)."""
    read = read or read_rgb
    a = read(os.path.join(ROOT, "scenes", "reference", scene + ".seed1.exr"))
    b = read(os.path.join(ROOT, "scenes", "reference", scene + ".seed2.exr"))
    return (a + b) / 2, 0.5 * np.sqrt(np.mean((a - b) ** 2))


def run(cmd):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if p.returncode != 0:
        raise SystemExit(" ".join(cmd) + "\n" + p.stdout[-3000:])
    return p.stdout


def render_lantern(scene, out, seconds=None, spp=None, integrator="path", sets=(), seed=3, width=256, height=192,
                   binary=LANTERN):
    """Renders with the CLI (`binary`: another build's); returns its statistics (dict, as --stats-json writes
    them) plus 'wall'."""
    stats = out + ".json"
    cmd = [binary, "render", scene_path(scene), "-o", out, "--width", str(width), "--height", str(height),
           "--seed", str(seed), "--integrator", integrator, "-q", "--stats-json", stats]
    if seconds is not None:
        cmd += ["--time", str(seconds)]
    if spp is not None:
        cmd += ["--spp", str(spp)]
    for s in sets:
        cmd += ["--set", s]
    t0 = time.time()
    run(cmd)
    with open(stats) as f:
        st = json.load(f)
    st["wall"] = time.time() - t0
    return st


def render_cycles(scene, out, seconds, max_bounces=32, seed=3, width=256, height=192):
    """Cycles with a time limit; returns (render seconds, wall seconds)."""
    t0 = time.time()
    text = run(["blender", "-b", "--factory-startup", "--python", CYCLES_SCRIPT, "--", scene_path(scene), out,
                "--width", str(width), "--height", str(height), "--samples", "1000000", "--seed", str(seed),
                "--time-limit", str(seconds), "--max-bounces", str(max_bounces)])
    render = float(re.search(r"LANTERN_CYCLES_RENDER_SECONDS ([\d.]+)", text).group(1))
    return render, time.time() - t0


def cycles_version():
    """The Blender (and so Cycles) version render_cycles runs, e.g. '3.4.1'."""
    text = run(["blender", "--version"])
    m = re.search(r"Blender (\d+\.\d+(\.\d+)?)", text)
    return m.group(1) if m else "unknown"


def write_table(name, lines):
    """Writes bench/results/<name>.md from the table's lines and prints it last, as every benchmark does."""
    text = "\n".join(lines) + "\n"
    with open(os.path.join(RESULTS, name + ".md"), "w") as f:
        f.write(text)
    print()
    print(text)
