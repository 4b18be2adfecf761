"""Blender depsgraph -> Lantern scene, through the C API only.

What Cycles would render is what Lantern gets: every visible object
instance (collection instances, particles, geometry-node instances) with its
evaluated mesh (modifiers applied), per-triangle materials and split
normals; lights, world and camera converted with Cycles' conventions
(BLENDER.md in the project's docs). Blender 3.4 to 5.x: what differs
between versions is asked of compat.py. Meshes are read with foreach_get into
numpy and handed to the library without Python loops, so a 1M-triangle
scene exports in well under a second.
"""
import ctypes
import math

import numpy as np

from . import _lib, compat


def _bytes(s):
    return s.encode("utf-8")


def _column_major(m):
    """A mathutils 4x4 Matrix as 16 floats, column by column (the C API's layout)."""
    return [m[r][c] for c in range(4) for r in range(4)]


def _as_ptr(a, ctype):
    return a.ctypes.data_as(ctypes.POINTER(ctype))


class Exporter:
    """Builds one committed LTNScene from a depsgraph. `warn(text)` collects
    what a user should know (unsupported nodes, missing textures, ...),
    each message once."""

    def __init__(self, device, depsgraph, warn):
        self.lib = _lib.load()
        self.device = device
        self.depsgraph = depsgraph
        self._warned = set()
        self._warn = warn
        self.scene = self.lib.ltnNewScene(device)
        if not self.scene:
            _lib.check(1, "cannot create a scene")
        self.materials = {}   # Blender material (or None) -> scene material index
        self.mesh_cache = {}  # evaluated object name -> numpy arrays
        self._texture_use = {}
        self.triangles = 0
        self.convert_seconds = 0.0
        self.handles = []     # objects to release once the scene is committed

    def warn(self, text):
        if text not in self._warned:
            self._warned.add(text)
            self._warn(text)

    # ---- parameters -------------------------------------------------------
    def _set(self, obj, name, value):
        lib = self.lib
        if isinstance(value, bool):
            code = lib.ltnSetBool(obj, _bytes(name), int(value))
        elif isinstance(value, int):
            code = lib.ltnSetInt(obj, _bytes(name), value)
        elif isinstance(value, float):
            code = lib.ltnSetFloat(obj, _bytes(name), value)
        elif isinstance(value, str):
            code = lib.ltnSetString(obj, _bytes(name), _bytes(value))
        elif len(value) == 3:
            code = lib.ltnSetFloat3(obj, _bytes(name), float(value[0]), float(value[1]), float(value[2]))
        else:
            arr = (ctypes.c_float * len(value))(*value)
            code = lib.ltnSetFloatArray(obj, _bytes(name), arr, len(value))
        _lib.check(code, "parameter %s" % name)

    def _commit(self, obj, what):
        _lib.check(self.lib.ltnCommit(obj), what)

    def _keep(self, handle, what):
        if not handle:
            _, message = _lib.last_error()
            raise _lib.LanternError(what, 1, message)
        self.handles.append(handle)
        return handle

    # ---- materials --------------------------------------------------------
    def material_index(self, mat):
        if mat in self.materials:
            return self.materials[mat]
        kind, params = self.translate_material(mat)
        m = self._keep(self.lib.ltnNewMaterial(self.device, _bytes(kind)), "material")
        for k, v in params.items():
            self._set(m, k, v)
        self._commit(m, "material '%s'" % (mat.name if mat else "default"))
        index = self.lib.ltnSceneAttachMaterial(self.scene, m)
        if index < 0:
            _lib.check(1, "attach material")
        self.materials[mat] = index
        return index

    def _input(self, node, name, mat):
        """An input's value; a linked input warns and falls back to its default,
        except Base Color from an Image Texture, which becomes the texture."""
        sock = node.inputs.get(name)
        if sock is None:
            return None
        if sock.is_linked:
            src = sock.links[0].from_node
            if name in ("Base Color", "Color") and src.type == "TEX_IMAGE" and src.image is not None:
                return ("texture", src.image)
            self.warn("material '%s': input '%s' is driven by a %s node, which Lantern does not evaluate; "
                      "its own value is used" % (mat.name, name, src.bl_idname))
        v = sock.default_value
        try:
            return tuple(v)[:3]
        except TypeError:
            return float(v)

    def _texture_path(self, image, mat):
        import bpy
        if image.packed_file is not None or not image.filepath:
            self.warn("material '%s': image '%s' is packed or generated; Lantern reads textures from files, "
                      "so the colour is used instead" % (mat.name, image.name))
            return None
        return bpy.path.abspath(image.filepath, library=image.library)

    def _color(self, value, params, mat):
        if isinstance(value, tuple) and value and value[0] == "texture":
            path = self._texture_path(value[1], mat)
            if path:
                params["base_color_texture"] = path
            return (1.0, 1.0, 1.0)
        return value

    def uses_texture(self, mat):
        """Whether the material reads an image texture (its mesh then needs UVs)."""
        if mat not in self._texture_use:
            self._texture_use[mat] = any(k.endswith("_texture") for k in self.translate_material(mat)[1])
        return self._texture_use[mat]

    @staticmethod
    def _image_into(node, name, output=None):
        """The Image Texture node linked straight into input `name` (from its
        `output` socket, when given), or None."""
        sock = node.inputs.get(name)
        if sock is None or not sock.is_linked:
            return None
        link = sock.links[0]
        src = link.from_node
        if src.type != "TEX_IMAGE" or src.image is None or (output and link.from_socket.name != output):
            return None
        return src

    def _principled_maps(self, node, params, mat):
        """Principled's Normal (through a tangent-space Normal Map node),
        Emission (4.x: Emission Color) and Alpha inputs: image textures where
        Lantern reads them, values otherwise. Returns what it handled
        ("Normal", "Alpha", and "Emission" for an emission image)."""
        handled = {"Normal", "Alpha"}
        if node.inputs["Normal"].is_linked:
            nm = node.inputs["Normal"].links[0].from_node
            img = self._image_into(nm, "Color") if nm.type == "NORMAL_MAP" else None
            path = self._texture_path(img.image, mat) if img is not None and nm.space == "TANGENT" else None
            if path:
                params["normal_texture"] = path
                params["normal_strength"] = float(nm.inputs["Strength"].default_value)
            else:
                self.warn("material '%s': its Normal input is not a tangent-space Normal Map of an image; ignored" % mat.name)
        img = self._image_into(node, compat.principled_input("emission"), "Color")
        if img is not None:
            path = self._texture_path(img.image, mat)
            strength = self._input(node, "Emission Strength", mat)
            if path and strength > 0:
                params["emission_texture"] = path
                params["emission"] = (1.0, 1.0, 1.0)
                params["emission_strength"] = strength
            handled.add("Emission")
        alpha_sock = node.inputs["Alpha"]
        if alpha_sock.is_linked:
            base = self._image_into(node, "Base Color")
            img = self._image_into(node, "Alpha", "Alpha")
            if img is not None and base is not None and img.image == base.image and "base_color_texture" in params:
                params["alpha_mode"] = "blend"  # Cycles treats alpha stochastically, whatever the blend mode
            else:
                self.warn("material '%s': Alpha is driven by something other than the base colour image's alpha; "
                          "rendered opaque" % mat.name)
        elif alpha_sock.default_value < 1:
            params["alpha"] = max(0.0, float(alpha_sock.default_value))
            params["alpha_mode"] = "blend"
        return handled

    def _principled_v1(self, node, mat):
        """Blender 3.x's Principled BSDF: Lantern's "principled"."""
        params = {}
        params["base_color"] = self._color(self._input(node, "Base Color", mat), params, mat)
        for name, key in (("Metallic", "metallic"), ("Specular", "specular"), ("Roughness", "roughness"),
                          ("Transmission", "transmission"), ("Transmission Roughness", "transmission_roughness")):
            params[key] = min(1.0, max(0.0, float(self._input(node, name, mat))))
        params["ior"] = self._input(node, "IOR", mat)
        self._principled_emission(node, params, mat)
        ignored = [name for name in ("Subsurface", "Specular Tint", "Anisotropic", "Sheen", "Clearcoat")
                   if self._input(node, name, mat) > 0]
        if ignored:
            self.warn("material '%s': Principled %s not supported yet: ignored" % (mat.name, ", ".join(ignored)))
        if node.distribution != "GGX":
            self.warn("material '%s': Principled %s rendered as GGX" % (mat.name, node.distribution))
        return "principled", params

    def _principled_v2(self, node, mat):
        """Blender 4.x's Principled BSDF: Lantern's "principled_v2", its
        inputs by their C API names (Blender's, in snake case)."""
        params = {}
        params["base_color"] = self._color(self._input(node, "Base Color", mat), params, mat)
        for name, key in (("Metallic", "metallic"), ("Roughness", "roughness"), ("Transmission Weight", "transmission"),
                          ("Specular IOR Level", "specular_ior_level"), ("Coat Weight", "coat_weight"),
                          ("Coat Roughness", "coat_roughness"), ("Sheen Weight", "sheen_weight"),
                          ("Sheen Roughness", "sheen_roughness"), ("Subsurface Weight", "subsurface_weight")):
            params[key] = min(1.0, max(0.0, float(self._input(node, name, mat))))
        params["ior"] = max(1e-5, float(self._input(node, "IOR", mat)))
        params["coat_ior"] = max(1.0, float(self._input(node, "Coat IOR", mat)))
        for name, key in (("Specular Tint", "specular_tint"), ("Coat Tint", "coat_tint"), ("Sheen Tint", "sheen_tint")):
            params[key] = tuple(max(0.0, float(c)) for c in self._input(node, name, mat))
        self._principled_emission(node, params, mat)
        ignored = [name for name in ("Anisotropic", "Thin Film Thickness", "Diffuse Roughness")
                   if name in node.inputs and self._input(node, name, mat) > 0]
        if node.inputs.get("Coat Normal") is not None and node.inputs["Coat Normal"].is_linked:
            ignored.append("Coat Normal")
        if ignored:
            self.warn("material '%s': Principled %s not supported yet: ignored" % (mat.name, ", ".join(ignored)))
        if node.distribution != "MULTI_GGX":
            self.warn("material '%s': Principled %s rendered as Multiscatter GGX" % (mat.name, node.distribution))
        return "principled_v2", params

    def _principled_emission(self, node, params, mat):
        """Normal map, alpha and emission, the same in v1 and v2 (by each one's names)."""
        if "Emission" in self._principled_maps(node, params, mat):
            return
        emission = self._input(node, compat.principled_input("emission"), mat)
        strength = self._input(node, "Emission Strength", mat)
        if max(emission) > 0 and strength > 0:
            params["emission"] = emission
            params["emission_strength"] = strength

    def translate_material(self, mat):
        """(kind, parameters) for a Blender material: Principled, Diffuse,
        Glossy and Glass (with their roughness; GGX) and Emission; anything
        else is diffuse with the material's colour, with one warning."""
        if mat is None:
            return "diffuse", {"base_color": (0.8, 0.8, 0.8)}
        fallback = ("diffuse", {"base_color": tuple(mat.diffuse_color)[:3]})
        if not compat.uses_nodes(mat):
            return fallback
        out = mat.node_tree.get_output_node("CYCLES")
        if out is None or not out.inputs["Surface"].is_linked:
            self.warn("material '%s' has no surface shader connected: rendered diffuse" % mat.name)
            return fallback
        node = out.inputs["Surface"].links[0].from_node
        params = {}
        t = node.type
        if t == "BSDF_PRINCIPLED":
            return self._principled_v2(node, mat) if compat.principled_v2() else self._principled_v1(node, mat)
        if t == "BSDF_DIFFUSE":
            params["base_color"] = self._color(self._input(node, "Color", mat), params, mat)
            if self._input(node, "Roughness", mat) > 0:
                self.warn("material '%s': Diffuse roughness (Oren-Nayar) is not supported: rendered Lambert" % mat.name)
            return "diffuse", params
        if t in ("BSDF_GLOSSY", "BSDF_GLASS"):
            params["base_color"] = self._color(self._input(node, "Color", mat), params, mat)
            sharp = node.distribution == "SHARP"
            params["roughness"] = 0.0 if sharp else min(1.0, max(0.0, float(self._input(node, "Roughness", mat))))
            if not sharp and node.distribution != "GGX" and params["roughness"] > 0:
                self.warn("material '%s': %s distribution rendered as GGX" % (mat.name, node.distribution))
            if t == "BSDF_GLASS":
                params["ior"] = self._input(node, "IOR", mat)
                return "glass", params
            return "glossy", params
        if t == "EMISSION":
            color = self._input(node, "Color", mat)
            strength = self._input(node, "Strength", mat)
            return "diffuse", {"base_color": (0.0, 0.0, 0.0), "emission": color, "emission_strength": strength}
        self.warn("material '%s': the %s node is not supported; rendered diffuse with the material's colour"
                  % (mat.name, node.bl_idname))
        return fallback

    # ---- meshes -----------------------------------------------------------
    def mesh_arrays(self, obj):
        key = obj.name
        if key in self.mesh_cache:
            return self.mesh_cache[key]
        # An evaluated mesh object's data already is its evaluated mesh
        # (modifiers applied): reading it directly saves to_mesh's copy, a
        # fifth of the export of a 1M-triangle mesh. Curves, text and the
        # like still go through to_mesh.
        borrowed = obj.type == "MESH" and obj.data is not None
        try:
            me = obj.data if borrowed else obj.to_mesh()
        except RuntimeError:
            me = None
        if me is None:
            self.mesh_cache[key] = None
            return None
        try:
            me.calc_loop_triangles()
            n = len(me.loop_triangles)
            if n == 0:
                self.mesh_cache[key] = None
                return None
            co = np.empty(len(me.vertices) * 3, np.float32)
            me.vertices.foreach_get("co", co)
            slots = [s.material for s in obj.material_slots]
            mat = np.zeros(n, np.int32)
            if len(slots) > 1:  # one slot or none: every triangle uses slot 0
                me.loop_triangles.foreach_get("material_index", mat)
            smooth = np.empty(len(me.polygons), bool)
            me.polygons.foreach_get("use_smooth", smooth)
            needs_uv = me.uv_layers.active is not None and any(self.uses_texture(m) for m in slots)
            normals = compat.normals_kind(me, smooth)
            arrays = _corner_arrays(me, co.reshape(-1, 3), n, normals, needs_uv)
            arrays.update(material_index=mat, slots=slots, count=n)
        finally:
            if not borrowed:
                obj.to_mesh_clear()
        self.mesh_cache[key] = arrays
        return arrays

    def add_mesh(self, obj, matrix):
        a = self.mesh_arrays(obj)
        if a is None:
            return
        lib = self.lib
        # Scene material per slot, then per triangle.
        slot_index = [self.material_index(m) for m in a["slots"]] or [self.material_index(None)]
        lut = np.asarray(slot_index, np.uint32)
        tri_mat = lut[np.clip(a["material_index"], 0, len(lut) - 1)]
        n = a["count"]
        verts = len(a["positions"])
        m = self._keep(lib.ltnNewMesh(self.device), "mesh")
        what = "mesh '%s'" % obj.name
        _lib.check(lib.ltnSetMeshBuffer(m, _lib.BUFFER_POSITION, a["positions"].ctypes.data, verts), what)
        if a["normals"] is not None:
            _lib.check(lib.ltnSetMeshBuffer(m, _lib.BUFFER_NORMAL, a["normals"].ctypes.data, verts), what)
        if a["uv"] is not None:
            _lib.check(lib.ltnSetMeshBuffer(m, _lib.BUFFER_UV, a["uv"].ctypes.data, verts), what)
        _lib.check(lib.ltnSetMeshBuffer(m, _lib.BUFFER_INDEX, a["indices"].ctypes.data, n), what)
        _lib.check(lib.ltnSetMeshBuffer(m, _lib.BUFFER_MATERIAL, tri_mat.ctypes.data, n), what)
        self._set(m, "transform", _column_major(matrix))
        self._commit(m, what)
        if lib.ltnSceneAttachMesh(self.scene, m) < 0:
            _lib.check(1, what)
        self.triangles += n

    # ---- lights -----------------------------------------------------------
    def add_light(self, obj, matrix):
        data = obj.data
        loc, rot, scale = matrix.decompose()
        rot3 = rot.to_matrix()
        down = rot3 @ _vec(0, 0, -1)
        up = rot3 @ _vec(0, 1, 0)
        # Colour, exposure and normalization as Cycles reads them (compat.py).
        color, power = compat.light_color_and_scale(data)
        energy = data.energy * power
        normalized = compat.light_normalized(data)
        kind, params = None, {}
        if data.type in ("POINT", "SPOT"):
            kind = data.type.lower()
            radius = float(data.shadow_soft_size)
            # Cycles spreads a normalized lamp's power over its sphere's area
            # (4 for a radius of 0); un-normalized, that area multiplies it.
            spread_over = 1.0 if normalized else (4 * math.pi * radius ** 2 if radius > 0 else 4.0)
            params = {"position": tuple(loc), "strength": energy / (4 * math.pi) * spread_over, "radius": radius}
            if data.type == "SPOT":
                params.update(direction=tuple(down), spot_size=float(data.spot_size), spot_blend=float(data.spot_blend),
                              spot_axis_cosine=compat.spot_axis_cosine())
            if radius > 0 and not compat.soft_falloff(data):
                self.warn("light '%s': Soft Falloff off (a sphere lamp) is rendered with it on (a disk facing the "
                          "shaded point); the two differ only within a few radii of the lamp" % obj.name)
        elif data.type == "AREA":
            sx = data.size * scale.x
            sy = (data.size if data.shape in ("SQUARE", "DISK") else data.size_y) * scale.y
            disk = data.shape in ("DISK", "ELLIPSE")
            area = (math.pi / 4 if disk else 1.0) * sx * sy
            if area <= 0:
                self.warn("light '%s' has zero area and is left out" % obj.name)
                return
            kind = "disk" if disk else "rect"
            params = {"position": tuple(loc), "direction": tuple(down), "up": tuple(up), "size_x": sx, "size_y": sy,
                      "strength": energy * compat.area_radiance_per_watt(area) * (1.0 if normalized else area)}
            if getattr(data, "spread", math.pi) < math.pi - 1e-4:
                self.warn("light '%s': Spread %.0f degrees is not supported: it emits into the whole hemisphere"
                          % (obj.name, math.degrees(data.spread)))
        elif data.type == "SUN":
            kind = "sun"
            angle = float(data.angle)
            disk = math.pi * math.sin(angle / 2) ** 2 if angle > 0 else 1.0  # Cycles' sun disk "area"
            params = {"direction": tuple(down), "strength": energy * (1.0 if normalized else disk), "angle": angle}
        else:
            self.warn("light '%s' of type %s is not supported" % (obj.name, data.type))
            return
        params["color"] = color
        light = self._keep(self.lib.ltnNewLight(self.device, _bytes(kind)), "light")
        for k, v in params.items():
            self._set(light, k, v)
        self._commit(light, "light '%s'" % obj.name)
        if self.lib.ltnSceneAttachLight(self.scene, light) < 0:
            _lib.check(1, "light '%s'" % obj.name)

    # ---- world and camera ---------------------------------------------------
    def world_color(self, world):
        if world is None:
            return (0.0, 0.0, 0.0)
        if not compat.uses_nodes(world):
            return tuple(world.color)
        out = world.node_tree.get_output_node("CYCLES")
        if out is None or not out.inputs["Surface"].is_linked:
            return (0.0, 0.0, 0.0)
        node = out.inputs["Surface"].links[0].from_node
        if node.type != "BACKGROUND":
            self.warn("world: the %s node is not supported; the world renders black" % node.bl_idname)
            return (0.0, 0.0, 0.0)
        if node.inputs["Color"].is_linked:
            self.warn("world: a textured background is not supported; its colour value is used")
        c = node.inputs["Color"].default_value
        s = node.inputs["Strength"].default_value
        return (c[0] * s, c[1] * s, c[2] * s)

    def set_camera(self, scene, width, height):
        cam_obj = scene.camera
        if cam_obj is None:
            raise _lib.LanternError("scene", 7, "the scene has no active camera (Scene properties > Camera)")
        cam_obj = cam_obj.evaluated_get(self.depsgraph)
        data = cam_obj.data
        loc, rot, _ = cam_obj.matrix_world.decompose()
        from mathutils import Matrix
        m = Matrix.Translation(loc) @ rot.to_matrix().to_4x4()  # no scale: it would scale the rays
        ortho = data.type == "ORTHO"
        if data.type == "PANO":
            self.warn("panoramic cameras are not supported: rendered as perspective")
        cam = self._keep(self.lib.ltnNewCamera(self.device, b"orthographic" if ortho else b"perspective"), "camera")
        fit = data.sensor_fit
        if ortho:
            self._set(cam, "ortho_size", float(data.ortho_scale))
        else:
            sensor = data.sensor_height if fit == "VERTICAL" else data.sensor_width
            self._set(cam, "fov", 2 * math.atan(0.5 * sensor / data.lens))
        self._set(cam, "sensor_fit", fit.lower())
        self._set(cam, "shift_x", float(data.shift_x))
        self._set(cam, "shift_y", float(data.shift_y))
        self._set(cam, "near_clip", float(data.clip_start))
        self._set(cam, "aspect", float(width) / float(height))
        self._set(cam, "transform", _column_major(m))
        self._commit(cam, "camera '%s'" % cam_obj.name)
        _lib.check(self.lib.ltnSceneSetCamera(self.scene, cam), "camera")

    # ---- everything -------------------------------------------------------
    def export(self, width, height):
        import time
        t0 = time.perf_counter()
        scene = self.depsgraph.scene
        lights = 0
        for inst in self.depsgraph.object_instances:
            obj = inst.object
            if obj.type == "LIGHT":
                self.add_light(obj, inst.matrix_world.copy())
                lights += 1
            elif obj.type in ("MESH", "CURVE", "SURFACE", "META", "FONT", "CURVES"):
                self.add_mesh(obj, inst.matrix_world.copy())
        self._set(self.scene, "world_color", self.world_color(scene.world))
        self.set_camera(scene, width, height)
        self.convert_seconds = time.perf_counter() - t0  # Blender -> C API, before Lantern builds its BVH
        _lib.check(self.lib.ltnCommit(self.scene), "scene")
        for h in self.handles:
            self.lib.ltnRelease(h)
        self.handles = []
        self.mesh_cache = {}
        return self.scene


def _vec(x, y, z):
    from mathutils import Vector
    return Vector((x, y, z))


def _rows(a):
    """A C-contiguous (N, k) float32 array viewed as N opaque items of 4k
    bytes: numpy gathers and scatters whole rows at once, twice as fast."""
    return a.view(np.dtype((np.void, 4 * a.shape[1]))).ravel()


def _corner_arrays(me, positions, n, normals, uv):
    """The triangles' vertex arrays. Blender keeps normals and UVs per face
    corner; Lantern per vertex. Each vertex takes the values of one of its
    corners, and a corner shares the vertex wherever its own values are
    those bit for bit, which is everywhere but along sharp edges, UV seams
    and custom normals (Blender gives every corner of a smooth fan the same
    split normal); elsewhere a corner gets a vertex of its own. `normals` is
    "flat" (none: Lantern uses the triangles' own), "smooth" (the vertex
    normals) or "split" (Blender's split normals: auto smooth, custom, mixed
    faces). Everything is read per triangle corner (loop_triangles' vertices
    and split_normals), which Blender 3.4 reads several times faster than
    the loops' vertex indices and normals: 0.22 s against 0.48 s for 1M
    triangles, what keeps a 1M-triangle auto-smooth export under a second."""
    corner_vertex = np.empty(n * 3, np.int32)
    me.loop_triangles.foreach_get("vertices", corner_vertex)
    vertices = len(positions)
    per_vertex, per_corner = {}, {}  # name -> the values each vertex carries / each corner has
    if normals == "smooth":
        per_vertex["normals"] = np.empty((vertices, 3), np.float32)
        me.vertices.foreach_get("normal", per_vertex["normals"].ravel())
    elif normals == "split":
        compat.prepare_split_normals(me)
        per_corner["normals"] = np.empty((n * 3, 3), np.float32)
        me.loop_triangles.foreach_get("split_normals", per_corner["normals"].ravel())
    if uv:
        loops = np.empty(n * 3, np.int32)
        me.loop_triangles.foreach_get("loops", loops)
        loop_uv = np.empty((len(me.loops), 2), np.float32)
        me.uv_layers.active.data.foreach_get("uv", loop_uv.ravel())
        loop_uv[:, 1] = 1 - loop_uv[:, 1]  # Blender's v runs up the image, Lantern's (glTF's) down
        per_corner["uv"] = _rows(loop_uv).take(loops).view(np.float32).reshape(-1, 2)
    differs = np.zeros(n * 3, bool)
    for name, value in per_corner.items():
        per_vertex[name] = np.zeros((vertices, value.shape[1]), np.float32)
        if name == "normals":
            per_vertex[name][:, 2] = 1  # a valid normal for loose vertices, which no corner names
        vertex_rows = _rows(per_vertex[name])
        vertex_rows[corner_vertex] = _rows(value)  # one of its corners' values per vertex
        have, want = value.view(np.int32), vertex_rows.take(corner_vertex).view(np.int32).reshape(value.shape)
        for k in range(value.shape[1]):
            differs |= have[:, k] != want[:, k]
    own = np.flatnonzero(differs)
    indices = corner_vertex.astype(np.uint32)
    arrays = dict(positions=positions, normals=per_vertex.get("normals"), uv=per_vertex.get("uv"), indices=indices)
    if len(own):
        indices[own] = vertices + np.arange(len(own), dtype=np.uint32)
        arrays["positions"] = np.concatenate([positions, positions[corner_vertex[own]]])
        for name, value in per_vertex.items():
            arrays[name] = np.concatenate([value, per_corner[name][own] if name in per_corner else value[corner_vertex[own]]])
    return arrays
