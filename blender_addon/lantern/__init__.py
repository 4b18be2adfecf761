"""Lantern for Blender: a render engine built on importance-driven photon maps.

Blender 3.4 to 4.1: install lantern-blender-addon.zip through Edit >
Preferences > Add-ons > Install, enable "Render: Lantern". 4.2 and later:
install lantern-blender-extension.zip (Get Extensions > Install from Disk).
Then pick Lantern as the Render Engine.
"""
bl_info = {
    "name": "Lantern",
    "author": "Lantern developers",
    "version": (1, 1, 0),
    "blender": (3, 4, 0),
    "location": "Render Properties > Render Engine > Lantern",
    "description": "Physically based rendering with importance-driven photon maps (Keller & Wald 2000)",
    "category": "Render",
}

if "bpy" in locals():  # re-enabling in a running Blender: pick up edits
    import importlib
    for _m in ("_lib", "export", "properties", "ui", "engine"):
        if _m in locals():
            importlib.reload(locals()[_m])

import bpy  # noqa: E402,F401

from . import _lib  # noqa: E402


def register():
    # Fail here, with a message a user can act on, rather than at F12.
    _lib.load()
    from . import engine, properties, ui
    properties.register()
    engine.register()
    ui.register()


def unregister():
    from . import engine, properties, ui
    ui.unregister()
    engine.unregister()
    properties.unregister()
