"""The Blender add-on, tested inside headless Blender (run by ctest), in
Debian's Blender 3.4 and in PyPI's bpy (Blender as a Python module: 4.2 LTS
and the newest), each against its own Cycles:

  BLENDER_USER_SCRIPTS=DIR blender -b --factory-startup --python addon_test.py -- \
      --zip build/lantern-blender-addon.zip --source blender_addon/lantern --scenes scenes --work DIR
  BLENDER_USER_SCRIPTS=DIR .venv/bpy-5.0/bin/python addon_test.py -- --zip ... (the same arguments)

- installs the add-on from the built zip into a fresh user scripts folder and enables it;
- for scenes built here through bpy (each light type, each material kind,
  instancing, sensor fits and shift), Lantern and Cycles agree: mean within
  3% per channel in 3.4, 2% in 4.x and later, and the per-pixel RMSE between the two renderers' two-seed
  means within 1.3x the noise both predict (the test of tests/cycles/crosscheck.py);
  for some, Lantern's photon integrator too (mean within 3%);
- resolution percentage and render border; a cancelled render (the engine's
  test_break polled) returns within 0.5 s with a valid image;
- an unsupported node warns, a scene without lights renders black with a
  warning, and a missing library gives a readable error when enabling;
- scenes/interior.blend renders from the command line with -E LANTERN -f N and -a
  (in bpy, which has no command line, through the same render operator);
- 4.2+: the extension package installs and renders in a fresh Blender.
Prints PASS/FAIL lines and exits non-zero on any failure.
"""
import argparse
import math
import os
import shutil
import subprocess
import sys
import time

import bpy
import addon_utils  # after bpy: PyPI's bpy puts Blender's own modules on the path
import numpy as np

args = None
passed = failed = 0
VERSION = bpy.app.version
V2 = VERSION >= (4, 0, 0)              # Principled BSDF v2
AS_MODULE = not bpy.app.binary_path    # PyPI's bpy: no blender executable, no command line
# Principled inputs the cases set, by their 3.x names, as the running version names them.
PRINCIPLED_NAMES = {"Specular": "Specular IOR Level", "Transmission": "Transmission Weight",
                    "Emission": "Emission Color"} if V2 else {}


def check(ok, text):
    global passed, failed
    print(("PASS " if ok else "FAIL ") + text, flush=True)
    if ok:
        passed += 1
    else:
        failed += 1


# ---- scene building ----------------------------------------------------------

def clear_scene():
    for coll in (bpy.data.objects, bpy.data.meshes, bpy.data.lights, bpy.data.materials, bpy.data.cameras,
                 bpy.data.images, bpy.data.collections, bpy.data.worlds):
        for item in list(coll):
            coll.remove(item)
    sc = bpy.context.scene
    world = bpy.data.worlds.new("black")  # a black Background node (5.0 has no node-less worlds)
    use_nodes(world)
    world.node_tree.nodes["Background"].inputs["Color"].default_value = (0, 0, 0, 1)
    sc.world = world
    return sc


def use_nodes(id_data):
    """Materials and worlds render through their node trees: 5.0 has no other way
    (and deprecates use_nodes), earlier versions need it switched on."""
    if VERSION < (5, 0, 0):
        id_data.use_nodes = True


def material(name, kind="diffuse", color=(0.8, 0.8, 0.8), **inputs):
    m = bpy.data.materials.new(name)
    use_nodes(m)
    nt = m.node_tree
    nt.nodes.clear()
    out = nt.nodes.new("ShaderNodeOutputMaterial")
    node = nt.nodes.new({"principled": "ShaderNodeBsdfPrincipled", "diffuse": "ShaderNodeBsdfDiffuse",
                         "glossy": "ShaderNodeBsdfGlossy", "glass": "ShaderNodeBsdfGlass",
                         "emission": "ShaderNodeEmission", "toon": "ShaderNodeBsdfToon"}[kind])
    color_input = "Base Color" if kind == "principled" else "Color"
    node.inputs[color_input].default_value = tuple(color) + (1.0,)
    if kind in ("glossy", "glass"):  # a perfect mirror: 4.0 dropped SHARP for GGX at roughness 0
        node.distribution = "SHARP" if VERSION < (4, 0, 0) else "GGX"
        node.inputs["Roughness"].default_value = 0.0
    if kind == "principled":
        if not V2:  # the 3.4 cases compare without v1's specular layer
            inputs = dict({"Specular": 0.0}, **inputs)
        node.inputs["Roughness"].default_value = 0.0
    for k, v in inputs.items():
        node.inputs[PRINCIPLED_NAMES.get(k, k) if kind == "principled" else k].default_value = v
    nt.links.new(node.outputs[0], out.inputs["Surface"])
    return m


def add_mesh(name, verts, faces, mat):
    me = bpy.data.meshes.new(name)
    me.from_pydata(verts, [], faces)
    me.update()
    obj = bpy.data.objects.new(name, me)
    bpy.context.scene.collection.objects.link(obj)
    if mat:
        me.materials.append(mat)
    return obj


def add_box(name, lo, hi, mat, inward=False):
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    v = [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0), (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]
    f = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (2, 3, 7, 6), (1, 2, 6, 5), (0, 4, 7, 3)]
    if inward:
        f = [tuple(reversed(q)) for q in f]
    return add_mesh(name, v, f, mat)


def add_sphere(name, loc, radius, mat):
    bpy.ops.mesh.primitive_uv_sphere_add(segments=32, ring_count=16, radius=radius, location=loc)
    obj = bpy.context.active_object
    obj.name = name
    obj.data.materials.append(mat)
    bpy.ops.object.shade_smooth()
    return obj


def add_light(kind, loc, energy, rotation=(0, 0, 0), **props):
    data = bpy.data.lights.new(kind.lower(), kind)
    data.energy = energy
    for k, v in props.items():
        setattr(data, k, v)
    obj = bpy.data.objects.new(kind.lower(), data)
    obj.location = loc
    obj.rotation_euler = rotation
    bpy.context.scene.collection.objects.link(obj)
    return obj


def add_camera(loc, rotation, lens=35.0, sensor_fit="AUTO", shift=(0.0, 0.0)):
    data = bpy.data.cameras.new("cam")
    data.lens = lens
    data.sensor_fit = sensor_fit
    data.shift_x, data.shift_y = shift
    obj = bpy.data.objects.new("cam", data)
    obj.location = loc
    obj.rotation_euler = rotation
    bpy.context.scene.collection.objects.link(obj)
    bpy.context.scene.camera = obj
    return obj


def room(floor_mat=None):
    """A 4 x 4 x 3 m grey room, open nowhere, camera in a corner looking in."""
    grey = floor_mat or material("grey", "diffuse", (0.6, 0.6, 0.6))
    add_box("room", (-2, -2, 0), (2, 2, 3), grey, inward=True)
    add_camera((1.6, -1.6, 1.6), (math.radians(75), 0, math.radians(45)), lens=24)


# ---- rendering ----------------------------------------------------------------

def render(engine, path, seed, width=64, height=48, samples=256, percentage=100, integrator="path"):
    sc = bpy.context.scene
    sc.render.engine = engine
    sc.render.resolution_x, sc.render.resolution_y = width, height
    sc.render.resolution_percentage = percentage
    sc.render.image_settings.file_format = "OPEN_EXR"
    sc.render.image_settings.color_depth = "32"
    sc.render.filepath = path
    sc.view_settings.view_transform = "Standard"
    if engine == "CYCLES":
        c = sc.cycles
        c.device = "CPU"
        c.samples = samples
        c.seed = seed
        c.use_adaptive_sampling = False
        c.pixel_filter_type = "BOX"
        c.filter_width = 1.0
        c.sample_clamp_direct = c.sample_clamp_indirect = 0.0
        c.light_sampling_threshold = 0.0
        c.use_denoising = False
        for vl in sc.view_layers:
            vl.cycles.use_denoising = False
        c.caustics_reflective = c.caustics_refractive = True
        c.max_bounces = c.diffuse_bounces = c.glossy_bounces = c.transmission_bounces = 8
        c.blur_glossy = 0.0
    else:
        sc.lantern.integrator = integrator
        sc.lantern.samples = samples
        sc.lantern.time_limit = 0
        sc.lantern.seed = seed
    bpy.ops.render.render(write_still=True)
    img = bpy.data.images.load(path, check_existing=False)
    w, h = img.size
    px = np.array(img.pixels[:], dtype=np.float64).reshape(h, w, 4)[:, :, :3]
    bpy.data.images.remove(img)
    return px


def compare(name, samples=256, tolerance=0.03 if VERSION < (4, 0, 0) else 0.02, photon=False):
    """Lantern's path tracer against Cycles, two seeds each: the mean per
    channel within `tolerance`, the per-pixel RMSE within the noise. With
    `photon`, Lantern's photon integrator too, its mean within 3% (biased by
    design: density estimation blurs; tests/cycles/crosscheck.py's rule)."""
    d = args.work
    lantern = [render("LANTERN", os.path.join(d, "%s_lantern_%d.exr" % (name, s)), s, samples=samples) for s in (1, 2)]
    cycles = [render("CYCLES", os.path.join(d, "%s_cycles_%d.exr" % (name, s)), s, samples=samples) for s in (1, 2)]
    lm, cm = (lantern[0] + lantern[1]) / 2, (cycles[0] + cycles[1]) / 2
    mean_l, mean_c = lm.reshape(-1, 3).mean(axis=0), cm.reshape(-1, 3).mean(axis=0)
    lit = mean_c.max() > 1e-4
    check(lit, "%s: Cycles' image is not black (mean %s)" % (name, np.round(mean_c, 4)))
    rel = np.abs(mean_l - mean_c) / np.maximum(mean_c, 1e-6)
    check(bool(np.all(rel <= tolerance)), "%s: mean per channel within %d%% of Cycles (Lantern %s, Cycles %s)" % (
        name, round(100 * tolerance), np.round(mean_l, 4), np.round(mean_c, 4)))
    var_l = np.mean((lantern[0] - lantern[1]) ** 2) / 4
    var_c = np.mean((cycles[0] - cycles[1]) ** 2) / 4
    rmse = math.sqrt(np.mean((lm - cm) ** 2))
    bound = 1.3 * math.sqrt(var_l + var_c)
    check(rmse <= bound, "%s: per-pixel RMSE %.5f within the noise of both (%.5f)" % (name, rmse, bound))
    if photon:
        # 64 spp: only the mean is checked, and it settles long before the pixels do
        pm = sum(render("LANTERN", os.path.join(d, "%s_photon_%d.exr" % (name, s)), s, samples=64,
                        integrator="photon") for s in (1, 2)) / 2
        mean_p = pm.reshape(-1, 3).mean(axis=0)
        rel = np.abs(mean_p - mean_c) / np.maximum(mean_c, 1e-6)
        check(bool(np.all(rel <= 0.03)), "%s: photon integrator's mean per channel within 3%% of Cycles (%s)" % (
            name, np.round(mean_p, 4)))


def lantern_module(name):
    return sys.modules["lantern." + name]


# ---- the cases ------------------------------------------------------------------

def test_install_and_enable():
    bpy.ops.preferences.addon_install(filepath=args.zip, overwrite=True)
    addon_utils.enable("lantern", default_set=True)
    check("lantern" in bpy.context.preferences.addons, "the add-on installs from %s and enables" % os.path.basename(args.zip))
    check(os.path.isfile(os.path.join(os.environ["BLENDER_USER_SCRIPTS"], "addons", "lantern", "lib", "liblantern.so.1")),
          "the library came with the zip")
    check(hasattr(bpy.types, "LANTERN_PT_render") and "LANTERN" in {getattr(e, "bl_idname", None) for e in bpy.types.RenderEngine.__subclasses__()},
          "Lantern is in the engine list with its panel")


def test_settings_come_from_the_library():
    """Every render setting's default, range and choices are the library's
    (ltnGetParameterInfo), not numbers the add-on repeats."""
    props = lantern_module("properties")
    lib = props.library_parameters()
    rna = bpy.types.Scene.bl_rna.properties["lantern"].fixed_type.bl_rna.properties
    for prop, (param, *_rest) in props.SETTINGS.items():
        kind, default, lo, hi, choices = lib[param]
        p = rna[prop]
        if kind == "string":
            check(p.default == default and sorted(i.identifier for i in p.enum_items) == sorted(choices),
                  "%s: default %s and choices %s as the library's %s" % (prop, p.default, [i.identifier for i in p.enum_items], param))
        elif kind == "bool":
            check(p.default == (default == "1"), "%s: default %s as the library's %s (%s)" % (prop, p.default, param, default))
        else:
            if kind == "int":  # Blender's ints are 32-bit
                lo, hi = max(lo, -2 ** 31), min(hi, 2 ** 31 - 1)
            close = lambda a, b: abs(a - b) <= 1e-6 * max(1.0, abs(b))  # noqa: E731 (floats are stored as float32)
            check(close(p.default, float(default)) and close(p.hard_min, lo) and close(p.hard_max, hi),
                  "%s: default %s, range [%s, %s] as the library's %s (%s, [%s, %s])" % (
                      prop, p.default, p.hard_min, p.hard_max, param, default, lo, hi))


def test_light_types():
    cases = {
        "point": lambda: add_light("POINT", (0, 0, 2.5), 300.0, shadow_soft_size=0.1),
        "spot": lambda: add_light("SPOT", (0, 0, 2.8), 800.0, spot_size=math.radians(60), spot_blend=0.3,
                                  shadow_soft_size=0.05),
        "area_square": lambda: add_light("AREA", (0, 0, 2.9), 200.0, shape="SQUARE", size=0.8),
        "area_disk": lambda: add_light("AREA", (0.3, 0.2, 2.9), 200.0, shape="DISK", size=0.8),
        "area_rect": lambda: add_light("AREA", (0, 0, 2.9), 200.0, shape="RECTANGLE", size=1.0, size_y=0.4),
        "area_ellipse": lambda: add_light("AREA", (0, 0, 2.9), 200.0, shape="ELLIPSE", size=1.0, size_y=0.5),
    }
    for name, make in cases.items():
        clear_scene()
        room()
        add_box("block", (-0.5, -0.3, 0), (0.3, 0.5, 0.8), material("white", "diffuse", (0.8, 0.8, 0.8)))
        make()
        compare("light_" + name, photon=name in ("point", "area_square"))
    # The sun needs an opening: a floor and two walls under an open sky.
    clear_scene()
    grey = material("grey", "diffuse", (0.6, 0.6, 0.6))
    add_mesh("floor", [(-3, -3, 0), (3, -3, 0), (3, 3, 0), (-3, 3, 0)], [(0, 1, 2, 3)], grey)
    add_mesh("wall", [(-3, 3, 0), (3, 3, 0), (3, 3, 2), (-3, 3, 2)], [(0, 1, 2, 3)], grey)
    add_box("block", (-0.5, -0.5, 0), (0.5, 0.5, 1.0), material("white", "diffuse", (0.8, 0.8, 0.8)))
    add_light("SUN", (0, 0, 5), 3.0, rotation=(math.radians(35), math.radians(20), 0), angle=math.radians(5))
    add_camera((4, -4, 3), (math.radians(65), 0, math.radians(45)), lens=30)
    compare("light_sun", photon=True)
    # The world: a Background node's colour x strength lights the same open scene.
    bpy.data.objects.remove(bpy.data.objects["sun"])
    world = bpy.data.worlds.new("sky")
    use_nodes(world)
    bg = world.node_tree.nodes["Background"]
    bg.inputs["Color"].default_value = (0.4, 0.6, 1.0, 1.0)
    bg.inputs["Strength"].default_value = 1.5
    bpy.context.scene.world = world
    compare("world_background")


def test_material_kinds():
    tex_path = os.path.join(args.work, "checker.png")
    # 8 x 8 squares of 32 texels: filtering differences stay within a texel
    # of the squares' edges (Cycles filters 8-bit sRGB texels before
    # decoding them, Lantern after).
    img = bpy.data.images.new("checker", 256, 256)
    px = np.zeros((256, 256, 4), np.float32)
    px[..., 3] = 1
    cell = (np.arange(256) // 32) % 2
    px[(cell[:, None] == 0) & (cell[None, :] == 0), :3] = (0.9, 0.2, 0.1)
    px[(cell[:, None] == 1) & (cell[None, :] == 1), :3] = (0.1, 0.3, 0.9)
    img.pixels[:] = px.reshape(-1)
    img.filepath_raw = tex_path
    img.file_format = "PNG"
    img.save()

    # A checker whose blue squares are see-through (alpha 0) and a normal
    # map of stripes tilting the normal 25 degrees either way along u.
    cut_path = os.path.join(args.work, "checker_alpha.png")
    px[..., 3] = np.where((cell[:, None] == 1) & (cell[None, :] == 1), 0.0, 1.0)
    cut = bpy.data.images.new("checker_alpha", 256, 256, alpha=True)
    cut.pixels[:] = px.reshape(-1)
    cut.filepath_raw = cut_path
    cut.file_format = "PNG"
    cut.save()
    normal_path = os.path.join(args.work, "stripes_normal.png")
    stripes = np.zeros((256, 256, 4), np.float32)
    tilt = np.where((np.arange(256) // 16) % 2 == 0, 0.42, -0.42)[None, :]  # sin 25 degrees, by column (u)
    stripes[..., 0] = 0.5 * (tilt + 1)
    stripes[..., 1] = 0.5
    stripes[..., 2] = 0.5 * (np.sqrt(1 - tilt ** 2) + 1)
    stripes[..., 3] = 1
    nimg = bpy.data.images.new("stripes", 256, 256)
    nimg.pixels[:] = stripes.reshape(-1)
    nimg.filepath_raw = normal_path
    nimg.file_format = "PNG"
    nimg.save()

    def image_node(m, path, data=False):
        tex = m.node_tree.nodes.new("ShaderNodeTexImage")
        tex.image = bpy.data.images.load(path)
        if data:
            tex.image.colorspace_settings.name = "Non-Color"
        tex.interpolation = "Linear"  # bilinear, as Lantern filters
        return tex

    def textured():
        m = material("textured", "principled", (1, 1, 1), Roughness=0.5)
        tex = image_node(m, tex_path)
        m.node_tree.links.new(tex.outputs["Color"], m.node_tree.nodes["Principled BSDF"].inputs["Base Color"])
        return m

    def mapped():  # a normal map, an emission texture and alpha cut-outs, as artists wire them
        m = material("mapped", "principled", (1, 1, 1), Roughness=0.5)
        nt, bsdf = m.node_tree, m.node_tree.nodes["Principled BSDF"]
        base = image_node(m, cut_path)
        nt.links.new(base.outputs["Color"], bsdf.inputs["Base Color"])
        nt.links.new(base.outputs["Alpha"], bsdf.inputs["Alpha"])
        glow = image_node(m, tex_path)
        nt.links.new(glow.outputs["Color"], bsdf.inputs[PRINCIPLED_NAMES.get("Emission", "Emission")])
        bsdf.inputs["Emission Strength"].default_value = 0.5
        nmap = nt.nodes.new("ShaderNodeNormalMap")
        nt.links.new(image_node(m, normal_path, data=True).outputs["Color"], nmap.inputs["Color"])
        nt.links.new(nmap.outputs["Normal"], bsdf.inputs["Normal"])
        return m

    # Principled's diffuse is Burley's, not Lambert's: at Roughness 0.5 (Blender's
    # default) the two agree within the noise here, at 0 they do not (issue 7).
    cases = {
        "principled_diffuse": lambda: material("p", "principled", (0.2, 0.7, 0.3), Roughness=0.5),
        "principled_texture": textured,
        "principled_maps": mapped,
        "principled_metallic": lambda: material("m", "principled", (0.9, 0.9, 0.9), Metallic=1.0),
        "principled_glass": lambda: material("g", "principled", (1, 1, 1), Transmission=1.0, IOR=1.45),
        "diffuse": lambda: material("d", "diffuse", (0.7, 0.3, 0.2)),
        "glossy_sharp": lambda: material("gl", "glossy", (0.9, 0.9, 0.9)),
        "glass": lambda: material("gs", "glass", (1, 1, 1), IOR=1.5),
    }
    if V2:  # Principled v2's own lobes (Lantern's principled_v2)
        cases.update({
            "principled_v2_coat": lambda: material("c", "principled", (0.2, 0.4, 0.8), Roughness=0.5,
                                                   **{"Coat Weight": 1.0, "Coat Roughness": 0.1}),
            "principled_v2_sheen": lambda: material("sh", "principled", (0.5, 0.2, 0.2), Roughness=0.5,
                                                    **{"Sheen Weight": 1.0, "Sheen Roughness": 0.5}),
            "principled_v2_rough_metal": lambda: material("rm", "principled", (0.9, 0.9, 0.9), Metallic=1.0,
                                                          Roughness=0.7),
            "principled_v2_specular_tint": lambda: material("st", "principled", (0.9, 0.6, 0.2), Metallic=1.0,
                                                            Roughness=0.3, **{"Specular Tint": (0.9, 0.9, 0.5, 1.0)}),
        })
    for name, make in cases.items():
        clear_scene()
        room()
        m = make()
        add_sphere("ball", (0, 0, 0.7), 0.7, m)
        add_light("AREA", (0, 0, 2.9), 300.0, shape="SQUARE", size=1.0)
        glossy = any(k in name for k in ("glass", "metallic", "glossy", "metal", "tint"))
        compare("material_" + name, samples=512 if glossy else 256,
                photon=name in ("diffuse", "glass", "principled_diffuse", "principled_v2_coat"))
    # An emissive mesh as the only light (Emission node; Cycles emits from both sides).
    clear_scene()
    room()
    add_box("lamp", (-0.4, -0.4, 2.0), (0.4, 0.4, 2.1), material("em", "emission", (1.0, 0.9, 0.7), Strength=20.0))
    add_box("block", (-0.5, -0.3, 0), (0.3, 0.5, 0.8), material("white", "diffuse", (0.8, 0.8, 0.8)))
    compare("material_emission", samples=512, photon=True)


def test_instancing():
    clear_scene()
    room()
    add_light("AREA", (0, 0, 2.9), 300.0, shape="SQUARE", size=1.0)
    white = material("white", "diffuse", (0.8, 0.8, 0.8))
    coll = bpy.data.collections.new("props")
    cube = add_box("prop", (-0.2, -0.2, 0), (0.2, 0.2, 0.5), white)
    bpy.context.scene.collection.objects.unlink(cube)
    coll.objects.link(cube)
    for k, loc in enumerate([(-1, -1, 0), (1, 1, 0), (-1, 1, 0)]):
        inst = bpy.data.objects.new("instance_%d" % k, None)
        inst.instance_type = "COLLECTION"
        inst.instance_collection = coll
        inst.location = loc
        bpy.context.scene.collection.objects.link(inst)
    arr = add_box("array", (0.5, -1.2, 0), (0.7, -1.0, 0.3), white)
    mod = arr.modifiers.new("array", "ARRAY")
    mod.count = 3
    mod.relative_offset_displace = (0, 2.0, 0)
    compare("instancing")
    # 3 collection instances x 12 triangles + the array's 3 x 12 + the room's 12
    check(lantern_module("engine").last_render.get("triangles") == 3 * 12 + 3 * 12 + 12,
          "instances and the array modifier are exported (%s triangles)" % lantern_module("engine").last_render.get("triangles"))


def test_split_normals():
    """Every triangle corner the exporter hands over carries Blender's own
    position, split normal and UV: auto smooth (a cylinder's sharp rims),
    mixed flat and smooth faces, custom normals, and textured meshes with UV
    seams, smooth and flat."""
    compat = lantern_module("compat")
    clear_scene()
    white = material("white", "diffuse")
    img = bpy.data.images.new("uv_probe", 4, 4)
    img.filepath_raw = os.path.join(args.work, "uv_probe.png")
    img.file_format = "PNG"
    img.save()
    textured = material("textured", "principled")
    tex = textured.node_tree.nodes.new("ShaderNodeTexImage")
    tex.image = img
    textured.node_tree.links.new(tex.outputs["Color"], textured.node_tree.nodes["Principled BSDF"].inputs["Base Color"])
    bpy.ops.mesh.primitive_cylinder_add(vertices=24, location=(0, 0, 0))
    rims = bpy.context.active_object
    bpy.ops.object.shade_smooth()
    compat.set_auto_smooth(rims)  # 30 degrees: the rims are sharp, the side is smooth
    half = add_sphere("half smooth", (3, 0, 0), 1.0, white)
    for p in half.data.polygons:
        p.use_smooth = p.center.x > 0  # local coordinates
    custom = add_box("custom", (-4, -1, -1), (-2, 1, 1), white)
    compat.allow_custom_normals(custom.data)
    custom.data.normals_split_custom_set([(0.0, 0.6, 0.8)] * len(custom.data.loops))
    seams = add_sphere("uv sphere", (6, 0, 0), 1.0, textured)
    compat.set_auto_smooth(seams)
    bpy.ops.mesh.primitive_cube_add(location=(9, 0, 0))
    flat_uv = bpy.context.active_object
    flat_uv.name = "flat uv cube"
    flat_uv.data.materials.append(textured)
    depsgraph = bpy.context.evaluated_depsgraph_get()
    lib = sys.modules["lantern._lib"].load()
    device = lib.ltnNewDevice()
    exporter = None
    try:
        exporter = sys.modules["lantern.export"].Exporter(device, depsgraph, lambda text: None)
        for obj, has_uv in ((rims, False), (half, False), (custom, False), (seams, True), (flat_uv, True)):
            ev = obj.evaluated_get(depsgraph)
            a = exporter.mesh_arrays(ev)
            me = ev.data
            me.calc_loop_triangles()
            compat.prepare_split_normals(me)
            n = len(me.loop_triangles)
            loops = np.empty(n * 3, np.int32)
            me.loop_triangles.foreach_get("loops", loops)
            vertex = np.empty(n * 3, np.int32)
            me.loop_triangles.foreach_get("vertices", vertex)
            want_n = np.empty((len(me.loops), 3), np.float32)
            me.loops.foreach_get("normal", want_n.ravel())
            want_p = np.empty((len(me.vertices), 3), np.float32)
            me.vertices.foreach_get("co", want_p.ravel())
            idx = a["indices"].astype(np.int64)
            flat = not any(p.use_smooth for p in me.polygons)
            normals_ok = (a["normals"] is None and flat) or (
                a["normals"] is not None and np.allclose(a["normals"][idx], want_n[loops], rtol=0, atol=1e-6))
            uv_ok = not has_uv
            if has_uv:
                want_uv = np.empty((len(me.loops), 2), np.float32)
                me.uv_layers.active.data.foreach_get("uv", want_uv.ravel())
                want_uv[:, 1] = 1 - want_uv[:, 1]
                uv_ok = a["uv"] is not None and np.array_equal(a["uv"][idx], want_uv[loops])
            check(normals_ok and uv_ok and np.array_equal(a["positions"][idx], want_p[vertex]),
                  "%s: every exported corner has Blender's position, %s normal%s (%d triangles, %d vertices from %d)"
                  % (obj.name, "the triangle's own" if a["normals"] is None else "the split", " and UV" if has_uv else "",
                     n, len(a["positions"]), len(me.vertices)))
    finally:
        if exporter is not None:
            lib.ltnRelease(exporter.scene)
        lib.ltnRelease(device)


def test_sensor_fits_and_shift():
    for fit, size, shift in (("HORIZONTAL", (64, 48), (0.1, -0.05)), ("VERTICAL", (64, 48), (0.0, 0.1)),
                             ("AUTO", (48, 64), (-0.1, 0.0))):
        clear_scene()
        room()
        cam = bpy.context.scene.camera.data
        cam.sensor_fit = fit
        cam.shift_x, cam.shift_y = shift
        add_box("block", (-0.5, -0.3, 0), (0.3, 0.5, 0.8), material("white", "diffuse", (0.8, 0.8, 0.8)))
        add_light("POINT", (0, 0, 2.5), 300.0, shadow_soft_size=0.1)
        w, h = size
        name = "camera_%s_%dx%d" % (fit.lower(), w, h)
        d = args.work
        imgs = {}
        for engine in ("LANTERN", "CYCLES"):
            imgs[engine] = [render(engine, os.path.join(d, "%s_%s_%d.exr" % (name, engine, s)), s, width=w, height=h)
                            for s in (1, 2)]
        lm = (imgs["LANTERN"][0] + imgs["LANTERN"][1]) / 2
        cm = (imgs["CYCLES"][0] + imgs["CYCLES"][1]) / 2
        check(lm.shape == cm.shape == (h, w, 3), "%s: image size %s" % (name, lm.shape))
        var = (np.mean((imgs["LANTERN"][0] - imgs["LANTERN"][1]) ** 2) + np.mean((imgs["CYCLES"][0] - imgs["CYCLES"][1]) ** 2)) / 4
        rmse = math.sqrt(np.mean((lm - cm) ** 2))
        check(rmse <= 1.3 * math.sqrt(var), "%s: per-pixel RMSE %.5f within the noise (%.5f): same framing" % (
            name, rmse, 1.3 * math.sqrt(var)))


def test_resolution_and_border():
    clear_scene()
    room()
    add_light("POINT", (0, 0, 2.5), 300.0)
    full = render("LANTERN", os.path.join(args.work, "full.exr"), 3, width=128, height=96, samples=4, percentage=50)
    check(full.shape == (48, 64, 3), "resolution percentage 50%% of 128x96 gives %s" % (full.shape[:2],))
    r = bpy.context.scene.render
    r.use_border, r.use_crop_to_border = True, True
    r.border_min_x, r.border_max_x, r.border_min_y, r.border_max_y = 0.25, 0.75, 0.5, 1.0
    try:
        part = render("LANTERN", os.path.join(args.work, "border.exr"), 3, width=128, height=96, samples=4, percentage=50)
    finally:
        r.use_border = False
    # Blender's pixels go bottom-up: border_min_y 0.5 is rows 24-47, the image's top half.
    expect = full[24:48, 16:48]
    check(part.shape == expect.shape and full.max() > 0 and np.allclose(part, expect, atol=1e-6),
          "render border delivers exactly the border's pixels (%s)" % (part.shape[:2],))


def test_cancel():
    clear_scene()
    room()
    add_light("POINT", (0, 0, 2.5), 300.0)
    sc = bpy.context.scene
    engine = lantern_module("engine")
    # Esc 0.5 s into the render (the engine's hook beside test_break(), which
    # headless Blender never sets).
    engine.esc_after_seconds = 0.5
    sc.lantern.samples = 0
    sc.lantern.time_limit = 60
    sc.render.engine = "LANTERN"
    sc.render.resolution_x, sc.render.resolution_y, sc.render.resolution_percentage = 320, 240, 100
    sc.render.filepath = os.path.join(args.work, "cancel.exr")
    sc.render.image_settings.file_format = "OPEN_EXR"
    t0 = time.time()
    try:
        bpy.ops.render.render(write_still=True)
    finally:
        engine.esc_after_seconds = None
    wall = time.time() - t0
    latency = engine.last_render.get("cancel_latency_seconds", 99)
    check(latency < 0.5, "a cancelled render stops %.3f s after test_break (< 0.5 s); whole render %.2f s" % (latency, wall))
    check(engine.last_render.get("cancelled") is True, "the render reports itself cancelled")
    img = bpy.data.images.load(sc.render.filepath)
    px = np.array(img.pixels[:])
    check(img.size[0] == 320 and np.all(np.isfinite(px)) and px.max() > 0, "the partial image is valid and not empty")
    sc.lantern.time_limit = 0


def test_warnings():
    clear_scene()
    room()
    add_sphere("toon", (0, 0, 0.7), 0.7, material("cartoon", "toon", (0.3, 0.5, 0.9)))
    add_light("POINT", (0, 0, 2.5), 300.0)
    px = render("LANTERN", os.path.join(args.work, "toon.exr"), 1, samples=16)
    warnings = lantern_module("engine").last_render.get("warnings", [])
    check(any("cartoon" in w and "not supported" in w for w in warnings), "an unsupported node renders with a warning: %s" % warnings)
    check(px.max() > 0, "and it renders")
    clear_scene()
    room()
    px = render("LANTERN", os.path.join(args.work, "dark.exr"), 1, samples=4)
    warnings = lantern_module("engine").last_render.get("warnings", [])
    check(px.max() == 0 and any("no lights" in w for w in warnings),
          "a scene without lights renders black with a warning: %s" % warnings)


def test_missing_library():
    scripts = os.path.join(args.work, "scripts_nolib")
    shutil.rmtree(scripts, ignore_errors=True)
    os.makedirs(os.path.join(scripts, "addons"))
    shutil.copytree(args.source, os.path.join(scripts, "addons", "lantern"), ignore=shutil.ignore_patterns("lib", "__pycache__"))
    env = dict(os.environ, BLENDER_USER_SCRIPTS=scripts)
    env.pop("LANTERN_LIBRARY", None)
    p = fresh_blender("import addon_utils, bpy; addon_utils.enable('lantern', default_set=True); "
                      "print('ENABLED', 'lantern' in bpy.context.preferences.addons)", env)
    out = p.stdout
    check(p.returncode == 0 and "ENABLED False" in out and "cannot load its render library" in out and "LANTERN_LIBRARY" in out,
          "a missing library gives a readable error when enabling (exit %d): %s" % (
              p.returncode, [l for l in out.splitlines() if "Lantern" in l][:1]))


def test_command_line():
    """blender -b FILE.blend -E LANTERN -f N and -a, as a render farm runs it.
    PyPI's bpy has no command line: there the same file renders frame 2 and
    then the whole animation through the render operator in a fresh process."""
    blend = os.path.join(args.scenes, "interior.blend")
    setup = ("import addon_utils, bpy; addon_utils.enable('lantern', default_set=True); s = bpy.context.scene; "
             "s.render.resolution_percentage = 10; s.lantern.samples = 4")
    out = os.path.join(args.work, "cli_")
    for flags, frames in ((["-f", "2"], [2]), (["-a"], [1, 2])):
        for f in frames:
            if os.path.exists("%s%04d.png" % (out, f)):
                os.remove("%s%04d.png" % (out, f))
        if AS_MODULE:
            what = "bpy: interior.blend, engine LANTERN, %s" % ("frame 2" if flags[0] == "-f" else "the animation")
            only = "s.frame_start = s.frame_end = 2; " if flags[0] == "-f" else ""
            p = fresh_blender("import bpy; bpy.ops.wm.open_mainfile(filepath=%r); %s; s.render.engine = 'LANTERN'; "
                              "s.render.filepath = %r; s.render.image_settings.file_format = 'PNG'; "
                              "s.render.use_file_extension = True; %sbpy.ops.render.render(animation=True)"
                              % (blend, setup, out, only), os.environ, timeout=300)
        else:
            what = "blender -b interior.blend -E LANTERN %s" % " ".join(flags)
            p = subprocess.run([bpy.app.binary_path, "-b", blend, "--python-expr", setup, "-E", "LANTERN", "-o", out,
                                "-F", "PNG", "-x", "1"] + flags, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               text=True, timeout=300, env=os.environ)
        files = ["%s%04d.png" % (out, f) for f in frames]
        ok = p.returncode == 0 and all(os.path.isfile(f) for f in files)
        # (bpy prints no status line to check for)
        check(ok and (AS_MODULE or "Lantern |" in p.stdout), "%s writes %s" % (what, [os.path.basename(f) for f in files]))
        if not ok:
            print(p.stdout[-3000:])
    a = bpy.data.images.load("%s0001.png" % out)
    b = bpy.data.images.load("%s0002.png" % out)
    pa, pb = np.array(a.pixels[:]), np.array(b.pixels[:])
    check(a.size[0] == 96 and pa.max() > 0 and not np.array_equal(pa, pb),
          "the animation's frames are rendered frame by frame (%dx%d, the camera moves)" % tuple(a.size))


def test_extension():
    """4.2+: the extension package (blender_manifest.toml, the library inside)
    installs into a fresh Blender, which then renders with Lantern."""
    if VERSION < (4, 2, 0):
        print("SKIP test_extension: Blender %s has no extensions (4.2+)" % bpy.app.version_string)
        return
    home = os.path.join(args.work, "extension_home")
    shutil.rmtree(home, ignore_errors=True)
    os.makedirs(home)
    image = os.path.join(args.work, "extension_render.png")
    if os.path.exists(image):
        os.remove(image)
    env = dict(os.environ, BLENDER_USER_RESOURCES=home)
    env.pop("BLENDER_USER_SCRIPTS", None)
    env.pop("LANTERN_LIBRARY", None)
    code = ("import bpy, sys; r = bpy.ops.extensions.package_install_files(filepath=%r, repo='user_default', "
            "enable_on_install=True); print('INSTALLED', r); "
            "print('MODULES', sorted(m for m in sys.modules if m.endswith('.lantern'))); s = bpy.context.scene; "
            "s.render.engine = 'LANTERN'; s.render.resolution_x, s.render.resolution_y = 64, 48; s.lantern.samples = 4; "
            "s.render.filepath = %r; s.render.image_settings.file_format = 'PNG'; bpy.ops.render.render(write_still=True)"
            % (args.extension, image))
    p = fresh_blender(code, env, timeout=300)
    ok = p.returncode == 0 and "INSTALLED {'FINISHED'}" in p.stdout and os.path.isfile(image)
    check(ok and "bl_ext.user_default.lantern" in p.stdout,
          "the extension %s installs (package_install_files) and renders the default scene"
          % os.path.basename(args.extension))
    if not ok:
        print(p.stdout[-3000:])
    if ok:
        img = bpy.data.images.load(image)
        check(img.size[0] == 64 and np.array(img.pixels[:]).reshape(-1, 4)[:, :3].max() > 0,
              "and the image is not black (%dx%d)" % tuple(img.size))


def fresh_blender(code, env, timeout=120):
    """Runs Python `code` in a new Blender process with factory settings:
    `blender -b --factory-startup --python-expr` or, for PyPI's bpy, a new
    interpreter that imports bpy."""
    if AS_MODULE:
        # PyPI's bpy 4.2 crashes on the way out once an add-on has registered a
        # panel (any panel: SpaceType's destructor calls into Python after it
        # has shut down); the process ends before that, as this script does.
        cmd = [sys.executable, "-c", "import bpy; bpy.ops.wm.read_factory_settings(); " + code +
               "\nimport os, sys; sys.stdout.flush(); os._exit(0)"]
    else:
        cmd = [bpy.app.binary_path, "-b", "--factory-startup", "--python-expr", code]
    return subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=timeout)


def main():
    global args
    print("Blender %s%s" % (bpy.app.version_string, " (bpy, the Python module)" if AS_MODULE else ""), flush=True)
    argv = sys.argv[sys.argv.index("--") + 1:]
    ap = argparse.ArgumentParser()
    ap.add_argument("--zip", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--scenes", required=True)
    ap.add_argument("--extension", default="", help="the 4.2+ extension package (build/lantern-blender-extension.zip)")
    ap.add_argument("--only", default="")
    args = ap.parse_args(argv)
    for name in ("zip", "source", "work", "scenes", "extension"):  # Blender's installer wants absolute paths
        if getattr(args, name):
            setattr(args, name, os.path.abspath(getattr(args, name)))
    os.makedirs(args.work, exist_ok=True)
    tests = [test_install_and_enable, test_settings_come_from_the_library, test_light_types, test_material_kinds, test_instancing,
             test_split_normals, test_sensor_fits_and_shift, test_resolution_and_border, test_cancel, test_warnings, test_missing_library,
             test_command_line, test_extension]
    for t in tests:
        if t is test_install_and_enable or not args.only or args.only in t.__name__:
            try:
                t()
            except Exception as e:  # a crash in one case is a failure, not the end
                import traceback
                traceback.print_exc()
                check(False, "%s raised %s" % (t.__name__, e))
    print("%d passed, %d failed" % (passed, failed), flush=True)
    sys.stdout.flush()
    os._exit(1 if failed else 0)


main()
