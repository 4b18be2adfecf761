#!/usr/bin/env python3
"""Writes Lantern's benchmark scenes as glTF 2.0 (one self-contained .gltf each).

Standard library only, so anyone can regenerate them: `python3 scenes/generate.py`.
The outputs are committed; the Cycles references in scenes/reference/ are made
from these exact files by scenes/reference/make_references.sh.

Conventions (the glTF mapping Lantern and the Cycles reference script share):
  - metres, +Y up, the camera looks down its node's -Z;
  - materials: baseColorFactor -> diffuse; metallicFactor 1 -> mirror;
    KHR_materials_transmission 1 -> glass with KHR_materials_ior;
    emissiveFactor x KHR_materials_emissive_strength -> emitted radiance (W/m^2/sr);
  - every material name is unique (the Cycles script finds materials by name).
"""
import base64
import json
import math
import os
import struct
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


class Scene:
    """Accumulates meshes (one primitive each), materials, lights and a camera."""

    def __init__(self, name):
        self.name = name
        self.materials = []
        self.material_index = {}
        self.meshes = []  # (name, positions, normals, indices, material)
        self.nodes = []
        self.lights = []
        self.camera = None
        self.images = []  # PNG bytes, embedded as data URIs

    # --- materials --------------------------------------------------------
    def material(self, name, color=(0.8, 0.8, 0.8), kind="diffuse", ior=1.5, emission=None,
                 roughness=None, metallic=0.0, specular=0.5, transmission=0.0, base_color_texture=None,
                 normal_texture=None):
        """kind: Blender's BSDF the material is: "diffuse" (Lambert), "mirror" or
        "glossy" (GGX, no Fresnel), "glass", or "principled". extras.lantern_bsdf
        names it for Lantern and the Cycles references; the glTF fields say the
        same for other readers."""
        if name in self.material_index:
            return self.material_index[name]
        bsdf = "glossy" if kind == "mirror" else kind
        if roughness is None:
            roughness = {"diffuse": 1.0, "principled": 0.5}.get(bsdf, 0.0)
        if bsdf != "principled":
            metallic = 1.0 if bsdf == "glossy" else 0.0
        m = {"name": name, "pbrMetallicRoughness": {
            "baseColorFactor": [color[0], color[1], color[2], 1.0],
            "metallicFactor": metallic,
            "roughnessFactor": roughness},
            "extras": {"lantern_bsdf": bsdf}}
        if base_color_texture is not None:
            m["pbrMetallicRoughness"]["baseColorTexture"] = {"index": base_color_texture}
        if normal_texture is not None:
            m["normalTexture"] = {"index": normal_texture}
        if bsdf == "glass" or transmission > 0:
            m["extensions"] = {"KHR_materials_transmission": {"transmissionFactor": 1.0 if bsdf == "glass" else transmission},
                               "KHR_materials_ior": {"ior": ior}}
        if bsdf == "principled" and specular != 0.5:
            m.setdefault("extensions", {})["KHR_materials_specular"] = {"specularFactor": specular / 0.5}
        if emission is not None:
            strength = max(emission)
            m["emissiveFactor"] = [c / strength for c in emission]
            if strength != 1.0:
                m.setdefault("extensions", {})["KHR_materials_emissive_strength"] = {
                    "emissiveStrength": strength}
        self.materials.append(m)
        self.material_index[name] = len(self.materials) - 1
        return self.material_index[name]

    # --- geometry ---------------------------------------------------------
    def add_mesh(self, name, positions, indices, material, normals=None, uvs=None):
        self.meshes.append((name, positions, normals, indices, material, uvs))
        self.nodes.append({"name": name, "mesh": len(self.meshes) - 1})

    def texture(self, png):
        """Adds a PNG image (bytes) and returns its texture index (repeat, linear filtering, mipmapped
        minification: Lantern filters distant texture detail from MIP levels)."""
        self.images.append(png)
        return len(self.images) - 1
        self.nodes.append({"name": name, "mesh": len(self.meshes) - 1})

    def quads(self, name, quads, material):
        """quads: list of 4-corner lists, counter-clockwise seen from the front."""
        pos, idx = [], []
        for q in quads:
            b = len(pos)
            pos.extend(q)
            idx.extend([b, b + 1, b + 2, b, b + 2, b + 3])
        self.add_mesh(name, pos, idx, material)

    def sphere(self, name, center, radius, material, rings=24, segments=48):
        pos, nrm, idx = [], [], []
        for r in range(rings + 1):
            theta = math.pi * r / rings
            for s in range(segments + 1):
                phi = 2 * math.pi * s / segments
                n = (math.sin(theta) * math.cos(phi), math.cos(theta), -math.sin(theta) * math.sin(phi))
                nrm.append(n)
                pos.append(tuple(center[i] + radius * n[i] for i in range(3)))
        for r in range(rings):
            for s in range(segments):
                a = r * (segments + 1) + s
                b = a + segments + 1
                # outward-facing, counter-clockwise
                if r != 0:
                    idx.extend([a, b, a + 1])
                if r != rings - 1:
                    idx.extend([a + 1, b, b + 1])
        self.add_mesh(name, pos, idx, material, nrm)

    # --- lights and camera ------------------------------------------------
    def point_light(self, name, position, candela, color=(1, 1, 1)):
        self.lights.append({"name": name, "type": "point", "color": list(color), "intensity": candela})
        self.nodes.append({"name": name, "translation": list(position),
                           "extensions": {"KHR_lights_punctual": {"light": len(self.lights) - 1}}})

    def look_at(self, eye, target, yfov_deg, aspect):
        f = [target[i] - eye[i] for i in range(3)]
        fl = math.sqrt(sum(c * c for c in f))
        f = [c / fl for c in f]
        up = (0.0, 1.0, 0.0)
        r = [f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2], f[0] * up[1] - f[1] * up[0]]
        rl = math.sqrt(sum(c * c for c in r))
        r = [c / rl for c in r]
        u = [r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]]
        z = [-c for c in f]
        # column-major 4x4: columns are the camera's x, y, z axes and position
        matrix = r + [0.0] + u + [0.0] + z + [0.0] + list(eye) + [1.0]
        self.camera = {"type": "perspective", "perspective": {
            "yfov": math.radians(yfov_deg), "aspectRatio": aspect, "znear": 0.01}}
        self.nodes.append({"name": "Camera", "camera": 0, "matrix": matrix})

    # --- output -----------------------------------------------------------
    def write(self, path):
        blob = bytearray()
        views, accessors, meshes = [], [], []

        def add_view(data, target):
            while len(blob) % 4:
                blob.append(0)
            views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data), "target": target})
            blob.extend(data)
            return len(views) - 1

        for name, pos, nrm, idx, mat, uvs in self.meshes:
            pdata = b"".join(struct.pack("<3f", *p) for p in pos)
            lo = [min(p[i] for p in pos) for i in range(3)]
            hi = [max(p[i] for p in pos) for i in range(3)]
            attrs = {"POSITION": len(accessors)}
            accessors.append({"bufferView": add_view(pdata, 34962), "componentType": 5126,
                              "count": len(pos), "type": "VEC3", "min": lo, "max": hi})
            if nrm is not None:
                attrs["NORMAL"] = len(accessors)
                ndata = b"".join(struct.pack("<3f", *n) for n in nrm)
                accessors.append({"bufferView": add_view(ndata, 34962), "componentType": 5126,
                                  "count": len(nrm), "type": "VEC3"})
            if uvs is not None:
                attrs["TEXCOORD_0"] = len(accessors)
                tdata = b"".join(struct.pack("<2f", *t) for t in uvs)
                accessors.append({"bufferView": add_view(tdata, 34962), "componentType": 5126,
                                  "count": len(uvs), "type": "VEC2"})
            idata = b"".join(struct.pack("<I", i) for i in idx)
            accessors.append({"bufferView": add_view(idata, 34963), "componentType": 5125,
                              "count": len(idx), "type": "SCALAR"})
            meshes.append({"name": name, "primitives": [
                {"attributes": attrs, "indices": len(accessors) - 1, "material": mat}]})

        used = set()
        for m in self.materials:
            used.update(m.get("extensions", {}).keys())
        doc = {
            "asset": {"version": "2.0", "generator": "Lantern scenes/generate.py"},
            "scene": 0,
            "scenes": [{"name": self.name, "nodes": list(range(len(self.nodes)))}],
            "nodes": self.nodes,
            "meshes": meshes,
            "materials": self.materials,
            "accessors": accessors,
            "bufferViews": views,
            "buffers": [{"byteLength": len(blob),
                         "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(blob)).decode()}],
        }
        if self.images:
            doc["images"] = [{"uri": "data:image/png;base64," + base64.b64encode(png).decode()} for png in self.images]
            doc["samplers"] = [{"magFilter": 9729, "minFilter": 9987, "wrapS": 10497, "wrapT": 10497}]
            doc["textures"] = [{"sampler": 0, "source": i} for i in range(len(self.images))]
        if self.camera:
            doc["cameras"] = [self.camera]
        if self.lights:
            doc["extensions"] = {"KHR_lights_punctual": {"lights": self.lights}}
            used.add("KHR_lights_punctual")
        if used:
            doc["extensionsUsed"] = sorted(used)
        with open(path, "w") as f:
            json.dump(doc, f, separators=(",", ":"))
            f.write("\n")


# --- building blocks ---------------------------------------------------------
def png(width, height, pixel):
    """An 8-bit RGB PNG of pixel(x, y) -> (r, g, b) in 0..255, without libraries."""
    import zlib
    rows = b"".join(b"\0" + bytes(c for x in range(width) for c in pixel(x, y)) for y in range(height))
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(rows, 9)) + chunk(b"IEND", b""))


def rect_x(x, y0, y1, z0, z1, facing):
    """Quad in the plane x = const, facing +x (facing=1) or -x (facing=-1)."""
    q = [(x, y0, z0), (x, y1, z0), (x, y1, z1), (x, y0, z1)]
    return q if facing > 0 else q[::-1]


def rect_y(y, x0, x1, z0, z1, facing):
    q = [(x0, y, z0), (x0, y, z1), (x1, y, z1), (x1, y, z0)]
    return q if facing > 0 else q[::-1]


def rect_z(z, x0, x1, y0, y1, facing):
    q = [(x0, y0, z), (x1, y0, z), (x1, y1, z), (x0, y1, z)]
    return q if facing > 0 else q[::-1]


def box(lo, hi):
    """Outward-facing closed box."""
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    return [rect_x(x0, y0, y1, z0, z1, -1), rect_x(x1, y0, y1, z0, z1, 1),
            rect_y(y0, x0, x1, z0, z1, -1), rect_y(y1, x0, x1, z0, z1, 1),
            rect_z(z0, x0, x1, y0, y1, -1), rect_z(z1, x0, x1, y0, y1, 1)]


def ceiling_with_hole(y, x0, x1, z0, z1, hx0, hx1, hz0, hz1):
    """Downward-facing ceiling with a rectangular hole where a light sits flush."""
    return [rect_y(y, x0, x1, z0, hz0, -1), rect_y(y, x0, x1, hz1, z1, -1),
            rect_y(y, x0, hx0, hz0, hz1, -1), rect_y(y, hx1, x1, hz0, hz1, -1)]


def wall_with_opening_x(x, y0, y1, z0, z1, oz0, oz1, oy1):
    """Wall in plane x (seen from both sides: diffuse is two-sided) with an opening
    oz0..oz1 from the floor up to oy1."""
    quads = []
    if oz0 > z0:
        quads.append(rect_x(x, y0, y1, z0, oz0, 1))
    if z1 > oz1:
        quads.append(rect_x(x, y0, y1, oz1, z1, 1))
    if y1 > oy1:
        quads.append(rect_x(x, oy1, y1, oz0, oz1, 1))
    return quads


def wall_with_opening_z(z, y0, y1, x0, x1, ox0, ox1, oy1):
    quads = []
    if ox0 > x0:
        quads.append(rect_z(z, x0, ox0, y0, y1, 1))
    if x1 > ox1:
        quads.append(rect_z(z, ox1, x1, y0, y1, 1))
    if y1 > oy1:
        quads.append(rect_z(z, ox0, ox1, oy1, y1, 1))
    return quads


WHITE = (0.725, 0.71, 0.68)
RED = (0.63, 0.065, 0.05)
GREEN = (0.14, 0.45, 0.091)


def cornell(name):
    s = Scene(name)
    white = s.material("white", WHITE)
    s.quads("floor", [rect_y(0, -1, 1, -1, 1, 1)], white)
    s.quads("back", [rect_z(-1, -1, 1, 0, 2, 1)], white)
    s.quads("ceiling", ceiling_with_hole(2, -1, 1, -1, 1, -0.25, 0.25, -0.2, 0.2), white)
    s.quads("left", [rect_x(-1, 0, 2, -1, 1, 1)], s.material("red", RED))
    s.quads("right", [rect_x(1, 0, 2, -1, 1, -1)], s.material("green", GREEN))
    s.quads("light", [rect_y(2, -0.25, 0.25, -0.2, 0.2, -1)],
            s.material("light", (0, 0, 0), emission=(17.0, 12.0, 4.0)))
    s.look_at((0, 1, 3.9), (0, 1, 0), 39.3, 4 / 3)
    return s


def cornell_box():
    s = cornell("cornell-box")
    white = s.material("white", WHITE)
    s.quads("tall_block", box((-0.55, 0, -0.6), (-0.05, 1.2, -0.1)), white)
    s.quads("short_block", box((0.1, 0, 0.0), (0.6, 0.6, 0.5)), white)
    return s


def cornell_glass():
    s = cornell("cornell-glass")
    s.sphere("glass_sphere", (0.4, 0.4, 0.25), 0.4, s.material("glass", (1, 1, 1), "glass", ior=1.5))
    s.sphere("mirror_sphere", (-0.45, 0.35, -0.4), 0.35, s.material("mirror", (0.9, 0.9, 0.9), "mirror"))
    return s


def rooms_grid(name, lamps_in_room):
    """100 rooms of 4 x 4 x 2.5 m in a grid, doors between some neighbours;
    the camera stands in room (4, 4). lamps_in_room(i, j) gives how many
    ceiling lamps room (i, j) has: a room's lamps share 0.36 m^2 of the same
    radiance, so every lit room gets the same light however it is split."""
    s = Scene(name)
    n, size, height = 10, 4.0, 2.5
    white = s.material("wall", (0.7, 0.7, 0.7))
    s.quads("floor", [rect_y(0, 0, n * size, 0, n * size, 1)], s.material("floor", (0.6, 0.55, 0.5)))
    s.quads("ceiling", [rect_y(height, 0, n * size, 0, n * size, -1)], white)
    walls = []
    # A deterministic pattern of doors: some neighbours connect, most do not.
    for i in range(n + 1):
        for j in range(n):
            x = i * size
            z0, z1 = j * size, (j + 1) * size
            has_door = 0 < i < n and (i * 7 + j * 3) % 4 == 0
            if has_door:
                walls += wall_with_opening_x(x, 0, height, z0, z1, z0 + 1.5, z1 - 1.5, 2.0)
            else:
                walls.append(rect_x(x, 0, height, z0, z1, 1))
            z = i * size
            x0, x1 = j * size, (j + 1) * size
            has_door = 0 < i < n and (i * 5 + j * 11) % 4 == 1
            if has_door:
                walls += wall_with_opening_z(z, 0, height, x0, x1, x0 + 1.5, x1 - 1.5, 2.0)
            else:
                walls.append(rect_z(z, x0, x1, 0, height, 1))
    s.quads("walls", walls, white)
    light = s.material("lamp", (0, 0, 0), emission=(12.0, 11.0, 9.0))
    lamps = []
    for i in range(n):
        for j in range(n):
            k = lamps_in_room(i, j)
            if k == 0:
                continue
            cols = int(math.ceil(math.sqrt(k)))
            rows = int(math.ceil(k / cols))
            half = 0.3 / math.sqrt(k)
            for m in range(k):
                # lamps on a cols x rows grid over the middle 2.4 m of the ceiling
                fx = 0.5 if cols == 1 else (m % cols) / (cols - 1)
                fz = 0.5 if rows == 1 else (m // cols) / (rows - 1)
                cx = i * size + 0.8 + 2.4 * fx if k > 1 else (i + 0.5) * size
                cz = j * size + 0.8 + 2.4 * fz if k > 1 else (j + 0.5) * size
                lamps.append(rect_y(height - 0.01, cx - half, cx + half, cz - half, cz + half, -1))
    # one primitive per lamp: each lamp is its own light (own light id)
    digits = max(2, len(str(len(lamps) - 1)))
    for k, q in enumerate(lamps):
        s.quads("lamp_%0*d" % (digits, k), [q], light)
    c = (4 * size, 4 * size)
    s.look_at((c[0] + 0.4, 1.6, c[1] + 3.6), (c[0] + 2.2, 1.3, c[1] + 0.3), 60, 4 / 3)
    return s


def rooms_10x10():
    """One ceiling lamp per room: 100 lights, a few of which reach the camera's room."""
    return rooms_grid("rooms-10x10", lambda i, j: 1)


def rooms_1000():
    """rooms-10x10 with each room's lamp split into ten: 1,000 lights."""
    return rooms_grid("rooms-1000", lambda i, j: 10)


def rooms_scaling(total):
    """For the cost-per-light benchmark: the camera's room keeps 4 lamps, the
    other total - 4 are spread over the rooms that share no door with it."""
    near = {(4, 4), (3, 4), (5, 4), (4, 3), (4, 5)}
    others = [(i, j) for i in range(10) for j in range(10) if (i, j) not in near]
    rest = total - 4
    per = {r: rest // len(others) + (1 if k < rest % len(others) else 0) for k, r in enumerate(others)}
    return rooms_grid("rooms-lights-%d" % total, lambda i, j: 4 if (i, j) == (4, 4) else per.get((i, j), 0))


def door_slit():
    """Camera in an unlit room; the lit room is beyond a 10 cm slit in the wall."""
    s = Scene("door-slit")
    white = s.material("wall", (0.75, 0.75, 0.75))
    h = 2.5
    s.quads("floor", [rect_y(0, 0, 8, 0, 4, 1)], s.material("floor", (0.65, 0.6, 0.55)))
    s.quads("ceiling", [rect_y(h, 0, 8, 0, 4, -1)], white)
    s.quads("walls", [rect_x(0, 0, h, 0, 4, 1), rect_x(8, 0, h, 0, 4, -1),
                      rect_z(0, 0, 8, 0, h, 1), rect_z(4, 0, 8, 0, h, -1)]
            + wall_with_opening_x(4, 0, h, 0, 4, 2.6, 2.7, 2.1), white)
    s.quads("lamp", [rect_y(h - 0.01, 6.2, 6.8, 1.2, 1.8, -1)],
            s.material("lamp", (0, 0, 0), emission=(40.0, 38.0, 34.0)))
    s.look_at((0.5, 1.5, 0.5), (4.0, 0.6, 3.0), 55, 4 / 3)
    return s


def occluded_lights():
    """A 20 x 10 m hall with 100 lights: 10 hang in the hall, 60 light sealed
    side rooms behind its walls and 30 sit inside closed fixtures."""
    s = Scene("occluded-lights")
    h = 3.0
    wall = s.material("wall", (0.7, 0.7, 0.7))
    s.quads("floor", [rect_y(0, -4, 24, -4, 14, 1)], s.material("floor", (0.55, 0.55, 0.55)))
    s.quads("ceiling", [rect_y(h, -4, 24, -4, 14, -1)], wall)
    # hall walls (x 0..20, z 0..10) and the outer walls of the side rooms
    s.quads("hall_walls", [rect_x(0, 0, h, 0, 10, 1), rect_x(20, 0, h, 0, 10, 1),
                           rect_z(0, 0, 20, 0, h, 1), rect_z(10, 0, 20, 0, h, 1)], wall)
    s.quads("outer_walls", [rect_x(-4, 0, h, -4, 14, 1), rect_x(24, 0, h, -4, 14, 1),
                            rect_z(-4, -4, 24, 0, h, 1), rect_z(14, -4, 24, 0, h, 1)], wall)
    lamp = s.material("lamp", (0, 0, 0), emission=(20.0, 19.0, 17.0))
    fixture = s.material("fixture", (0.5, 0.5, 0.5))
    k = 0
    for i in range(5):          # 10 visible lamps, two rows
        for j in (3.0, 7.0):
            cx = 2 + i * 4
            s.quads("lamp_%03d" % k, [rect_y(h - 0.01, cx - 0.2, cx + 0.2, j - 0.2, j + 0.2, -1)], lamp)
            k += 1
    for i in range(15):         # 60 lamps in the sealed rooms around the hall
        t = (i + 0.5) / 15
        for (cx, cz) in ((-2, -4 + 18 * t), (22, -4 + 18 * t), (-4 + 28 * t, -2), (-4 + 28 * t, 12)):
            s.quads("lamp_%03d" % k, [rect_y(h - 0.01, cx - 0.2, cx + 0.2, cz - 0.2, cz + 0.2, -1)], lamp)
            k += 1
    boxes = []
    for i in range(30):         # 30 lamps inside closed fixtures on the hall floor
        cx = 1.5 + (i % 10) * 1.9
        cz = 1.0 if i < 10 else (9.0 if i < 20 else 5.0)
        if i >= 20:
            cx = 2.5 + (i - 20) * 1.6
        boxes += box((cx - 0.3, 0.0, cz - 0.3), (cx + 0.3, 0.6, cz + 0.3))
        s.quads("lamp_%03d" % k, [rect_y(0.55, cx - 0.15, cx + 0.15, cz - 0.15, cz + 0.15, -1)], lamp)
        k += 1
    s.quads("fixtures", boxes, fixture)
    s.look_at((1.0, 1.7, 9.0), (12.0, 0.6, 3.0), 65, 4 / 3)
    return s


def indirect_caustic():
    """A glass sphere lit only by a bright patch of wall: a point light hidden in
    a hood shines on the wall, the sphere sees only the wall (L D S D)."""
    s = Scene("indirect-caustic")
    white = s.material("wall", (0.8, 0.8, 0.8))
    h = 3.0
    s.quads("floor", [rect_y(0, 0, 6, 0, 6, 1)], s.material("floor", (0.7, 0.7, 0.7)))
    s.quads("ceiling", [rect_y(h, 0, 6, 0, 6, -1)], white)
    s.quads("walls", [rect_x(0, 0, h, 0, 6, 1), rect_x(6, 0, h, 0, 6, -1),
                      rect_z(0, 0, 6, 0, h, 1), rect_z(6, 0, 6, 0, h, -1)], white)
    # hood: a box around the light, open only towards the +x wall at x = 6
    hood = s.material("hood", (0.05, 0.05, 0.05))
    x0, x1, y0, y1, z0, z1 = 5.0, 5.7, 1.0, 1.7, 2.65, 3.35
    s.quads("hood", [rect_x(x0, y0, y1, z0, z1, -1), rect_y(y0, x0, x1, z0, z1, -1),
                     rect_y(y1, x0, x1, z0, z1, 1), rect_z(z0, x0, x1, y0, y1, -1),
                     rect_z(z1, x0, x1, y0, y1, 1)], hood)
    s.point_light("hidden_light", (5.2, 1.35, 3.0), 8000.0)
    s.sphere("glass_sphere", (3.6, 0.45, 3.0), 0.45, s.material("glass", (1, 1, 1), "glass", ior=1.5))
    s.look_at((0.6, 1.8, 5.4), (3.4, 0.3, 2.7), 50, 4 / 3)
    return s


# Issue 7's Cycles check: (kind, roughness, extra) for each sphere, left to right.
MATERIAL_ROW = [("principled", 0.2, {}), ("principled", 0.5, {}), ("principled", 0.8, {}),
                ("principled", 0.1, {"metallic": 1.0}), ("principled", 0.4, {"metallic": 1.0}),
                ("glass", 0.1, {}), ("glass", 0.3, {})]


def materials():
    """Seven spheres in a row, one material each (MATERIAL_ROW): Principled
    with Specular 0.5 at roughness 0.2, 0.5, 0.8; metallic at 0.1 and 0.4;
    rough glass at 0.1 and 0.3. A Lambert floor and wall, a large emissive
    panel overhead and a point light for sharp highlights. Each sphere fills
    one seventh of the image's width, so the check can compare them one by one."""
    s = Scene("materials")
    s.quads("floor", [rect_y(0, -5, 5, -3, 3, 1)], s.material("floor", (0.6, 0.6, 0.6)))
    s.quads("wall", [rect_z(-1.2, -5, 5, 0, 4, 1)], s.material("wall", (0.5, 0.55, 0.6)))
    s.quads("panel", [rect_y(3.0, -3.5, 3.5, -1.0, 0.5, -1)], s.material("panel", (0, 0, 0), emission=(3.0, 2.9, 2.7)))
    s.point_light("key", (1.5, 2.2, 2.5), 120.0)
    colors = {"principled": (0.8, 0.25, 0.15), "metal": (0.95, 0.75, 0.45), "glass": (0.9, 0.95, 1.0)}
    for i, (kind, roughness, extra) in enumerate(MATERIAL_ROW):
        color = colors["metal" if extra.get("metallic") else kind]
        name = "%s_%s_%.1f" % (kind, "metal" if extra.get("metallic") else "dielectric", roughness)
        m = s.material(name, color, kind, roughness=roughness, **extra)
        s.sphere("sphere_%d" % i, (-3.0 + i, 0.42, 0.0), 0.4, m)
    s.look_at((0.0, 1.1, 6.5), (0.0, 0.45, 0.0), 17.5, 3.5)
    return s


def glossy_interior():
    """Issue 7's benchmark room: Principled defaults everywhere (Specular 0.5,
    Roughness 0.5) on walls, floor, ceiling and furniture, a brushed-metal
    cylinder-like block (metallic, roughness 0.3), a frosted-glass sphere
    (Principled transmission 1, roughness 0.3), two ceiling panels and a
    point lamp."""
    s = Scene("glossy-interior")
    h, wx, wz = 2.8, 5.0, 4.0
    p = lambda name, color, **kw: s.material(name, color, "principled", **kw)
    s.quads("floor", [rect_y(0, 0, wx, 0, wz, 1)], p("floor", (0.45, 0.32, 0.22)))
    s.quads("ceiling", ceiling_with_hole(h, 0, wx, 0, wz, 1.5, 3.5, 1.6, 2.4), p("ceiling", (0.8, 0.8, 0.8)))
    s.quads("walls", [rect_x(0, 0, h, 0, wz, 1), rect_x(wx, 0, h, 0, wz, -1), rect_z(0, 0, wx, 0, h, 1),
                      rect_z(wz, 0, wx, 0, h, -1)], p("walls", (0.7, 0.68, 0.62)))
    s.quads("lamp", [rect_y(h - 0.001, 1.5, 3.5, 1.6, 2.4, -1)], s.material("lamp", (0, 0, 0), emission=(14.0, 13.0, 11.0)))
    s.quads("table", box((1.2, 0.0, 1.0), (3.2, 0.75, 2.2)), p("table", (0.6, 0.15, 0.1)))
    s.quads("brushed_metal", box((3.6, 0.0, 0.6), (4.3, 1.4, 1.3)), p("brushed_metal", (0.9, 0.9, 0.92), metallic=1.0, roughness=0.3))
    s.sphere("frosted_glass", (2.2, 1.1, 1.6), 0.35, p("frosted_glass", (0.95, 0.97, 1.0), roughness=0.3, transmission=1.0))
    s.point_light("reading_lamp", (0.6, 1.6, 3.2), 300.0, (1.0, 0.85, 0.6))
    s.look_at((4.6, 1.7, 3.7), (1.8, 0.7, 1.2), 60, 4 / 3)
    return s


def textured_floor():
    """Issue 7's texture check: a Principled floor with a checker base-colour
    texture and a tangent-space normal map of round bumps (uv 0..4, repeating),
    lit at a grazing angle by a point light so the bumps show, and by a panel."""
    s = Scene("textured-floor")
    checker = s.texture(png(64, 64, lambda x, y: (200, 60, 40) if (x // 16 + y // 16) % 2 else (230, 220, 200)))

    def bump(x, y):  # a dome per 16 x 16 cell; +Y of the map points up the image (towards -v)
        cx, cy = (x % 16) - 7.5, (y % 16) - 7.5
        r2 = (cx * cx + cy * cy) / 49.0
        if r2 >= 1:
            return (128, 128, 255)
        nx, ny = cx / 7.0 * 0.8, -cy / 7.0 * 0.8
        nz = math.sqrt(max(0.0, 1 - nx * nx - ny * ny))
        return tuple(int(round((c * 0.5 + 0.5) * 255)) for c in (nx, ny, nz))
    normals = s.texture(png(64, 64, bump))
    floor = s.material("floor", (1, 1, 1), "principled", roughness=0.4, base_color_texture=checker, normal_texture=normals)
    pos = [(-2, 0, -2), (-2, 0, 2), (2, 0, 2), (2, 0, -2)]
    uvs = [(0, 0), (0, 4), (4, 4), (4, 0)]
    s.add_mesh("floor", pos, [0, 1, 2, 0, 2, 3], floor, normals=[(0, 1, 0)] * 4, uvs=uvs)
    s.quads("back", [rect_z(-2, -2, 2, 0, 2, 1)], s.material("back", (0.6, 0.6, 0.6)))
    s.quads("panel", [rect_y(2.5, -1, 1, -1, 0, -1)], s.material("panel", (0, 0, 0), emission=(2.0, 2.0, 2.0)))
    s.point_light("grazing", (-2.5, 0.6, 0.5), 400.0)
    s.look_at((0, 2.2, 3.2), (0, 0, -0.3), 45, 4 / 3)
    return s


def shop_hall():
    """Issue 39's scene: a 16 x 10 m hall lit by 72 small lamps. 8 open
    ceiling panels light the hall; 64 point lamps, each 10x an open panel's
    power, sit inside closed boxes (a single-sided surface per face, as a
    Blender cube is) standing on shelf blocks with a 1 mm gap between box and
    block. No light leaves a box: every photon inside one must stay there."""
    s = Scene("shop-hall")
    h, wx, wz = 4.0, 16.0, 10.0
    wall = s.material("wall", (0.7, 0.7, 0.68))
    s.quads("floor", [rect_y(0, 0, wx, 0, wz, 1)], s.material("floor", (0.5, 0.45, 0.4)))
    s.quads("walls", [rect_x(0, 0, h, 0, wz, 1), rect_x(wx, 0, h, 0, wz, -1),
                      rect_z(0, 0, wx, 0, h, 1), rect_z(wz, 0, wx, 0, h, -1)], wall)
    panel_radiance, half = 40.0, 0.15
    lamp = s.material("lamp", (0, 0, 0), emission=(panel_radiance, panel_radiance * 0.95, panel_radiance * 0.85))
    # The 8 open panels sit flush in holes in the ceiling (as the Cornell
    # box's lamp), so their back faces light nothing.
    centres = [(2.0 + i * 4.0, z) for i in range(4) for z in (3.0, 7.0)]
    ceiling = []
    xs = sorted({0.0, wx} | {c[0] + d for c in centres for d in (-half, half)})
    zs = sorted({0.0, wz} | {c[1] + d for c in centres for d in (-half, half)})
    for x0, x1 in zip(xs, xs[1:]):
        for z0, z1 in zip(zs, zs[1:]):
            if not any(abs((x0 + x1) / 2 - c[0]) < half and abs((z0 + z1) / 2 - c[1]) < half for c in centres):
                ceiling.append(rect_y(h, x0, x1, z0, z1, -1))
    s.quads("ceiling", ceiling, wall)
    for k, (cx, z) in enumerate(centres):
        s.quads("lamp_%02d" % k, [rect_y(h, cx - half, cx + half, z - half, z + half, -1)], lamp)
    # 10x a panel's power (pi L A) from a point lamp (4 pi I): I = 10 L A / 4, in W/sr;
    # glTF intensities are candela (683 lm/W).
    candela = 683.0 * 10 * panel_radiance * (2 * half) ** 2 / 4
    blocks, boxes = [], []
    for row, z in enumerate((2.0, 4.0, 6.0, 8.0)):
        for i in range(16):
            cx = 0.6 + i * 0.98
            blocks += box((cx - 0.3, 0.0, z - 0.3), (cx + 0.3, 0.7, z + 0.3))
            boxes += box((cx - 0.22, 0.701, z - 0.22), (cx + 0.22, 1.141, z + 0.22))
            s.point_light("box_lamp_%02d" % (row * 16 + i), (cx, 0.92, z), candela)
    s.quads("shelf_blocks", blocks, s.material("shelf", (0.6, 0.55, 0.5)))
    s.quads("boxes", boxes, s.material("box", (0.75, 0.75, 0.75)))
    s.look_at((0.8, 2.4, 9.4), (9.0, 0.6, 3.5), 62, 4 / 3)
    return s


def glass_cube():
    """Issue 39's caustic check: a glass cube and a mirror ball in a closed
    box room, lit by a small bulb and a ceiling panel. The cube's top edge
    and the caustic under it are where photon maps blur and leak.
    The bulb is an emissive sphere of 10 cm radius (a Blender point lamp's
    default radius), not a point light: a path tracer reaches a point light
    only by shadow rays, which glass stops, so Cycles (and Lantern's path)
    render no caustic of a point light under the cube, and a reference made
    with one would call the photon map's caustic an error (the photon image
    was 2% brighter than the path tracer's, all of it seen through the
    glass). The bulb's power is a 1.5 W/sr point's. The cube stands 1 cm
    above the floor: with its bottom face on the floor's plane, which of
    the two a ray from inside meets first is the renderers' to choose, and
    Cycles let such rays leave through the floor into the black world."""
    s = Scene("glass-cube")
    white = s.material("white", WHITE)
    # Closed all round: the wall behind the camera too, so every photon stays in.
    s.quads("room", [rect_y(0, -1, 1, -1, 4.2, 1), rect_z(-1, -1, 1, 0, 2, 1), rect_y(2, -1, 1, -1, 4.2, -1),
                     rect_z(4.2, -1, 1, 0, 2, -1)], white)
    s.quads("left", [rect_x(-1, 0, 2, -1, 4.2, 1)], s.material("red", RED))
    s.quads("right", [rect_x(1, 0, 2, -1, 4.2, -1)], s.material("green", GREEN))
    s.quads("panel", [rect_y(1.99, -0.6, -0.4, 0.3, 0.5, -1)], s.material("panel", (0, 0, 0), emission=(30.0, 28.0, 25.0)))
    bulb_radius = 0.1
    bulb = 4 * math.pi * 1.5 / (4 * math.pi ** 2 * bulb_radius ** 2)  # radiance: power 4 pi I over pi x area
    s.sphere("bulb", (0.25, 1.75, 0.2), bulb_radius, s.material("bulb", (0, 0, 0), emission=(bulb, bulb, bulb)),
             rings=12, segments=24)
    s.quads("glass_cube", box((-0.05, 0.01, -0.25), (0.55, 0.61, 0.35)), s.material("glass", (1, 1, 1), "glass", ior=1.5))
    s.sphere("mirror_ball", (-0.5, 0.3, -0.4), 0.3, s.material("mirror", (0.9, 0.9, 0.9), "mirror"))
    s.look_at((-0.1, 1.25, 2.7), (0.15, 0.35, 0.0), 45, 4 / 3)
    return s


def checker_horizon():
    """The texture-filtering benchmark (bench/texture_filter.py): a 400 m
    diffuse plane with a fine checker (256 x 256 texels, 8-texel checks,
    repeated 64 times: 20 cm checks) seen from 1.5 m up towards the horizon,
    where hundreds of checks fall into one pixel. A point light far above
    lights it evenly and nothing else is there, so the only noise is the
    texture's: what MIP filtering removes."""
    s = Scene("checker-horizon")
    checker = s.texture(png(256, 256, lambda x, y: (235, 235, 235) if (x // 8 + y // 8) % 2 else (20, 20, 20)))
    floor = s.material("floor", (1, 1, 1), base_color_texture=checker)
    pos = [(-200, 0, -200), (-200, 0, 200), (200, 0, 200), (200, 0, -200)]
    uvs = [(0, 0), (0, 64), (64, 64), (64, 0)]
    s.add_mesh("floor", pos, [0, 1, 2, 0, 2, 3], floor, normals=[(0, 1, 0)] * 4, uvs=uvs)
    s.point_light("sky", (0, 2000, 0), 4.0e9)
    s.look_at((0.3, 1.5, 10.0), (0.0, -9.2, -30.0), 40, 4 / 3)  # pitched 15 degrees down: the horizon near the top
    return s


SCENES = [cornell_box, cornell_glass, rooms_10x10, rooms_1000, door_slit, occluded_lights, indirect_caustic, materials,
          glossy_interior, textured_floor, checker_horizon, shop_hall, glass_cube]


def main():
    if len(sys.argv) > 2 and sys.argv[1] == "--scaling":
        # scenes/generate.py --scaling OUTDIR: the light-count benchmark's scenes (not kept in git)
        for total in (10, 100, 1000, 10000):
            s = rooms_scaling(total)
            path = os.path.join(sys.argv[2], s.name + ".gltf")
            s.write(path)
            print("wrote", path)
        return
    out = sys.argv[1] if len(sys.argv) > 1 else HERE
    for make in SCENES:
        s = make()
        path = os.path.join(out, s.name + ".gltf")
        s.write(path)
        print("wrote", path)


if __name__ == "__main__":
    main()
