"""The Blender add-on's costs (issue 5), measured inside headless Blender:

  blender -b --factory-startup --python bench/blender_addon.py -- \
      --zip build/lantern-blender-addon.zip --lantern build/bin/lantern
  .venv/bpy-5.0/bin/python bench/blender_addon.py -- --zip ... --lantern ...   (PyPI's bpy)

1. exporting a 1M-triangle scene (depsgraph -> C API; Lantern's BVH build apart): a flat grid, the
   same with auto smooth, then also image-textured (UVs), and a curved auto-smooth sphere;
2. time from F12 (bpy.ops.render.render) to the first pixels in the Render Result;
3. Blender-side overhead against the CLI on the same scene: scenes/glossy-interior.gltf
   imported into Blender and rendered by Lantern there, against `lantern render`
   of the same file, same size and samples; wall times, best of 3. (Its
   materials are all Principled, which Blender's importer brings in as they
   are; cornell-glass's Lambert walls would come back as Principled, a
   different and costlier render than the CLI's.)
Writes bench/results/blender_addon.md (Blender 3.4) or blender_addon_X.Y.md
(any other version, X.Y its major and minor).
"""
import argparse
import os
import subprocess
import sys
import time

import bpy
import addon_utils  # after bpy: PyPI's bpy puts Blender's own modules on the path

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def setup_lantern(width, height, spp):
    sc = bpy.context.scene
    sc.render.engine = "LANTERN"
    sc.render.resolution_x, sc.render.resolution_y, sc.render.resolution_percentage = width, height, 100
    sc.lantern.samples = spp
    sc.lantern.integrator = "path"
    sc.render.filepath = "/tmp/lantern_bench.exr"
    sc.render.image_settings.file_format = "OPEN_EXR"


def best_render(engine):
    """Renders three times; the run with the shortest export."""
    best = None
    for _ in range(3):
        bpy.ops.render.render()
        r = dict(engine.last_render)
        if best is None or r["export_seconds"] < best["export_seconds"]:
            best = r
    return best


def main():
    argv = sys.argv[sys.argv.index("--") + 1:]
    ap = argparse.ArgumentParser()
    ap.add_argument("--zip", required=True)
    ap.add_argument("--lantern", required=True)
    ap.add_argument("--export-only", action="store_true", help="measure 1 and 2 only (the export targets)")
    args = ap.parse_args(argv)
    bpy.ops.preferences.addon_install(filepath=args.zip, overwrite=True)
    addon_utils.enable("lantern", default_set=True)
    from lantern import compat, engine
    rows = []

    # 1 + 2: a 1M-triangle grid under a sun, 640x480, 1 spp.
    bpy.ops.wm.read_homefile(use_empty=False)
    addon_utils.enable("lantern", default_set=True)
    bpy.ops.mesh.primitive_grid_add(x_subdivisions=708, y_subdivisions=708, size=6, location=(0, 0, -1))
    setup_lantern(640, 480, 4)
    best = best_render(engine)
    rows.append(("export of %d flat-shaded triangles (Blender -> C API)" % best["triangles"],
                 "%.3f s" % best["convert_seconds"], "target < 1 s"))
    rows.append(("then Lantern's scene commit (validation, BVH build)",
                 "%.3f s" % (best["export_seconds"] - best["convert_seconds"]), ""))
    rows.append(("F12 to first pixels, 1M triangles, 640x480", "%.3f s" % best["first_pixels_seconds"], ""))
    # The same grid with auto smooth: split normals, every triangle its own vertices.
    grid = bpy.context.active_object
    compat.set_auto_smooth(grid)
    best = best_render(engine)
    rows.append(("export of the same with auto smooth (split normals)", "%.3f s" % best["convert_seconds"],
                 "target < 1 s"))
    # The same grid with an image texture: UVs per face corner too.
    img = bpy.data.images.new("bench_texture", 64, 64)
    img.filepath_raw = "/tmp/lantern_bench_texture.png"
    img.file_format = "PNG"
    img.save()
    mat = bpy.data.materials.new("bench_textured")
    if bpy.app.version < (5, 0, 0):  # 5.0: always, and the property is deprecated
        mat.use_nodes = True
    tex = mat.node_tree.nodes.new("ShaderNodeTexImage")
    tex.image = img
    mat.node_tree.links.new(tex.outputs["Color"], mat.node_tree.nodes["Principled BSDF"].inputs["Base Color"])
    grid.data.materials.append(mat)
    best = best_render(engine)
    rows.append(("export of the same, auto smooth and image-textured (split normals and UVs)",
                 "%.3f s" % best["convert_seconds"], "target < 1 s"))
    # A curved auto-smooth mesh: every vertex has its own normal, shared by its corners.
    bpy.data.objects.remove(grid)
    bpy.ops.mesh.primitive_uv_sphere_add(segments=1002, ring_count=500, radius=2, location=(0, 0, 0))
    sphere = bpy.context.active_object
    compat.set_auto_smooth(sphere)
    best = best_render(engine)
    rows.append(("export of a %d-triangle UV sphere with auto smooth (curved)" % best["triangles"],
                 "%.3f s" % best["convert_seconds"], "target < 1 s"))

    # 3: the same glTF through Blender and through the CLI.
    if args.export_only:
        finish(rows)
    scene = os.path.join(ROOT, "scenes", "glossy-interior.gltf")
    import numpy
    if not hasattr(numpy, "bool"):
        numpy.bool = bool
    bpy.ops.wm.read_factory_settings(use_empty=True)
    addon_utils.enable("lantern", default_set=True)
    bpy.ops.import_scene.gltf(filepath=scene)
    bpy.context.scene.camera = next(o for o in bpy.context.scene.objects if o.type == "CAMERA")
    setup_lantern(640, 480, 64)
    # Interleaved, Blender then CLI, three times: this machine's speed drifts
    # by 10% between minutes, which back-to-back blocks of runs would read as overhead.
    blender_wall, cli_wall = [], []
    for _ in range(3):
        t0 = time.perf_counter()
        bpy.ops.render.render(write_still=True)
        blender_wall.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        subprocess.run([args.lantern, "render", scene, "-o", "/tmp/lantern_bench_cli.exr", "--width", "640", "--height",
                        "480", "--spp", "64", "-q"], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        cli_wall.append(time.perf_counter() - t0)
    print("Blender runs %s s, CLI runs %s s" % (["%.2f" % x for x in blender_wall], ["%.2f" % x for x in cli_wall]), flush=True)
    b, c = min(blender_wall), min(cli_wall)
    rows.append(("glossy-interior 640x480 64 spp in Blender (F12 to done)", "%.2f s" % b, ""))
    rows.append(("the same with the CLI (process start to image written)", "%.2f s" % c, ""))
    rows.append(("Blender-side overhead", "%+.1f%%" % (100 * (b - c) / c), "target <= 10%"))
    finish(rows)


def finish(rows):
    """Writes the table (this version's file) and ends Blender."""
    where = "Blender %s%s" % (bpy.app.version_string, " (PyPI's bpy)" if not bpy.app.binary_path else "")
    lines = ["# The Blender add-on's costs", "",
             "Measured inside headless %s on this 2-core machine by bench/blender_addon.py; best of 3 (renders interleaved with the CLI's)." % where, "",
             "| what | measured | note |", "|---|---|---|"] + ["| %s | %s | %s |" % r for r in rows]
    text = "\n".join(lines) + "\n"
    v = bpy.app.version
    name = "blender_addon.md" if v[:2] == (3, 4) else "blender_addon_%d.%d.md" % v[:2]
    with open(os.path.join(ROOT, "bench", "results", name), "w") as f:
        f.write(text)
    print(text, flush=True)
    os._exit(0)


main()
