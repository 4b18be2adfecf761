"""Lantern's render settings, stored on each scene (scene.lantern), with
tooltips in a user's words; engine.py turns them into renderer parameters."""
import bpy
from bpy.props import BoolProperty, EnumProperty, FloatProperty, IntProperty, PointerProperty


class LanternRenderSettings(bpy.types.PropertyGroup):
    integrator: EnumProperty(
        name="Integrator",
        items=[("photon", "Photon Mapping", "Importance-driven photon maps (Keller & Wald): fast caustics, "
                                            "light through glass and small openings"),
               ("path", "Path Tracing", "Unbiased path tracing: the reference, slower on caustics")],
        default="photon")
    samples: IntProperty(name="Samples", description="Samples per pixel; 0 renders until the time limit",
                         default=64, min=0, soft_max=4096)
    time_limit: FloatProperty(name="Time Limit", description="Stop after this many seconds (0: no limit). "
                              "With Samples 0 the render runs for exactly this long", default=0.0, min=0.0,
                              subtype="TIME_ABSOLUTE", unit="TIME_ABSOLUTE")
    edge_paths: IntProperty(name="Lamp Edge Paths", description="Paths per sample in the pixels where a lamp "
                            "or the sky seen directly has an edge: smooth lamp outlines for a few percent more "
                            "time. 1 treats every pixel alike", default=8, min=1, soft_max=32)
    photon_count: IntProperty(name="Photons", description="Photon paths traced from the lights. More: less "
                              "blotchy caustics and indirect light, more memory", default=500000, min=1000,
                              soft_max=20000000)
    photon_q: FloatProperty(name="Global Share", description="Share of the photon paths that also fill the "
                            "global map (q); the rest only make caustics sharper", default=0.25, min=0.01, max=1.0)
    importance: BoolProperty(name="Importance", description="Keep only photons where the camera will see them: "
                             "the same quality with far less memory in large scenes", default=True)
    shadow_rays: IntProperty(name="Shadow Rays", description="Shadow rays per shading point. The cost does not "
                             "grow with the number of lamps", default=2, min=1, soft_max=64)
    light_sampler: EnumProperty(
        name="Light Sampler",
        items=[("photon-guided", "Photon Guided", "Spend shadow rays on the lamps whose photons reach the point, "
                                                   "weighted by how much light they bring (best with many lamps)"),
               ("photon", "Photon", "Spend shadow rays on the lamps whose photons reach the point"),
               ("bvh", "Light Tree", "Prefer near, bright lamps, blind to walls (as Cycles 3.5)"),
               ("power", "Power", "Pick lamps by their power (as Cycles 3.4)"),
               ("uniform", "Uniform", "Pick every lamp equally often")],
        default="photon-guided")
    biased: BoolProperty(name="Skip Hidden Lamps", description="Spend no ray on lamps no photon found near the "
                         "point: faster, slightly dark where photons were sparse", default=False)
    seed: IntProperty(name="Seed", description="Random seed: the same seed gives the same image on any number "
                      "of threads", default=0, min=0)
    threads: IntProperty(name="Threads", description="Worker threads; 0 uses every core", default=0, min=0,
                         soft_max=256)

    def renderer_parameters(self):
        """name -> value for the C API."""
        p = {"integrator": self.integrator, "spp": self.samples, "time_limit": float(self.time_limit),
             "seed": self.seed, "threads": self.threads, "light.shadow_rays": self.shadow_rays,
             "light.sampler": self.light_sampler, "light.biased": self.biased, "camera.edge_paths": self.edge_paths}
        if self.light_sampler.startswith("photon") and not self.biased and self.shadow_rays < 2:
            p["light.shadow_rays"] = 2  # one ray for the lamps photons found, one for the rest
        if self.integrator == "photon":
            p.update({"photon.count": self.photon_count, "photon.q": float(self.photon_q),
                      "photon.importance": self.importance})
        return p


def register():
    bpy.utils.register_class(LanternRenderSettings)
    bpy.types.Scene.lantern = PointerProperty(type=LanternRenderSettings)


def unregister():
    del bpy.types.Scene.lantern
    bpy.utils.unregister_class(LanternRenderSettings)
