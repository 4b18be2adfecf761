"""Renders a Lantern glTF scene with Blender Cycles, the independent reference.

Run inside Blender (Debian's 3.4.1):
  blender -b --factory-startup --python scenes/reference/render_cycles.py -- \
      SCENE.gltf OUT.exr --width 256 --height 192 --samples 1024 --seed 1 [--time-limit S]

The settings are the ones shared/BENCHMARKS.md fixes for references: the exact
BSDFs of Lantern's glTF mapping (Diffuse / Glossy / Glass / Principled (GGX)
and Emission, rebuilt here from the glTF JSON and its extras.lantern_bsdf so
the importer's guesses do not matter), box filter 1 px, no clamping, light threshold 0, no denoising,
no adaptive sampling, 32 bounces, caustics on, black world, Standard view
transform, 32-bit linear EXR. Punctual lights are rebuilt with Lantern's units
(I cd -> I/683 W/sr, E lux -> E/683 W/m^2).
"""
import argparse
import json
import math
import sys
import time

import bpy


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser()
    p.add_argument("scene")
    p.add_argument("out")
    p.add_argument("--width", type=int, default=256)
    p.add_argument("--height", type=int, default=192)
    p.add_argument("--samples", type=int, default=1024)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--time-limit", type=float, default=0.0)
    p.add_argument("--threads", type=int, default=0)
    p.add_argument("--max-bounces", type=int, default=32, help="0: direct light only")
    return p.parse_args(argv)


def import_gltf(path):
    import numpy
    if not hasattr(numpy, "bool"):
        numpy.bool = bool  # Blender 3.4's importer still uses the removed alias
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=path)


def lantern_material_kind(m):
    kind = m.get("extras", {}).get("lantern_bsdf")
    if kind:
        return kind
    ext = m.get("extensions", {})
    if ext.get("KHR_materials_transmission", {}).get("transmissionFactor", 0.0) >= 0.5:
        return "glass"
    if m.get("pbrMetallicRoughness", {}).get("metallicFactor", 1.0) >= 0.5:
        return "glossy"
    return "diffuse"


def rebuild_material(mat, m):
    """Replaces the imported node tree with the exact BSDF Lantern uses. A
    Principled material with textures keeps the importer's tree (Principled,
    Image Texture, Normal Map), which is the mapping Lantern follows."""
    pbr = m.get("pbrMetallicRoughness", {})
    ext = m.get("extensions", {})
    ior = ext.get("KHR_materials_ior", {}).get("ior", 1.5)
    if lantern_material_kind(m) == "principled" and ("baseColorTexture" in pbr or "normalTexture" in m):
        # Keep the importer's texture and normal-map nodes; set the
        # Principled inputs to the glTF's values (the importer's Specular
        # differs from the F0 = 0.04 glTF implies).
        for node in mat.node_tree.nodes:
            if node.type == "BSDF_PRINCIPLED":
                node.distribution = "GGX"
                f0 = ((ior - 1) / (ior + 1)) ** 2 * ext.get("KHR_materials_specular", {}).get("specularFactor", 1.0)
                print("LANTERN_CYCLES_IMPORTER_SPECULAR", mat.name, node.inputs["Specular"].default_value)
                node.inputs["Specular"].default_value = min(1.0, f0 / 0.08)
                if not node.inputs["Roughness"].is_linked:
                    node.inputs["Roughness"].default_value = pbr.get("roughnessFactor", 1.0)
                if not node.inputs["Metallic"].is_linked:
                    node.inputs["Metallic"].default_value = pbr.get("metallicFactor", 1.0)
        return
    color = list(pbr.get("baseColorFactor", [1, 1, 1, 1]))[:3] + [1.0]
    roughness = pbr.get("roughnessFactor", 1.0)
    ext = m.get("extensions", {})
    ior = ext.get("KHR_materials_ior", {}).get("ior", 1.5)
    mat.use_nodes = True
    nt = mat.node_tree
    nt.nodes.clear()
    out = nt.nodes.new("ShaderNodeOutputMaterial")
    kind = lantern_material_kind(m)
    if kind == "principled":
        bsdf = nt.nodes.new("ShaderNodeBsdfPrincipled")
        bsdf.distribution = "GGX"
        f0 = ((ior - 1) / (ior + 1)) ** 2 * ext.get("KHR_materials_specular", {}).get("specularFactor", 1.0)
        bsdf.inputs["Base Color"].default_value = color
        bsdf.inputs["Metallic"].default_value = pbr.get("metallicFactor", 1.0)
        bsdf.inputs["Roughness"].default_value = roughness
        bsdf.inputs["Specular"].default_value = min(1.0, f0 / 0.08)
        bsdf.inputs["Transmission"].default_value = ext.get("KHR_materials_transmission", {}).get("transmissionFactor", 0.0)
        bsdf.inputs["IOR"].default_value = ior
    elif kind == "glass":
        bsdf = nt.nodes.new("ShaderNodeBsdfGlass")
        bsdf.distribution = "SHARP" if roughness == 0 else "GGX"
        bsdf.inputs["Roughness"].default_value = roughness
        bsdf.inputs["IOR"].default_value = ior
    elif kind == "glossy":
        bsdf = nt.nodes.new("ShaderNodeBsdfGlossy")
        bsdf.distribution = "SHARP" if roughness == 0 else "GGX"
        bsdf.inputs["Roughness"].default_value = roughness
    else:
        bsdf = nt.nodes.new("ShaderNodeBsdfDiffuse")
        bsdf.inputs["Roughness"].default_value = 0.0
    if kind != "principled":
        bsdf.inputs["Color"].default_value = color
    shader = bsdf.outputs[0]
    emissive = m.get("emissiveFactor", [0, 0, 0])
    strength = ext.get("KHR_materials_emissive_strength", {}).get("emissiveStrength", 1.0)
    if max(emissive) > 0:
        em = nt.nodes.new("ShaderNodeEmission")
        em.inputs["Color"].default_value = list(emissive) + [1.0]
        em.inputs["Strength"].default_value = strength
        add = nt.nodes.new("ShaderNodeAddShader")
        nt.links.new(shader, add.inputs[0])
        nt.links.new(em.outputs[0], add.inputs[1])
        shader = add.outputs[0]
    nt.links.new(shader, out.inputs["Surface"])


def rebuild_lights(doc):
    lights = doc.get("extensions", {}).get("KHR_lights_punctual", {}).get("lights", [])
    by_name = {l.get("name", ""): l for l in lights}
    for obj in bpy.data.objects:
        if obj.type != "LIGHT":
            continue
        src = by_name.get(obj.data.name) or by_name.get(obj.name)
        if src is None:
            raise SystemExit("light %s not found in the glTF" % obj.name)
        color = src.get("color", [1, 1, 1])
        obj.data.color = color
        if src["type"] == "directional":
            obj.data.energy = src.get("intensity", 1.0) / 683.0
            obj.data.angle = math.radians(0.526)
        else:
            obj.data.energy = src.get("intensity", 1.0) / 683.0 * 4.0 * math.pi
            obj.data.shadow_soft_size = 0.0
            if src["type"] == "spot":
                outer = src.get("spot", {}).get("outerConeAngle", math.pi / 4)
                inner = src.get("spot", {}).get("innerConeAngle", 0.0)
                obj.data.spot_size = 2 * outer
                obj.data.spot_blend = 1.0 - inner / outer


def setup_camera(doc):
    cams = [o for o in bpy.data.objects if o.type == "CAMERA"]
    if not cams:
        raise SystemExit("the scene has no camera")
    cam = cams[0]
    src = doc["cameras"][0]["perspective"]
    cam.data.sensor_fit = "VERTICAL"
    cam.data.angle_y = src["yfov"]
    cam.data.clip_start = 1e-3
    cam.data.clip_end = 1e4
    cam.data.shift_x = cam.data.shift_y = 0.0
    bpy.context.scene.camera = cam


def setup_cycles(args):
    scene = bpy.context.scene
    scene.render.engine = "CYCLES"
    c = scene.cycles
    c.device = "CPU"
    c.samples = args.samples
    c.seed = args.seed
    c.use_adaptive_sampling = False
    c.pixel_filter_type = "BOX"
    c.filter_width = 1.0
    c.sample_clamp_direct = 0.0
    c.sample_clamp_indirect = 0.0
    c.light_sampling_threshold = 0.0
    c.use_denoising = False
    c.blur_glossy = 0.0
    c.caustics_reflective = True
    c.caustics_refractive = True
    for attr in ("max_bounces", "diffuse_bounces", "glossy_bounces", "transmission_bounces",
                 "transparent_max_bounces", "volume_bounces"):
        setattr(c, attr, args.max_bounces)
    c.time_limit = args.time_limit
    for vl in scene.view_layers:
        vl.cycles.use_denoising = False
    if args.threads > 0:
        scene.render.threads_mode = "FIXED"
        scene.render.threads = args.threads
    world = bpy.data.worlds.new("black")
    world.use_nodes = False
    world.color = (0, 0, 0)
    scene.world = world
    scene.view_settings.view_transform = "Standard"
    scene.view_settings.look = "None"
    scene.view_settings.exposure = 0.0
    scene.view_settings.gamma = 1.0
    r = scene.render
    r.resolution_x, r.resolution_y, r.resolution_percentage = args.width, args.height, 100
    r.film_transparent = False
    r.image_settings.file_format = "OPEN_EXR"
    r.image_settings.color_depth = "32"
    r.image_settings.color_mode = "RGBA"
    r.use_file_extension = False
    r.filepath = args.out


def main():
    args = parse_args()
    with open(args.scene) as f:
        doc = json.load(f)
    import_gltf(args.scene)
    for m in doc.get("materials", []):
        mat = bpy.data.materials.get(m["name"])
        if mat is None:
            raise SystemExit("material %s was not imported" % m["name"])
        rebuild_material(mat, m)
    rebuild_lights(doc)
    setup_camera(doc)
    setup_cycles(args)
    t0 = time.time()
    bpy.ops.render.render(write_still=True)
    print("LANTERN_CYCLES_RENDER_SECONDS %.3f" % (time.time() - t0))


if __name__ == "__main__":
    main()
