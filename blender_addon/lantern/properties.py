"""Lantern's render settings, stored on each scene (scene.lantern).

Each setting is a renderer parameter of the library. Its type, default,
range and choices come from the library's own table (ltnGetParameterInfo)
when the add-on registers, so they are written once, in
core/render/params.cpp; this file adds only what Blender shows: the
setting's label and tooltip in an artist's words, slider limits, and a
label for each choice. engine.py turns the settings into parameters.
"""
import bpy
from bpy.props import BoolProperty, EnumProperty, FloatProperty, IntProperty, PointerProperty

from . import _lib

# property -> (library parameter, label, tooltip, extra Blender options)
SETTINGS = {
    "integrator": ("integrator", "Integrator", "How light is carried through the scene", {}),
    "samples": ("spp", "Samples", "Samples per pixel; 0 renders until the time limit", {"soft_max": 4096}),
    "time_limit": ("time_limit", "Time Limit", "Stop after this many seconds (0: no limit). With Samples 0 the render "
                   "runs for exactly this long", {"subtype": "TIME_ABSOLUTE", "unit": "TIME_ABSOLUTE"}),
    "edge_paths": ("camera.edge_paths", "Lamp Edge Paths", "Paths per sample in the pixels where a lamp or the sky "
                   "seen directly has an edge: smooth lamp outlines for a few percent more time. 1 treats every pixel "
                   "alike", {"soft_max": 32}),
    "photon_count": ("photon.count", "Photons", "Photon paths traced from the lights. More: less blotchy caustics "
                     "and indirect light, more memory", {"soft_min": 1000, "soft_max": 20000000}),
    "photon_q": ("photon.q", "Global Share", "Share of the photon paths that also fill the global map (q); the rest "
                 "only make caustics sharper", {"soft_min": 0.01}),
    "importance": ("photon.importance", "Importance", "Keep only photons where the camera will see them: the same "
                   "quality with far less memory in large scenes", {}),
    "shadow_rays": ("light.shadow_rays", "Shadow Rays", "Shadow rays per shading point. The cost does not grow with "
                    "the number of lamps", {"soft_max": 64}),
    "light_sampler": ("light.sampler", "Light Sampler", "How each shading point picks the lamps it sends shadow rays "
                      "to", {}),
    "biased": ("light.biased", "Skip Hidden Lamps", "Spend no ray on lamps no photon found near the point: faster, "
               "slightly dark where photons were sparse", {}),
    "seed": ("seed", "Seed", "Random seed: the same seed gives the same image on any number of threads", {}),
    "threads": ("threads", "Threads", "Worker threads; 0 uses every core", {"soft_max": 256}),
}

# Labels and tooltips for the choices of enumerated parameters, in the order
# Blender lists them; a choice the library has and this lacks still shows,
# under its own name.
CHOICES = {
    "integrator": {"photon": ("Photon Mapping", "Importance-driven photon maps (Keller & Wald): fast caustics, light "
                              "through glass and small openings"),
                   "path": ("Path Tracing", "Unbiased path tracing: the reference, slower on caustics")},
    "light.sampler": {"photon-guided": ("Photon Guided", "Spend shadow rays on the lamps whose photons reach the "
                                        "point, weighted by how much light they bring (best with many lamps)"),
                      "photon": ("Photon", "Spend shadow rays on the lamps whose photons reach the point"),
                      "bvh": ("Light Tree", "Prefer near, bright lamps, blind to walls (as Cycles 3.5)"),
                      "power": ("Power", "Pick lamps by their power (as Cycles 3.4)"),
                      "uniform": ("Uniform", "Pick every lamp equally often")},
}

_TYPES = {0: "int", 1: "float", 2: "string", 3: "bool"}


def library_parameters():
    """name -> (type, default, min, max, choices) from the library's own table."""
    lib = _lib.load()
    out = {}
    info = _lib.ParameterInfo()
    i = 0
    while lib.ltnGetParameterInfo(i, info):
        choices = info.choices.decode() if info.choices else ""
        out[info.name.decode()] = (_TYPES[info.type], info.default_value.decode(), info.min, info.max,
                                   choices.split("|") if choices else [])
        i += 1
    return out


def _property(param, label, tooltip, options, spec):
    kind, default, lo, hi, choices = spec
    if kind == "string":
        labels = CHOICES.get(param, {})
        order = [c for c in labels if c in choices] + [c for c in choices if c not in labels]
        items = [(c,) + labels.get(c, (c, c)) for c in order]
        return EnumProperty(name=label, description=tooltip, items=items, default=default, **options)
    if kind == "bool":
        return BoolProperty(name=label, description=tooltip, default=default not in ("0", "off", "false"), **options)
    # Blender's int properties are 32-bit: a library bound beyond that is no bound here.
    if kind == "int":
        return IntProperty(name=label, description=tooltip, default=int(float(default)),
                           min=int(max(lo, -2 ** 31)), max=int(min(hi, 2 ** 31 - 1)), **options)
    return FloatProperty(name=label, description=tooltip, default=float(default), min=lo, max=hi, **options)


def make_settings_class():
    """The PropertyGroup, its properties built from the library's table."""
    specs = library_parameters()
    missing = [p for p, *_ in SETTINGS.values() if p not in specs]
    if missing:
        raise _lib.LanternLibraryError("the Lantern library has no parameter %s: it is older than this add-on"
                                       % ", ".join(missing))
    annotations = {prop: _property(param, label, tooltip, options, specs[param])
                   for prop, (param, label, tooltip, options) in SETTINGS.items()}
    return type("LanternRenderSettings", (bpy.types.PropertyGroup,), {
        "__annotations__": annotations, "renderer_parameters": renderer_parameters,
        "__doc__": "Lantern's render settings (scene.lantern)"})


def renderer_parameters(self):
    """name -> value for the C API."""
    p = {param: getattr(self, prop) for prop, (param, *_rest) in SETTINGS.items()}
    p["time_limit"] = float(p["time_limit"])
    p["photon.q"] = float(p["photon.q"])
    if self.light_sampler.startswith("photon") and not self.biased and self.shadow_rays < 2:
        p["light.shadow_rays"] = 2  # one ray for the lamps photons found, one for the rest
    if self.integrator != "photon":
        for name in ("photon.count", "photon.q", "photon.importance"):
            del p[name]
    return p


_settings_class = None


def register():
    global _settings_class
    _settings_class = make_settings_class()
    bpy.utils.register_class(_settings_class)
    bpy.types.Scene.lantern = PointerProperty(type=_settings_class)


def unregister():
    del bpy.types.Scene.lantern
    bpy.utils.unregister_class(_settings_class)
