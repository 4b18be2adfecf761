"""What differs between the Blender versions the add-on runs in (3.4 to 5.x),
in one place: the rest of the add-on asks here instead of testing versions.

Facts from Blender's release notes, checked against each installed version
(BLENDER.md):
- 4.0: Principled BSDF v2 (inputs renamed and added: "Specular IOR Level",
  "Transmission Weight", "Emission Color", Coat, Sheen, ...).
- 4.1: Mesh.use_auto_smooth and calc_normals_split() are gone; a mesh says
  where its normals live (normals_domain: POINT, FACE or CORNER) and keeps
  corner normals up to date itself.
- 4.x lights: exposure, normalize and blackbody temperature scale what
  Cycles emits (Cycles' blender/light.cpp and scene/light.cpp).
"""
import math

import bpy

VERSION = bpy.app.version


def principled_v2():
    """Whether the running Blender's Principled BSDF is v2 (4.0 and later)."""
    return VERSION >= (4, 0, 0)


# Principled BSDF inputs both versions' exports read, by what they mean:
# v1 name, v2 name (each version's own inputs are read by export.py's
# _principled_v1 and _principled_v2).
PRINCIPLED_INPUTS = {
    "emission": ("Emission", "Emission Color"),
}


def principled_input(meaning):
    """The running version's name of a Principled input (PRINCIPLED_INPUTS)."""
    return PRINCIPLED_INPUTS[meaning][1 if principled_v2() else 0]


# ---- meshes -------------------------------------------------------------------

def normals_kind(me, smooth):
    """How a mesh's normals are laid out: "flat" (each face its own plane),
    "smooth" (one normal per vertex) or "split" (per face corner: auto smooth,
    sharp edges, custom normals, mixed flat and smooth faces). `smooth` is
    the faces' use_smooth, read already."""
    if hasattr(me, "normals_domain"):  # 4.1+
        return {"FACE": "flat", "POINT": "smooth"}.get(me.normals_domain, "split")
    if me.has_custom_normals or (me.use_auto_smooth and smooth.any()) or (smooth.any() and not smooth.all()):
        return "split"
    return "smooth" if smooth.all() else "flat"


def prepare_split_normals(me):
    """Before reading loop_triangles' split_normals: 3.x computes them on
    request, 4.1+ keeps them current."""
    if hasattr(me, "calc_normals_split"):
        me.calc_normals_split()


def set_auto_smooth(obj, angle=math.radians(30)):
    """Smooth shading with edges sharper than `angle` kept sharp: 3.x's auto
    smooth; 4.1+ marks those edges sharp (what its Smooth by Angle does)."""
    me = obj.data
    me.polygons.foreach_set("use_smooth", [True] * len(me.polygons))
    if hasattr(me, "use_auto_smooth"):
        me.use_auto_smooth = True
        me.auto_smooth_angle = angle
    else:
        me.set_sharp_from_angle(angle=angle)


def allow_custom_normals(me):
    """3.x ignores custom normals unless auto smooth is on; 4.1+ always uses them."""
    if hasattr(me, "use_auto_smooth"):
        me.use_auto_smooth = True


# ---- lights -------------------------------------------------------------------

def light_color_and_scale(data):
    """The lamp's colour (times its blackbody colour where it has one on) and
    the factor its power is scaled by: 2^exposure (4.x)."""
    color = tuple(data.color)
    if getattr(data, "use_temperature", False):
        color = tuple(c * t for c, t in zip(color, data.temperature_color))
    return color, 2.0 ** getattr(data, "exposure", 0.0)


def area_radiance_per_watt(area):
    """The radiance an area lamp of `area` m^2 emits per watt of Power:
    1 / (4 area) in Cycles 3.x, 1 / (pi area) from 4.0 on, the exact
    conversion for a Lambertian emitter (Cycles' a21af93, "wrong conversion
    from power to radiance of area lights"): the same lamp is 4/pi brighter."""
    return 1.0 / ((math.pi if VERSION >= (4, 0, 0) else 4.0) * area)


def spot_axis_cosine():
    """Whether Cycles multiplies a spot's cone mask by the cosine to its axis:
    3.x does, 4.0 and later do not (Lantern's spot_axis_cosine)."""
    return VERSION < (4, 0, 0)


def light_normalized(data):
    """Whether the lamp's power is spread over its size (Blender's Normalize,
    on unless switched off; always on before it existed): off, a larger lamp
    emits more in total, with the radiance of the normalized lamp of unit size."""
    return getattr(data, "normalize", True)


def soft_falloff(data):
    """Point and spot lamps: Cycles 4.x models them as spheres only when Soft
    Falloff is off; with it (the default) and in 3.x, as a disk facing the
    shaded point, which is what Lantern's point and spot lights are."""
    return getattr(data, "use_soft_falloff", True)


# ---- render results -----------------------------------------------------------

def set_pass_pixels(render_pass, rgba):
    """A Render Result pass's pixels from a flat float32 RGBA array: 4.2 and
    later take it flat, 3.4 as one row of four per pixel (4.0 and 4.1 are
    not tested here: whichever they take is tried)."""
    try:
        render_pass.rect.foreach_set(rgba)
    except TypeError:
        render_pass.rect.foreach_set(rgba.reshape(-1, 4))


# ---- materials ----------------------------------------------------------------

def uses_nodes(id_data):
    """Whether a material or world renders through its node tree. 5.0
    deprecates use_nodes: every material and world has one."""
    if VERSION >= (5, 0, 0):
        return id_data.node_tree is not None
    return id_data.use_nodes and id_data.node_tree is not None
