"""Renders a glTF file with Cycles as Blender's own importer brings it in
(its Principled materials, textures, lights and cameras), for issue 8's
comparison of real files. Run inside Blender:
  blender -b --factory-startup --python tests/cycles/render_imported.py -- \
      MODEL OUT.exr --width 96 --height 72 --samples 256 --seed 1
Cycles settings are scenes/reference/render_cycles.py's (no clamping, box
filter, black world, Standard view). Without a camera in the file, the camera
is Lantern's default: it frames the scene's bounds from the +Z side, slightly
above, with Blender's 50 mm lens (lantern::default_camera)."""
import math
import os
import sys

import bpy
from mathutils import Matrix, Vector

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scenes", "reference"))
import render_cycles  # noqa: E402  (the shared Cycles settings)


def default_camera():
    lo, hi = Vector((1e30,) * 3), Vector((-1e30,) * 3)
    for obj in bpy.data.objects:
        if obj.type != "MESH":
            continue
        for v in obj.data.vertices:
            w = obj.matrix_world @ v.co
            lo = Vector(map(min, lo, w))
            hi = Vector(map(max, hi, w))
    center = (lo + hi) * 0.5
    radius = max(1e-3, 0.5 * (hi - lo).length)
    fov = 0.6911
    dist = radius / math.sin(0.5 * fov) * 1.1
    # glTF's +Z is Blender's -Y after the importer's Y-up conversion
    eye = center + Vector((0.0, -1.0, 0.35)).normalized() * dist
    cam_data = bpy.data.cameras.new("default")
    cam_data.sensor_fit = "AUTO"
    cam_data.angle = fov
    cam = bpy.data.objects.new("default", cam_data)
    bpy.context.scene.collection.objects.link(cam)
    forward = (center - eye).normalized()
    cam.matrix_world = Matrix.Translation(eye) @ forward.to_track_quat("-Z", "Y").to_matrix().to_4x4()
    return cam


def main():
    args = render_cycles.parse_args()
    render_cycles.import_gltf(args.scene)
    for obj in bpy.data.objects:
        if obj.type == "LIGHT" and obj.data.type in ("POINT", "SPOT"):
            obj.data.shadow_soft_size = 0.0  # glTF lights are punctual, as Lantern's
    cams = [o for o in bpy.data.objects if o.type == "CAMERA"]
    if cams:
        cam = cams[0]
        cam.data.sensor_fit = "VERTICAL"  # glTF's yfov
        cam.data.shift_x = cam.data.shift_y = 0.0
    else:
        cam = default_camera()
    cam.data.clip_start = 1e-3
    cam.data.clip_end = 1e4
    bpy.context.scene.camera = cam
    render_cycles.setup_cycles(args)
    bpy.ops.render.render(write_still=True)


if __name__ == "__main__":
    main()
