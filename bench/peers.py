#!/usr/bin/env python3
"""A second peer renderer: Mitsuba 3's path tracer against Lantern's `path`.

  .venv/mitsuba/bin/python bench/peers.py [--scenes cornell-box cornell-glass]
      [--budgets 1 2 4 8] [--variants scalar_rgb llvm_ad_rgb]
      [--samplers multijitter independent] [--check-spp 1024]

(tools/python_envs.sh mitsuba makes the environment from
tools/requirements/mitsuba.txt.) The Cornell scenes are read from their glTF
files here (json + numpy) and handed to Mitsuba through its Python dictionary
API with the same triangles, materials, emitters and camera, so both renderers
see one scene; neither renderer's importer is involved.

Two measurements per scene, against the same Cycles reference equal_time.py
uses (the mean of scenes/reference/<scene>.seed{1,2}.exr):
  1. correctness: long renders by each Mitsuba variant and Lantern, their
     mean per channel over the reference's and their RMSE;
  2. equal time: for each budget Lantern (`--time`) and each Mitsuba variant
     in turn. Mitsuba has no time limit, so its cost per sample pass is
     measured first at small sample counts and the spp that fits the budget
     is rendered; the table gives the seconds it actually took. Scene load and
     Dr.Jit's kernel compilation are outside the budget and reported apart,
     as equal_time.py reports Lantern's start-up apart.
Each Mitsuba variant renders with each sampler: `multijitter` (stratified, as
Lantern's Owen-scrambled Sobol is) and `independent` (Mitsuba's default), as
the sampler moves the error as much as the variant does: at 64 spp on
cornell-box multijitter's RMSE was 3.8x lower than independent's.
Mitsuba cannot count its rays, so a Python restatement of its `path` loop
(RayCountingPath) traces the same paths once per scene and counts them:
rays per second for Mitsuba are its samples per second times that count.

Writes bench/results/peers.md and peers_<scene>.png (RMSE against seconds,
log-log; plotted by /usr/bin/python3, which has matplotlib, from a JSON the
first step writes) and prints the tables last.
"""
import argparse
import base64
import datetime
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
# This environment has no OpenImageIO (benchlib's read_rgb needs it): EXRs
# are read by Mitsuba's Bitmap here.
from benchlib import RESULTS, TMP, cycles_reference, render_lantern, scene_path, write_table  # noqa: E402

VARIANTS = ("scalar_rgb", "llvm_ad_rgb")
SAMPLERS = ("multijitter", "independent")
WIDTH, HEIGHT = 256, 192
LANTERN_SEED = 3   # equal_time.py's; the references used Cycles seeds 1 and 2
MITSUBA_SEED = 3
# Lantern's path.max_depth (32, `lantern render --help-params`) counts bounces:
# its camera ray is depth 0 and the hit at depth 32 still adds its emission,
# i.e. 33 intersections. Mitsuba's max_depth counts intersections (1 = emitters
# seen directly), so 33 is the same path space.
MAX_DEPTH = 33
# Both start Russian roulette at the vertex where depth + 1 >= rr_depth
# (Lantern's path.rr_depth 3). The survival rules differ and stay each one's
# own: Lantern min(1, sqrt(max beta)), Mitsuba min(0.95, max beta * eta^2).
RR_DEPTH = 3
# Samples per Mitsuba call: a JIT variant traces all of a call's samples as one
# wavefront (spp x 49152 lanes), so long renders go in passes of this many.
PASS_SPP = 256


# --- the glTF file -> triangles, materials and a camera -------------------------

COMPONENTS = {5120: np.int8, 5121: np.uint8, 5122: np.int16, 5123: np.uint16, 5125: np.uint32, 5126: np.float32}
WIDTHS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}


def gltf_buffers(doc, folder):
    """The bytes of each buffer: embedded data URIs (as scenes/generate.py writes them) or files beside the glTF."""
    out = []
    for b in doc["buffers"]:
        uri = b["uri"]
        if uri.startswith("data:"):
            out.append(base64.b64decode(uri.split(",", 1)[1]))
        else:
            with open(os.path.join(folder, uri), "rb") as f:
                out.append(f.read())
    return out


def accessor(doc, buffers, index):
    """An accessor's elements as an (count, width) array, honouring the view's byte stride."""
    a = doc["accessors"][index]
    view = doc["bufferViews"][a["bufferView"]]
    dtype = np.dtype(COMPONENTS[a["componentType"]])
    width = WIDTHS[a["type"]]
    start = view.get("byteOffset", 0) + a.get("byteOffset", 0)
    stride = view.get("byteStride", dtype.itemsize * width)
    raw = np.frombuffer(buffers[view["buffer"]], dtype=np.uint8, count=stride * (a["count"] - 1) + dtype.itemsize * width,
                        offset=start)
    rows = np.lib.stride_tricks.as_strided(raw, shape=(a["count"], dtype.itemsize * width), strides=(stride, 1))
    return np.ascontiguousarray(rows).view(dtype).reshape(a["count"], width)


def local_matrix(node):
    """A node's 4x4 transform: its matrix (column-major in glTF) or T * R * S."""
    if "matrix" in node:
        return np.array(node["matrix"], dtype=np.float64).reshape(4, 4).T
    x, y, z, w = node.get("rotation", [0, 0, 0, 1])
    r = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                  [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                  [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
    m = np.eye(4)
    m[:3, :3] = r * np.array(node.get("scale", [1, 1, 1]))
    m[:3, 3] = node.get("translation", [0, 0, 0])
    return m


def world_nodes(doc):
    """(node, world matrix) for every node of the default scene, parents before children."""
    stack = [(i, np.eye(4)) for i in doc["scenes"][doc.get("scene", 0)]["nodes"]]
    while stack:
        i, parent = stack.pop()
        node = doc["nodes"][i]
        m = parent @ local_matrix(node)
        yield node, m
        stack.extend((c, m) for c in node.get("children", []))


def load_gltf(path):
    """The scene as world-space triangle meshes (each with its glTF material) and the first camera."""
    with open(path) as f:
        doc = json.load(f)
    buffers = gltf_buffers(doc, os.path.dirname(path))
    meshes, camera = [], None
    for node, m in world_nodes(doc):
        if "camera" in node and camera is None:
            cam = doc["cameras"][node["camera"]]
            if cam["type"] != "perspective":
                raise SystemExit("peers.py: %s: only perspective cameras are translated" % path)
            # glTF cameras look down their -Z with +Y up.
            camera = {"eye": m[:3, 3], "forward": -m[:3, 2], "up": m[:3, 1],
                      "yfov": np.degrees(cam["perspective"]["yfov"]), "znear": cam["perspective"].get("znear", 0.01)}
        for k, prim in enumerate(doc["meshes"][node["mesh"]]["primitives"] if "mesh" in node else []):
            if prim.get("mode", 4) != 4:
                raise SystemExit("peers.py: %s: only triangle primitives are translated" % path)
            p = accessor(doc, buffers, prim["attributes"]["POSITION"]).astype(np.float64)
            p = p @ m[:3, :3].T + m[:3, 3]
            n = None
            if "NORMAL" in prim["attributes"]:
                n = accessor(doc, buffers, prim["attributes"]["NORMAL"]).astype(np.float64) @ np.linalg.inv(m[:3, :3])
                n /= np.linalg.norm(n, axis=1, keepdims=True)
            idx = accessor(doc, buffers, prim["indices"]).reshape(-1, 3) if "indices" in prim else \
                np.arange(len(p), dtype=np.uint32).reshape(-1, 3)
            if np.linalg.det(m[:3, :3]) < 0:  # a mirroring transform turns the winding, so the front side
                idx = idx[:, ::-1]
            meshes.append({"name": "%s_%d" % (node.get("name", "mesh"), k), "positions": p, "normals": n,
                           "indices": idx.astype(np.uint32), "material": doc["materials"][prim["material"]]})
    if camera is None:
        raise SystemExit("peers.py: %s has no camera" % path)
    return {"meshes": meshes, "camera": camera}


# --- those -> a Mitsuba scene (the variant must be set) -------------------------

def bsdf_dict(material):
    """Mitsuba's BSDF for a material, by the BSDF Lantern and the Cycles script read from
    extras.lantern_bsdf (scenes/generate.py). glTF colours are linear, as Mitsuba's rgb."""
    pbr = material.get("pbrMetallicRoughness", {})
    colour = {"type": "rgb", "value": list(pbr.get("baseColorFactor", [1, 1, 1, 1])[:3])}
    kind = material.get("extras", {}).get("lantern_bsdf")
    roughness = pbr.get("roughnessFactor", 1.0)
    if kind == "diffuse":
        # Lantern's (and Cycles') diffuse is lit from both sides; Mitsuba's only from the front.
        return {"type": "twosided", "bsdf": {"type": "diffuse", "reflectance": colour}}
    if kind == "glass" and roughness == 0 and colour["value"] == [1, 1, 1]:
        ior = material["extensions"]["KHR_materials_ior"]["ior"]
        # Mitsuba scales radiance by eta^2 at each crossing, Lantern does not (README): the factors
        # cancel on every path that enters and leaves a closed object, as all do here.
        return {"type": "dielectric", "int_ior": ior, "ext_ior": 1.0}
    if kind == "glossy" and roughness == 0:
        # Blender's Glossy has no Fresnel; a conductor of material "none" reflects all, times the colour.
        return {"type": "conductor", "material": "none", "specular_reflectance": colour}
    raise SystemExit("peers.py: material %r (%s, roughness %g) has no Mitsuba translation here" % (
        material.get("name"), kind, roughness))


def emitted_radiance(material):
    """W/m^2/sr per channel (emissiveFactor x KHR_materials_emissive_strength), or None."""
    if "emissiveFactor" not in material:
        return None
    strength = material.get("extensions", {}).get("KHR_materials_emissive_strength", {}).get("emissiveStrength", 1.0)
    return [c * strength for c in material["emissiveFactor"]]


def mitsuba_mesh(mesh):
    """An in-memory mi.Mesh with its BSDF and, if emissive, an area emitter.

    Mitsuba's area emitter shines from the front (the counter-clockwise side,
    as glTF's) only, where Lantern emits from both sides: the Cornell lamp's
    back faces out of the box through the ceiling's hole, into nothing."""
    import mitsuba as mi
    props = mi.Properties()
    props["bsdf"] = mi.load_dict(bsdf_dict(mesh["material"]))
    radiance = emitted_radiance(mesh["material"])
    if radiance is not None:
        props["emitter"] = mi.load_dict({"type": "area", "radiance": {"type": "rgb", "value": radiance}})
    has_normals = mesh["normals"] is not None
    m = mi.Mesh(mesh["name"], len(mesh["positions"]), len(mesh["indices"]), props, has_normals, False)
    params = mi.traverse(m)
    params["vertex_positions"] = mesh["positions"].astype(np.float32).ravel()
    params["faces"] = mesh["indices"].ravel()
    if has_normals:
        params["vertex_normals"] = mesh["normals"].astype(np.float32).ravel()
    params.update()
    return m


def sensor_dict(camera, sampler, width, height):
    """Perspective camera with glTF's vertical fov; a 1-pixel box filter as Lantern's default filter."""
    import mitsuba as mi
    eye = camera["eye"]
    to_world = mi.ScalarTransform4f().look_at(origin=list(eye), target=list(eye + camera["forward"]), up=list(camera["up"]))
    return {"type": "perspective", "fov": float(camera["yfov"]), "fov_axis": "y", "near_clip": float(camera["znear"]),
            "to_world": to_world,
            "sampler": {"type": sampler},
            "film": {"type": "hdrfilm", "width": width, "height": height, "pixel_format": "rgb",
                     "rfilter": {"type": "box"}, "sample_border": False}}


def mitsuba_scene(gltf, sampler, width=WIDTH, height=HEIGHT):
    import mitsuba as mi
    d = {"type": "scene", "sensor": sensor_dict(gltf["camera"], sampler, width, height),
         "integrator": {"type": "path", "max_depth": MAX_DEPTH, "rr_depth": RR_DEPTH}}
    for k, mesh in enumerate(gltf["meshes"]):
        d["mesh_%02d" % k] = mitsuba_mesh(mesh)
    return mi.load_dict(d)


# --- images and errors ----------------------------------------------------------

def read_exr(path):
    import mitsuba as mi
    return np.array(mi.Bitmap(path), dtype=np.float64)[:, :, :3]


def mse(img, ref):
    return float(np.mean((img - ref) ** 2))


def channel_ratio(img, ref):
    """Mean per channel over the reference's mean per channel."""
    return [float(x) for x in img.mean(axis=(0, 1)) / ref.mean(axis=(0, 1))]


# --- rendering with Mitsuba ------------------------------------------------------

def render_mitsuba(scene, spp, seed):
    """Renders spp samples per pixel in passes of at most PASS_SPP (seed, seed + 1, ...).
    Returns (image, spp, render seconds, compile seconds): the spp the sampler
    made of the request (multijitter rounds up to a grid), the wall time of
    the calls until the image is in numpy, less what Dr.Jit's kernel history
    says code generation and LLVM compilation took (0 for scalar_rgb)."""
    import drjit as dr
    import mitsuba as mi
    jit = dr.is_jit_v(mi.Float)
    if jit:
        dr.set_flag(dr.JitFlag.KernelHistory, True)
        dr.kernel_history()  # empties it
    acc, done, wall, k = 0.0, 0, 0.0, 0
    while done < spp:
        n = min(PASS_SPP, spp - done)
        t0 = time.perf_counter()
        img = np.array(mi.render(scene, spp=n, seed=seed + k), dtype=np.float64)[:, :, :3]
        wall += time.perf_counter() - t0
        n = scene.sensors()[0].sampler().sample_count()
        acc, done, k = acc + img * n, done + n, k + 1
    compile_s = sum(h.get("codegen_time", 0) + h.get("backend_time", 0) for h in dr.kernel_history()) / 1000 if jit else 0.0
    return acc / done, done, wall - compile_s, compile_s


def seconds_per_spp(scene, small=(4, 16)):
    """(fixed seconds per call, seconds per spp, compile seconds): two small
    renders timed after a first one that compiles the kernels."""
    compile_s = render_mitsuba(scene, 1, 1000)[3]
    t = [render_mitsuba(scene, s, 1000)[2] for s in small]
    per = max((t[1] - t[0]) / (small[1] - small[0]), 1e-6)
    return max(t[0] - per * small[0], 0.0), per, compile_s


def spp_for(scene, budget, fixed, per):
    """The most spp that fit the budget, after the sampler's rounding up."""
    sampler = scene.sensors()[0].sampler()
    n = want = max(1, int((budget - fixed) / per))
    while n > 1:
        sampler.set_sample_count(n)
        if sampler.sample_count() <= want:
            break
        n -= 1
    return n


def ray_counting_integrator():
    """Mitsuba's path integrator (src/integrators/path.cpp: MIS between BSDF
    and emitter samples, emitter sampling only at smooth BSDFs, roulette on
    max throughput x eta^2 at most 0.95), restated in Python for the one thing
    the C++ plugin cannot tell: how many rays its paths trace. Extension rays
    are counted per live lane before each intersection, shadow rays per lane
    that samples an emitter with a non-zero density (scene.sample_emitter_direction
    with visibility tested). Its image must equal `path`'s at the same seed;
    measure_scene reports the largest difference."""
    import drjit as dr
    import mitsuba as mi

    def mis(a, b):
        a2 = a * a
        return dr.detach(dr.select(a > 0, a2 / (a2 + b * b), 0))

    class RayCountingPath(mi.SamplingIntegrator):
        def __init__(self, props):
            super().__init__(props)
            self.max_depth = props.get("max_depth", MAX_DEPTH)
            self.rr_depth = props.get("rr_depth", RR_DEPTH)
            self.rays = 0

        def sample(self, scene, sampler, ray, medium=None, active=True):
            ctx = mi.BSDFContext()
            ray = mi.Ray3f(ray)
            active = mi.Bool(active) & dr.full(mi.Bool, True, dr.width(ray.d))  # one lane per camera ray
            L, beta, eta = mi.Spectrum(0), mi.Spectrum(1), mi.Float(1)
            prev_si = dr.zeros(mi.SurfaceInteraction3f)
            prev_pdf, prev_delta = mi.Float(1), mi.Bool(True)
            for depth in range(self.max_depth):
                self.rays += int(dr.count(active)[0])
                si = scene.ray_intersect(ray, active)
                ds = mi.DirectionSample3f(scene, si=si, ref=prev_si)
                w = mis(prev_pdf, scene.pdf_emitter_direction(prev_si, ds, ~prev_delta))
                L += dr.select(active, beta * w * ds.emitter.eval(si, active), 0)
                nxt = active & si.is_valid() & (depth + 1 < self.max_depth)
                bsdf = si.bsdf(ray)
                em = nxt & mi.has_flag(bsdf.flags(), mi.BSDFFlags.Smooth)
                ds, em_weight = scene.sample_emitter_direction(si, sampler.next_2d(), True, em)
                em &= ds.pdf != 0
                self.rays += int(dr.count(em)[0])
                value, pdf = bsdf.eval_pdf(ctx, si, si.to_local(ds.d), em)
                L += dr.select(em, beta * dr.select(ds.delta, 1, mis(ds.pdf, pdf)) * value * em_weight, 0)
                bs, weight = bsdf.sample(ctx, si, sampler.next_1d(), sampler.next_2d(), nxt)
                ray = si.spawn_ray(si.to_world(bs.wo))
                eta, beta = eta * bs.eta, beta * weight
                prev_si, prev_pdf = si, bs.pdf
                prev_delta = mi.has_flag(bs.sampled_type, mi.BSDFFlags.Delta)
                beta_max = dr.max(beta)
                q = dr.minimum(beta_max * eta * eta, 0.95)
                u = sampler.next_1d()
                if depth + 1 >= self.rr_depth:  # path.cpp increments depth before this test
                    beta = beta / q
                    nxt &= u < q
                active = nxt & (beta_max != 0)
                if not dr.any(active):
                    break
            return L, mi.Bool(True), []

        def aov_names(self):
            return []

    return RayCountingPath


def rays_per_sample(scene, spp):
    """(rays per camera sample, largest |difference| between RayCountingPath's
    image and `path`'s at the same seed and spp), with llvm_ad_rgb."""
    import mitsuba as mi
    cls = ray_counting_integrator()
    mi.register_integrator("ray_counting_path", lambda props: cls(props))
    integrator = mi.load_dict({"type": "ray_counting_path"})
    seed = MITSUBA_SEED + 500
    counted = np.array(mi.render(scene, integrator=integrator, spp=spp, seed=seed), dtype=np.float64)
    path = np.array(mi.render(scene, spp=spp, seed=seed), dtype=np.float64)
    return integrator.rays / (WIDTH * HEIGHT * spp), float(np.abs(counted - path).max())


# --- one row each -----------------------------------------------------------------

def lantern_row(scene, out, ref, seconds=None, spp=None):
    """Lantern's path render; render seconds as equal_time.py counts them (preprocess + render)."""
    st = render_lantern(scene, out, seconds=seconds, spp=spp, integrator="path", seed=LANTERN_SEED,
                        width=WIDTH, height=HEIGHT)
    img = read_exr(out)
    render = st["preprocess_seconds"] + st["render_seconds"]
    # spp_done counts whole progressive passes; a time limit also keeps the
    # tiles of the pass it stopped in, which "samples" counts.
    return {"renderer": "Lantern path", "seconds": render, "overhead": st["wall"] - render,
            "spp": st["samples"] / (WIDTH * HEIGHT),
            "mse": mse(img, ref), "ratio": channel_ratio(img, ref), "samples_per_s": st["samples"] / render,
            "rays_per_s": st["rays"] / render, "rays_per_sample": st["rays"] / st["samples"]}


def equal_time_row(name, scene, ref, budget, cost, rays_per_sample, one_time):
    """A render of the spp the measured cost fits into the budget; when it took
    more than 10% more or less than the budget (this machine is shared, and a
    wavefront of a new size first pays for its memory), once more at the spp
    its own rate fits."""
    spp = spp_for(scene, budget, cost["fixed"], cost["per_spp"])
    row = mitsuba_row(name, scene, ref, spp, rays_per_sample, one_time)
    if abs(row["seconds"] - budget) > 0.1 * budget:
        spp = spp_for(scene, budget, 0.0, row["seconds"] / row["spp"])
        row = mitsuba_row(name, scene, ref, spp, rays_per_sample, one_time)
    return row


def mitsuba_name(variant, sampler):
    return "Mitsuba %s %s" % (variant, sampler)


def mitsuba_row(name, scene, ref, spp, rays_per_sample, one_time):
    """One render; 'overhead' is the scene's one-time cost (load and the first
    render's kernel compilation) plus any compilation in this render."""
    img, spp, seconds, compile_s = render_mitsuba(scene, spp, MITSUBA_SEED)
    samples = WIDTH * HEIGHT * spp
    return {"renderer": name, "seconds": seconds, "overhead": one_time + compile_s, "spp": spp,
            "mse": mse(img, ref), "ratio": channel_ratio(img, ref),
            "samples_per_s": samples / seconds, "rays_per_s": samples * rays_per_sample / seconds,
            "rays_per_sample": rays_per_sample}


def load_variant(variant, sampler, gltf):
    """Sets the variant and loads the scene; returns (scene, load seconds)."""
    import mitsuba as mi
    mi.set_variant(variant)
    t0 = time.perf_counter()
    scene = mitsuba_scene(gltf, sampler)
    return scene, time.perf_counter() - t0


# --- the benchmark ---------------------------------------------------------------

def show(scene, what, row, rows):
    """Appends a row and prints it as it comes."""
    rows.append(row)
    print("%s %s %s: %.1f spp %.2f s, mean / ref %s, RMSE %.5f" % (
        scene, what, row["renderer"], row["spp"], row["seconds"], " ".join("%.4f" % r for r in row["ratio"]),
        row["mse"] ** 0.5), flush=True)


def measure_scene(name, args, tmp):
    """Correctness, ray count and equal-time rows of one scene."""
    import mitsuba as mi
    gltf = load_gltf(scene_path(name))
    ref, ref_noise = cycles_reference(name, read=read_exr)
    out = {"scene": name, "ref_noise": ref_noise, "check": [], "equal": [], "mitsuba": {}}

    # Rays per sample, counted once with the vectorised variant: the algorithm
    # is the same in either variant and with either sampler, so is the
    # expected path length.
    scene, _ = load_variant("llvm_ad_rgb", args.samplers[0], gltf)
    rps, diff = rays_per_sample(scene, args.count_spp)
    out.update(rays_per_sample=rps, count_diff=diff, count_spp=args.count_spp)
    print("%s: Mitsuba path traces %.3f rays per sample (counted at %d spp; image differs from path's by %.2g at most)" % (
        name, rps, args.count_spp, diff), flush=True)

    scenes, one_time = {}, {}
    for v in args.variants:
        for smp in args.samplers:
            key = mitsuba_name(v, smp)
            scenes[key], load_s = load_variant(v, smp, gltf)
            fixed, per, compile_s = seconds_per_spp(scenes[key])
            one_time[key] = load_s + compile_s
            out["mitsuba"][key] = {"variant": v, "load": load_s, "compile": compile_s, "fixed": fixed, "per_spp": per}
            print("%s %s: load %.2f s, compile %.2f s, %.4f s per spp + %.3f s per call" % (
                name, key, load_s, compile_s, per, fixed), flush=True)
            spp = args.check_spp if v != "scalar_rgb" else args.check_spp_scalar
            show(name, "check", mitsuba_row(key, scenes[key], ref, spp, rps, one_time[key]), out["check"])
    show(name, "check", lantern_row(name, os.path.join(tmp, "%s_check.exr" % name), ref, spp=args.check_spp), out["check"])

    for budget in args.budgets:
        show(name, budget, dict(lantern_row(name, os.path.join(tmp, "%s_%g.exr" % (name, budget)), ref, seconds=budget),
                                budget=budget), out["equal"])
        for key, c in out["mitsuba"].items():
            mi.set_variant(c["variant"])
            show(name, budget, dict(equal_time_row(key, scenes[key], ref, budget, c, rps, one_time[key]), budget=budget),
                 out["equal"])
    return out


def cpu_name():
    with open("/proc/cpuinfo") as f:
        for line in f:
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    return "unknown CPU"


def vector_isa():
    """The widest vector instructions this CPU has, which Dr.Jit's LLVM kernels target."""
    with open("/proc/cpuinfo") as f:
        flags = next((line.split() for line in f if line.startswith("flags")), [])
    return "AVX-512" if "avx512f" in flags else "AVX2" if "avx2" in flags else "SSE"


def header_lines(results, args, load):
    import drjit as dr
    import mitsuba as mi
    return ["# A peer renderer: Mitsuba 3 against Lantern's path tracer", "",
            "Mitsuba %s with Dr.Jit %s (PyPI; `tools/requirements/mitsuba.txt`, whose header says why this version), "
            "variants %s, its `path` integrator: max_depth %d (Lantern's path.max_depth is 32 bounces, the same paths), "
            "rr_depth %d (roulette from the same vertex as Lantern's path.rr_depth 3; survival min(0.95, max beta x eta^2) "
            "where Lantern's is min(1, sqrt(max beta))), samplers %s (Lantern: Owen-scrambled Sobol), "
            "1-pixel box filter (Lantern's default); Lantern's light.shadow_rays is 2 per shading point, Mitsuba "
            "casts 1. llvm_ad_rgb's kernels run in %s packets (the widest vectors this CPU has). The scenes reach "
            "Mitsuba through its Python dictionary API, translated from the glTF files by `bench/peers.py`. %dx%d on "
            "this machine: %d cores of an %s, shared with other work (1-minute load average %.1f before the run, %.1f "
            "after it), one render at a time; %s. Errors are against the mean of the two Cycles references "
            "(scenes/reference/<scene>.seed{1,2}.exr); 'ref noise' is that mean's own RMS noise." % (
                mi.__version__, dr.__version__, ", ".join("`%s`" % v for v in args.variants), MAX_DEPTH, RR_DEPTH,
                " and ".join("`%s`" % smp for smp in args.samplers), vector_isa(),
                WIDTH, HEIGHT, os.cpu_count(), cpu_name(), load[0], load[1], datetime.date.today().isoformat())]


def spp_text(spp):
    """Mitsuba's whole spp, or Lantern's mean samples per pixel to a tenth."""
    return "%g" % round(spp, 1)


def check_lines(results):
    lines = ["", "## Correctness: long renders", "",
             "For the Cornell scenes the translation matched: triangles and node transforms; Lambert walls (`twosided` diffuse, Lantern's "
             "diffuse being lit from both sides), the smooth glass (`dielectric`, ior 1.5) and the Fresnel-less mirror "
             "(`conductor` of material `none` x 0.9); the lamp's radiance (17, 12, 4) W/m^2/sr (emissiveFactor x "
             "emissive_strength) as an `area` emitter, linear RGB as glTF's colours are; the camera's vertical fov "
             "39.3 degrees and its node matrix (Mitsuba looks down +Z, glTF down -Z). Mean per channel over the "
             "reference's (R, G, B), and per-pixel RMSE.", "",
             "| scene | renderer | spp | render s | mean / ref mean (R, G, B) | RMSE | ref noise |",
             "|---|---|---|---|---|---|---|"]
    for res in results:
        for r in res["check"]:
            lines.append("| %s | %s | %s | %.1f | %s | %.5f | %.5f |" % (
                res["scene"], r["renderer"], spp_text(r["spp"]), r["seconds"], ", ".join("%.4f" % x for x in r["ratio"]),
                r["mse"] ** 0.5, res["ref_noise"]))
    return lines


def cost_lines(results):
    lines = ["", "## Mitsuba's costs and ray counts", "",
             "Measured before the equal-time renders: scene load (mi.load_dict), the first render's kernel "
             "compilation (Dr.Jit's code generation and LLVM time from its kernel history, with an empty kernel cache), and seconds per spp and per call fitted to renders of 4 and 16 spp, "
             "from which each budget's spp is chosen. Rays per sample: Mitsuba's `path` cannot count its rays, so "
             "RayCountingPath (in peers.py) restates its loop in Python and counts extension rays per live lane and "
             "shadow rays per lane that samples the lamp; its image equals `path`'s at the same seed to the largest "
             "difference given, so it traces the same paths.", "",
             "| scene | renderer | load s | compile s | s per spp | s per call |", "|---|---|---|---|---|---|"]
    for res in results:
        for key, c in res["mitsuba"].items():
            lines.append("| %s | %s | %.3f | %.2f | %.4f | %.3f |" % (
                res["scene"], key, c["load"], c["compile"], c["per_spp"], c["fixed"]))
    lines += ["", "Rays per sample of Mitsuba's `path`, counted by RayCountingPath: " + "; ".join(
        "%s %.3f (at %d spp; largest difference from `path`'s image %.1e)" % (
            res["scene"], res["rays_per_sample"], res["count_spp"], res["count_diff"]) for res in results) + "."]
    return lines


def equal_time_lines(results):
    lines = ["", "## Equal time", "",
             "Lantern renders with `--time` (render s = preprocess + render, as equal_time.py counts it); each Mitsuba "
             "renderer with the spp its cost per spp (above) fits into the budget, and when that render took more than "
             "10% more or less than the budget, once more with the spp its own rate fits; 'render s' is what the "
             "render in the table took. 'outside s': Lantern's "
             "start-up and scene load; Mitsuba's scene load and kernel compilation. Lantern's rays are its own count "
             "(camera, extension and shadow rays, from --stats-json) over its camera samples; Mitsuba's are samples/s "
             "x the rays per sample counted above.", "",
             "| scene | budget s | renderer | render s | outside s | spp | MSE | RMSE | RMSE / Lantern's | "
             "Msamples/s | rays/sample | Mrays/s |", "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for res in results:
        lantern = {r["budget"]: r["mse"] for r in res["equal"] if r["renderer"] == "Lantern path"}
        for r in res["equal"]:
            lines.append("| %s | %g | %s | %.2f | %.2f | %s | %.3e | %.5f | %.2f | %.3f | %.2f | %.2f |" % (
                res["scene"], r["budget"], r["renderer"], r["seconds"], r["overhead"], spp_text(r["spp"]), r["mse"],
                r["mse"] ** 0.5, (r["mse"] / lantern[r["budget"]]) ** 0.5, r["samples_per_s"] / 1e6,
                r["rays_per_sample"], r["rays_per_s"] / 1e6))
    return lines


def rates(res, name):
    """(samples per second, rays per second) of a renderer over all its equal-time renders of a scene."""
    rows = [r for r in res["equal"] if r["renderer"] == name]
    seconds = sum(r["seconds"] for r in rows)
    return (sum(r["samples_per_s"] * r["seconds"] for r in rows) / seconds,
            sum(r["rays_per_s"] * r["seconds"] for r in rows) / seconds)


def rmse_ratios(res, name):
    """This renderer's equal-time RMSE over Lantern's, per budget."""
    lantern = {r["budget"]: r["mse"] for r in res["equal"] if r["renderer"] == "Lantern path"}
    return [(r["mse"] / lantern[r["budget"]]) ** 0.5 for r in res["equal"] if r["renderer"] == name]


def span(values, fmt="%.2f"):
    lo, hi = min(values), max(values)
    return fmt % lo if fmt % lo == fmt % hi else (fmt + "-" + fmt) % (lo, hi)


def summary_lines(results, args):
    """The answer, computed from the equal-time rows so that it cannot drift from the tables."""
    lines = ["", "## What it says", "",
             "Rates over all four budgets together (totals over render seconds), as ratios to Lantern `path`'s on "
             "the same scene and, for llvm_ad_rgb, to scalar_rgb's with the same sampler; the equal-time RMSE "
             "ratio per budget (under 1: closer to the reference than Lantern).", "",
             "| scene | renderer | samples/s / Lantern's | rays/s / Lantern's | samples/s / scalar_rgb's | "
             "RMSE / Lantern's at %s s |" % ", ".join("%g" % b for b in args.budgets), "|---|---|---|---|---|---|"]
    speed, rays, vector, rmse = {}, {}, {}, {}
    for res in results:
        lan_s, lan_r = rates(res, "Lantern path")
        for key, c in res["mitsuba"].items():
            smp = key.split()[-1]
            s, r = rates(res, key)
            speed.setdefault(key, []).append(s / lan_s)
            rays.setdefault(key, []).append(r / lan_r)
            rmse.setdefault(key, []).extend(rmse_ratios(res, key))
            over_scalar = "-"
            if c["variant"] == "llvm_ad_rgb" and mitsuba_name("scalar_rgb", smp) in res["mitsuba"]:
                v = s / rates(res, mitsuba_name("scalar_rgb", smp))[0]
                vector.setdefault(smp, []).append(v)
                over_scalar = "%.2f" % v
            lines.append("| %s | %s | %.2f | %.2f | %s | %s |" % (
                res["scene"], key, s / lan_s, r / lan_r, over_scalar,
                ", ".join("%.2f" % x for x in rmse_ratios(res, key))))
    if not vector:
        return lines
    llvm = [k for k in speed if "llvm_ad_rgb" in k]
    text = ["Per sample, the vectorised llvm_ad_rgb rendered %sx as many samples per second as scalar_rgb with the "
            "same sampler (%s) and %sx as many as Lantern `path` (%s)." % (
                span(sum(vector.values(), [])), ", ".join("%s %s" % (smp, span(v)) for smp, v in vector.items()),
                span(sum((speed[k] for k in llvm), [])), ", ".join("%s %s" % (k.split()[-1], span(speed[k])) for k in llvm)),
            "Its paths are shorter (%s rays per sample against Lantern's %s: Mitsuba's roulette ends them sooner, "
            "and Lantern casts two shadow rays per shading point, light.shadow_rays), so per ray its gain over "
            "Lantern is %sx." % (span([r["rays_per_sample"] for r in results]),
                                 span([r["equal"][0]["rays_per_sample"] for r in results]),
                                 span(sum((rays[k] for k in llvm), [])))]
    for smp in args.samplers:
        text.append("At equal time with `%s`, llvm_ad_rgb's RMSE was %sx Lantern's and scalar_rgb's %sx." % (
            smp, span(rmse[mitsuba_name("llvm_ad_rgb", smp)]), span(rmse[mitsuba_name("scalar_rgb", smp)])))
    lines += ["", " ".join(text)]
    return lines


def tables(results, args, load):
    return (header_lines(results, args, load) + check_lines(results) + cost_lines(results) + equal_time_lines(results) +
            summary_lines(results, args))


def plot(json_path):
    """RMSE against render seconds, one line per renderer (run by /usr/bin/python3)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    with open(json_path) as f:
        results = json.load(f)
    for res in results:
        plt.figure(figsize=(5, 3.6))
        for name in dict.fromkeys(r["renderer"] for r in res["equal"]):
            pts = [(r["seconds"], r["mse"] ** 0.5) for r in res["equal"] if r["renderer"] == name]
            t, e = zip(*pts)
            plt.loglog(t, e, "o" + ("--" if name.endswith("independent") else "-"), label=name)
        plt.axhline(res["ref_noise"], color="gray", ls=":", label="reference noise")
        plt.xlabel("render seconds")
        plt.ylabel("RMSE vs reference")
        plt.title(res["scene"] + ", 256x192, equal time")
        plt.legend(fontsize=8)
        plt.grid(True, which="both", alpha=0.3)
        plt.tight_layout()
        plt.savefig(os.path.join(RESULTS, "peers_%s.png" % res["scene"]), dpi=110)
        plt.close()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenes", nargs="+", default=["cornell-box", "cornell-glass"])
    ap.add_argument("--budgets", nargs="+", type=float, default=[1, 2, 4, 8])
    ap.add_argument("--variants", nargs="+", default=list(VARIANTS))
    ap.add_argument("--samplers", nargs="+", default=list(SAMPLERS), help="Mitsuba samplers, each with each variant")
    ap.add_argument("--check-spp", type=int, default=1024, help="spp of the long renders (llvm variant and Lantern)")
    ap.add_argument("--check-spp-scalar", type=int, default=512, help="spp of scalar_rgb's long render")
    ap.add_argument("--count-spp", type=int, default=4, help="spp of the ray-counting render")
    ap.add_argument("--tmp", default=os.path.join(TMP, "peers"), help="where the renders' EXRs go")
    ap.add_argument("--plot", help=argparse.SUPPRESS)  # the second step, under /usr/bin/python3
    args = ap.parse_args()
    if args.plot:
        return plot(args.plot)
    os.makedirs(args.tmp, exist_ok=True)
    # An empty kernel cache of the run's own, so that 'compile s' is what a
    # first run pays rather than what earlier runs left: Dr.Jit 1.4 keeps
    # compiled kernels in $HOME/.drjit and has no setting for another place,
    # and reads HOME when it starts (mitsuba is first imported after this).
    os.environ["HOME"] = tempfile.mkdtemp(prefix="home_", dir=args.tmp)
    load_before = os.getloadavg()[0]
    results = [measure_scene(s, args, args.tmp) for s in args.scenes]
    load = (load_before, os.getloadavg()[0])
    json_path = os.path.join(args.tmp, "peers.json")
    with open(json_path, "w") as f:
        json.dump(results, f, indent=1)
    subprocess.run(["/usr/bin/python3", os.path.abspath(__file__), "--plot", json_path], check=True)
    write_table("peers", tables(results, args, load))


if __name__ == "__main__":
    sys.exit(main())
