"""The Lantern RenderEngine: F12, `blender -b ... -E LANTERN -f N` and `-a`.

The render runs on Lantern's own worker threads (ltnRenderAsync); Python
only polls: test_break() (Esc) -> ltnCancel, progress and statistics -> the
status bar, and the framebuffer -> the Render Result every half second, so
the image fills in while it renders and Esc stops it within a poll interval.
bpy is never touched from another thread.
"""
import ctypes
import time

import bpy
import numpy as np

from . import _lib, compat
from .export import Exporter

POLL_SECONDS = 0.02      # how often Esc and progress are checked
UPDATE_SECONDS = 0.5     # how often the image in Blender's window is refreshed

# For the tests: seconds into a render after which it behaves as if Esc were
# pressed (None: never; Blender's test_break() cannot be faked from Python),
# and what the last render measured (export time, first pixels, cancel
# latency, warnings).
esc_after_seconds = None
last_render = {}


def _bytes(s):
    return s.encode("utf-8")


class LanternRenderEngine(bpy.types.RenderEngine):
    bl_idname = "LANTERN"
    bl_label = "Lantern"
    bl_use_preview = False
    bl_use_shading_nodes_custom = False  # users keep Blender's own shader nodes
    bl_use_postprocess = True

    def render(self, depsgraph):
        scene = depsgraph.scene
        r = scene.render
        scale = r.resolution_percentage / 100.0
        width, height = max(1, int(r.resolution_x * scale)), max(1, int(r.resolution_y * scale))
        # Render border: the full frame is rendered, the border's pixels are
        # delivered (Blender's result is then the border, at 0, 0).
        x0, y0, bw, bh = 0, 0, width, height
        if r.use_border:
            x0, y0 = int(r.border_min_x * width), int(r.border_min_y * height)
            bw = max(1, int(r.border_max_x * width) - x0)
            bh = max(1, int(r.border_max_y * height) - y0)
        warnings = []
        last_render.clear()
        last_render["warnings"] = warnings

        def warn(text):
            warnings.append(text)
            self.report({"WARNING"}, "Lantern: " + text)

        result = self.begin_result(0, 0, bw, bh)
        try:
            try:
                lib = _lib.load()
            except _lib.LanternLibraryError as e:
                self.report({"ERROR"}, str(e))
                return
            try:
                self._render(lib, depsgraph, scene.lantern, width, height, (x0, y0, bw, bh), result, warn)
            except _lib.LanternError as e:
                self.report({"ERROR"}, "Lantern: " + str(e))
                last_render["error"] = str(e)
        finally:
            self.end_result(result)

    def _render(self, lib, depsgraph, settings, width, height, border, result, warn):
        device = lib.ltnNewDevice()
        log_messages = []

        # Called during commits and from the render thread: it only appends.
        @_lib.LogFunction
        def on_log(user, message):
            log_messages.append(message.decode("utf-8", "replace"))

        lib.ltnSetDeviceLogFunction(device, on_log, None)
        renderer = scene_handle = None
        try:
            t0 = time.perf_counter()
            self.update_stats("", "Lantern | exporting the scene")
            exporter = Exporter(device, depsgraph, warn)
            scene_handle = exporter.export(width, height)
            t_export = time.perf_counter() - t0
            for m in log_messages:
                warn(m)
            log_messages.clear()
            renderer = lib.ltnNewRenderer(device)
            params = settings.renderer_parameters()
            params.update(width=width, height=height)
            for name, value in params.items():
                exporter._set(renderer, name, value)
            _lib.check(lib.ltnCommit(renderer), "render settings")
            _lib.check(lib.ltnRenderAsync(renderer, scene_handle), "render")
            info = {"export_seconds": t_export, "convert_seconds": exporter.convert_seconds,
                    "triangles": exporter.triangles, "first_pixels_seconds": None, "t0": t0}
            last_render.update(info)
            self._poll(lib, renderer, width, height, border, result, info)
            code = lib.ltnWait(renderer)
            for m in log_messages:
                warn(m)
            self._deliver(lib, renderer, width, height, border, result)
            if code not in (_lib.ERROR_NONE, _lib.ERROR_CANCELLED):
                _lib.check(code, "render")
            spp = _lib.statistic(renderer, "spp_done")
            render_seconds = _lib.statistic(renderer, "render_seconds")
            preprocess_seconds = _lib.statistic(renderer, "preprocess_seconds")
            last_render.update(spp=spp, render_seconds=render_seconds,
                               preprocess_seconds=preprocess_seconds, cancelled=code == _lib.ERROR_CANCELLED,
                               total_seconds=time.perf_counter() - t0)
            self.update_stats("", "Lantern | %s%d spp in %.1f s" % (
                "cancelled: " if code == _lib.ERROR_CANCELLED else "", spp, preprocess_seconds + render_seconds))
        finally:
            if renderer:
                lib.ltnRelease(renderer)
            if scene_handle:
                lib.ltnRelease(scene_handle)
            lib.ltnRelease(device)

    def _esc_pressed(self, info):
        if self.test_break():
            return True
        return esc_after_seconds is not None and time.perf_counter() - info["t0"] >= esc_after_seconds

    def _poll(self, lib, renderer, width, height, border, result, info):
        progress = _lib.Progress()
        last_update = time.perf_counter()
        cancelled_at = None
        while True:
            lib.ltnGetProgress(renderer, ctypes.byref(progress))
            if progress.phase in (_lib.PHASE_DONE, _lib.PHASE_CANCELLED, _lib.PHASE_FAILED):
                break
            if cancelled_at is None and self._esc_pressed(info):
                lib.ltnCancel(renderer)
                cancelled_at = time.perf_counter()
            phase = _lib.PHASE_NAMES.get(progress.phase, "working")
            text = "Lantern | %s %d%%" % (phase, int(100 * progress.fraction))
            if progress.phase == 2:
                self.update_progress(min(1.0, progress.fraction))
                if progress.remaining >= 0:
                    text += " | %.0f s left" % progress.remaining
            if _lib.statistic(renderer, "photons_traced"):
                text += " | %d photons stored" % (_lib.statistic(renderer, "global_photons") +
                                                  _lib.statistic(renderer, "caustic_photons"))
            self.update_stats("", text)
            now = time.perf_counter()
            first = info["first_pixels_seconds"] is None
            if progress.phase == 2 and progress.samples > 0 and (first or now - last_update >= UPDATE_SECONDS):
                self._deliver(lib, renderer, width, height, border, result)
                self.update_result(result)
                last_update = now
                if info["first_pixels_seconds"] is None:  # from F12: export included
                    info["first_pixels_seconds"] = now - info["t0"]
                    last_render["first_pixels_seconds"] = info["first_pixels_seconds"]
            time.sleep(POLL_SECONDS)
        if cancelled_at is not None:
            last_render["cancel_latency_seconds"] = time.perf_counter() - cancelled_at

    def _deliver(self, lib, renderer, width, height, border, result):
        """Copies Lantern's framebuffer (bottom-up, as Blender wants) into the result."""
        buf = np.empty(width * height * 4, np.float32)
        code = lib.ltnReadFramebuffer(renderer, buf.ctypes.data_as(ctypes.POINTER(ctypes.c_float)),
                                      buf.nbytes, _lib.ROWS_BOTTOM_UP)
        if code != _lib.ERROR_NONE:
            return
        x0, y0, bw, bh = border
        if (bw, bh) != (width, height):
            buf = np.ascontiguousarray(buf.reshape(height, width, 4)[y0:y0 + bh, x0:x0 + bw]).reshape(-1)
        compat.set_pass_pixels(result.layers[0].passes["Combined"], buf)


def register():
    bpy.utils.register_class(LanternRenderEngine)


def unregister():
    bpy.utils.unregister_class(LanternRenderEngine)
