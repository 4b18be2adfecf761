#!/usr/bin/python3
"""Writes the C API fuzz target's seed programs into corpus/capi/ (see
fuzz_capi.cpp for how bytes become calls). Each seed is a small valid scene
the fuzzer can mutate from: a lit quad, every light kind, the photon
integrator, an async render with cancel. Run once; the seeds are committed."""
import os

OP_MATERIAL, OP_MESH, OP_LIGHT, OP_CAMERA, OP_SCENE, OP_PARAM, OP_RENDER, OP_ASYNC, OP_READ, OP_RELEASE = range(10)
# Edge-value table indices in Input::real(): 0->0, 1->1, 2->-1, 3->0.5, 4->2, 6->10
ZERO, ONE, MINUS_ONE, HALF, TWO, TEN = 0, 1, 2, 3, 4, 6


def quad():
    # 4 vertices on the plane y = 0 (x, z in -1..1), 2 triangles, no extras, no params
    v = [MINUS_ONE, ZERO, MINUS_ONE, ONE, ZERO, MINUS_ONE, ONE, ZERO, ONE, MINUS_ONE, ZERO, ONE]
    return [OP_MESH, 4] + v + [2, 0, 1, 2, 0, 2, 3, 0, 0]


def material():
    return [OP_MATERIAL, 0, 0]  # diffuse, no params


def light(kind, strength_param=True):
    # kind index in kLightKinds; one param: "position" (index 2) as float3 (type 2) = (0, 2, 0)
    return [OP_LIGHT, kind, 1, 2, 2, ZERO, TWO, ZERO]


def renderer_param(index, type_byte, value):
    return [OP_PARAM, index, type_byte] + value


seeds = {
    "quad_point": material() + quad() + light(0) + [OP_RENDER],
    "quad_spot": material() + quad() + light(1) + [OP_RENDER, OP_READ, 0, 0, 0],
    "quad_rect": material() + quad() + light(2) + [OP_RENDER, OP_READ, 1],
    "quad_disk_sun": material() + quad() + light(3) + light(4) + [OP_RENDER, OP_READ, 4, 0],
    "photon": material() + quad() + light(0) + renderer_param(0, 4, [5]) + [OP_RENDER, OP_READ, 3, 16, 0],
    "async_cancel": material() + quad() + light(0) + [OP_ASYNC, 1, OP_READ, 1],
    "release_early": material() + quad() + light(0) + [OP_RELEASE, 0, OP_RENDER],
    "camera": material() + quad() + light(0) + [OP_CAMERA, 0, 1, 1, 1, TEN] + [OP_RENDER],
}

here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus", "capi")
os.makedirs(here, exist_ok=True)
for name, program in seeds.items():
    with open(os.path.join(here, name), "wb") as f:
        f.write(bytes(b % 256 for b in program))
print("wrote %d seeds to %s" % (len(seeds), here))
