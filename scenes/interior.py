"""Builds scenes/interior.blend: a furnished room for Lantern in Blender.

  blender -b --factory-startup --python scenes/interior.py [-- OUT.blend]

A 6 x 4 x 2.8 m room with a doorway to a second, lamp-lit room; lamps of
every type (point, spot, square / disk / rectangle area, a sun through the
window, an emissive ceiling panel), a glass sphere, a mirror, a textured-free
Principled table and a collection-instanced row of chairs; Lantern as the
render engine (photon integrator, photon-guided direct light) and a camera
with Cycles' defaults. Open it and press F12, or
  blender -b scenes/interior.blend -E LANTERN -f 1
"""
import math
import os
import sys

import bpy

HERE = os.path.dirname(os.path.abspath(__file__))


def material(name, kind, color=(0.8, 0.8, 0.8), **inputs):
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    nt = m.node_tree
    bsdf = nt.nodes.get("Principled BSDF")
    out = nt.nodes.get("Material Output")
    if kind == "principled":
        bsdf.inputs["Base Color"].default_value = tuple(color) + (1,)
        for k, v in inputs.items():
            bsdf.inputs[k].default_value = v
        return m
    nt.nodes.remove(bsdf)
    node = nt.nodes.new({"glass": "ShaderNodeBsdfGlass", "glossy": "ShaderNodeBsdfGlossy",
                         "emission": "ShaderNodeEmission", "diffuse": "ShaderNodeBsdfDiffuse"}[kind])
    node.inputs["Color"].default_value = tuple(color) + (1,)
    if kind in ("glass", "glossy"):
        node.distribution = "SHARP"
    for k, v in inputs.items():
        node.inputs[k].default_value = v
    nt.links.new(node.outputs[0], out.inputs["Surface"])
    return m


def box(name, lo, hi, mat, inward=False, collection=None):
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    v = [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0), (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]
    f = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (2, 3, 7, 6), (1, 2, 6, 5), (0, 4, 7, 3)]
    if inward:
        f = [tuple(reversed(q)) for q in f]
    me = bpy.data.meshes.new(name)
    me.from_pydata(v, [], f)
    me.materials.append(mat)
    obj = bpy.data.objects.new(name, me)
    (collection or bpy.context.scene.collection).objects.link(obj)
    return obj


def quad(name, corners, mat):
    me = bpy.data.meshes.new(name)
    me.from_pydata(corners, [], [(0, 1, 2, 3)])
    me.materials.append(mat)
    obj = bpy.data.objects.new(name, me)
    bpy.context.scene.collection.objects.link(obj)
    return obj


def light(kind, name, loc, energy, rotation=(0, 0, 0), color=(1, 1, 1), **props):
    data = bpy.data.lights.new(name, kind)
    data.energy = energy
    data.color = color
    for k, v in props.items():
        setattr(data, k, v)
    obj = bpy.data.objects.new(name, data)
    obj.location = loc
    obj.rotation_euler = rotation
    bpy.context.scene.collection.objects.link(obj)
    return obj


def build():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    sc = bpy.context.scene
    wall = material("wall", "principled", (0.75, 0.73, 0.7), Roughness=0.5, Specular=0.0)
    floor = material("floor", "principled", (0.45, 0.32, 0.22), Roughness=0.5, Specular=0.0)
    # Main room x 0..6, y 0..4, z 0..2.8; a second room x 6..9 behind a doorway.
    quad("floor", [(0, 0, 0), (9, 0, 0), (9, 4, 0), (0, 4, 0)], floor)
    quad("ceiling", [(0, 0, 2.8), (0, 4, 2.8), (9, 4, 2.8), (9, 0, 2.8)], wall)
    quad("wall_back", [(0, 4, 0), (9, 4, 0), (9, 4, 2.8), (0, 4, 2.8)], wall)
    quad("wall_front", [(0, 0, 0), (0, 0, 2.8), (9, 0, 2.8), (9, 0, 0)], wall)
    quad("wall_far", [(9, 0, 0), (9, 0, 2.8), (9, 4, 2.8), (9, 4, 0)], wall)
    # left wall with a window (y 1.5..2.5, z 1..2)
    for c in ([(0, 0, 0), (0, 4, 0), (0, 4, 1), (0, 0, 1)], [(0, 0, 2), (0, 4, 2), (0, 4, 2.8), (0, 0, 2.8)],
              [(0, 0, 1), (0, 1.5, 1), (0, 1.5, 2), (0, 0, 2)], [(0, 2.5, 1), (0, 4, 1), (0, 4, 2), (0, 2.5, 2)]):
        quad("wall_left", c, wall)
    # dividing wall at x = 6 with a doorway (y 1.6..2.6, up to z 2.1)
    for c in ([(6, 0, 0), (6, 0, 2.8), (6, 1.6, 2.8), (6, 1.6, 0)], [(6, 2.6, 0), (6, 2.6, 2.8), (6, 4, 2.8), (6, 4, 0)],
              [(6, 1.6, 2.1), (6, 1.6, 2.8), (6, 2.6, 2.8), (6, 2.6, 2.1)]):
        quad("wall_door", c, wall)
    table = material("table", "principled", (0.6, 0.6, 0.62), Roughness=0.5, Specular=0.0)
    box("table_top", (2.2, 1.4, 0.72), (3.8, 2.6, 0.78), table)
    for x, y in ((2.3, 1.5), (3.6, 1.5), (2.3, 2.4), (3.6, 2.4)):
        box("table_leg", (x, y, 0), (x + 0.1, y + 0.1, 0.72), table)
    glass = material("glass", "glass", (1, 1, 1), IOR=1.5)
    bpy.ops.mesh.primitive_uv_sphere_add(segments=48, ring_count=24, radius=0.22, location=(3.0, 2.0, 1.0))
    ball = bpy.context.active_object
    ball.data.materials.append(glass)
    bpy.ops.object.shade_smooth()
    mirror = material("mirror", "glossy", (0.92, 0.92, 0.92))
    quad("mirror", [(1.0, 3.98, 0.6), (2.2, 3.98, 0.6), (2.2, 3.98, 2.0), (1.0, 3.98, 2.0)], mirror)
    # A row of chairs: one chair collection, instanced three times.
    chairs = bpy.data.collections.new("chair")
    seat = material("seat", "principled", (0.2, 0.3, 0.6), Roughness=0.5, Specular=0.0)
    box("seat", (0, 0, 0.42), (0.45, 0.45, 0.47), seat, collection=chairs)
    box("back", (0, 0.4, 0.47), (0.45, 0.45, 0.95), seat, collection=chairs)
    for k, loc in enumerate(((4.3, 1.2, 0), (4.3, 2.2, 0), (1.3, 1.6, 0))):
        inst = bpy.data.objects.new("chair_%d" % k, None)
        inst.instance_type = "COLLECTION"
        inst.instance_collection = chairs
        inst.location = loc
        sc.collection.objects.link(inst)
    # Lamps of every type.
    light("POINT", "bulb", (4.8, 3.3, 2.2), 60.0, color=(1.0, 0.85, 0.65), shadow_soft_size=0.05)
    light("SPOT", "spot", (3.0, 2.0, 2.7), 150.0, spot_size=math.radians(50), spot_blend=0.3, shadow_soft_size=0.05)
    light("AREA", "panel", (1.2, 0.8, 2.78), 80.0, shape="SQUARE", size=0.6)
    light("AREA", "disk", (5.0, 0.6, 2.78), 60.0, shape="DISK", size=0.4, color=(0.9, 0.95, 1.0))
    light("AREA", "strip", (7.5, 2.0, 2.78), 200.0, shape="RECTANGLE", size=1.2, size_y=0.3)
    light("SUN", "sun", (-3, 2, 4), 4.0, rotation=(math.radians(60), 0, math.radians(-90)), angle=math.radians(2))
    box("ceiling_lamp", (7.0, 3.2, 2.7), (8.0, 3.5, 2.75), material("lamp", "emission", (1.0, 0.9, 0.8), Strength=8.0))
    cam_data = bpy.data.cameras.new("camera")
    cam_data.lens = 24
    cam = bpy.data.objects.new("camera", cam_data)
    cam.location = (5.6, 0.35, 1.55)
    cam.rotation_euler = (math.radians(82), 0, math.radians(58))
    sc.collection.objects.link(cam)
    sc.camera = cam
    world = bpy.data.worlds.new("night")
    world.use_nodes = False
    world.color = (0.01, 0.012, 0.02)
    sc.world = world
    r = sc.render
    r.resolution_x, r.resolution_y, r.resolution_percentage = 960, 540, 100
    sc.view_settings.view_transform = "Standard"
    r.engine = "CYCLES"  # Lantern takes over once the add-on is enabled (see below)
    sc.frame_start, sc.frame_end = 1, 2
    # Frame 2 moves the camera a little: `-a` renders an animation.
    cam.keyframe_insert("location", frame=1)
    cam.location = (5.5, 0.5, 1.5)
    cam.keyframe_insert("location", frame=2)
    try:
        import addon_utils
        addon_utils.enable("lantern", default_set=False)
        r.engine = "LANTERN"
        sc.lantern.integrator = "path"
        sc.lantern.samples = 64
    except Exception as e:  # the add-on is optional for building the file
        print("note: Lantern add-on not enabled (%s); the file's engine stays Cycles" % e)


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    out = argv[0] if argv else os.path.join(HERE, "interior.blend")
    build()
    bpy.ops.wm.save_as_mainfile(filepath=out, compress=True)
    print("wrote", out)


main()
