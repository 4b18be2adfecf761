"""Render Properties panel for Lantern, and Blender's own panels (output,
materials, lights, world) made visible for the LANTERN engine."""
import bpy

ENGINE = "LANTERN"
# Panels Blender lists for its own engines that make sense for Lantern too,
# beyond those marked BLENDER_RENDER (BLENDER.md).
_EXTRA = {"EEVEE_MATERIAL_PT_surface", "EEVEE_MATERIAL_PT_context_material", "EEVEE_WORLD_PT_surface"}
_EXCLUDE = {"VIEWLAYER_PT_filter", "VIEWLAYER_PT_layer_passes"}


class LANTERN_PT_render(bpy.types.Panel):
    bl_label = "Lantern"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "render"
    COMPAT_ENGINES = {ENGINE}

    @classmethod
    def poll(cls, context):
        return context.engine in cls.COMPAT_ENGINES

    def draw(self, context):
        s = context.scene.lantern
        layout = self.layout
        layout.use_property_split = True
        layout.use_property_decorate = False
        layout.prop(s, "integrator")
        col = layout.column(align=True)
        col.prop(s, "samples")
        col.prop(s, "time_limit")
        col.prop(s, "edge_paths")
        if s.integrator == "photon":
            col = _section(layout, "lantern_photons", "Photons")
            if col:
                col.prop(s, "photon_count")
                col.prop(s, "photon_q")
                col.prop(s, "importance")
        col = _section(layout, "lantern_direct_light", "Direct Light")
        if col:
            col.prop(s, "light_sampler")
            col.prop(s, "shadow_rays")
            sub = col.row()
            sub.active = s.light_sampler.startswith("photon")
            sub.prop(s, "biased")
        col = _section(layout, "lantern_performance", "Performance")
        if col:
            col.prop(s, "seed")
            col.prop(s, "threads")


def _section(layout, idname, label):
    """A part of the panel under its own title: a collapsible sub-panel where
    Blender has them (4.1+, layout.panel, as Cycles' own panels look there;
    None while collapsed), a column with a heading before."""
    if hasattr(layout, "panel"):
        header, body = layout.panel(idname, default_closed=False)
        header.label(text=label)
        return body.column(align=True) if body else None
    return layout.column(align=True, heading=label)


def _panels():
    for p in bpy.types.Panel.__subclasses__():
        compat = getattr(p, "COMPAT_ENGINES", None)
        if compat is None or p.__name__ in _EXCLUDE:
            continue
        if "BLENDER_RENDER" in compat or p.__name__ in _EXTRA:
            yield p


def register():
    bpy.utils.register_class(LANTERN_PT_render)
    for p in _panels():
        p.COMPAT_ENGINES.add(ENGINE)


def unregister():
    for p in _panels():
        p.COMPAT_ENGINES.discard(ENGINE)
    bpy.utils.unregister_class(LANTERN_PT_render)
