"""ctypes bindings for liblantern.so: every function of lantern.h with its
argtypes and restype. The library is found through $LANTERN_LIBRARY, next
to this file (lib/liblantern.so, as the packaged zip has it), or in the
system's library path; a missing one raises LanternLibraryError with a
message a user can act on."""
import ctypes
import ctypes.util
import os

c_obj = ctypes.c_void_p
c_err = ctypes.c_int
c_str = ctypes.c_char_p

ERROR_NONE = 0
ERROR_CANCELLED = 8

PHASE_NAMES = {0: "starting", 1: "preprocess", 2: "rendering", 3: "done", 4: "cancelled", 5: "failed",
               6: "importons", 7: "photons", 8: "building photon maps", 9: "light-id photons"}
PHASE_DONE, PHASE_CANCELLED, PHASE_FAILED = 3, 4, 5

BUFFER_POSITION, BUFFER_NORMAL, BUFFER_UV, BUFFER_INDEX, BUFFER_MATERIAL, BUFFER_UV1 = 0, 1, 2, 3, 4, 5
ROWS_TOP_DOWN, ROWS_BOTTOM_UP = 0, 1


class LanternLibraryError(RuntimeError):
    pass


class Progress(ctypes.Structure):
    _fields_ = [("phase", ctypes.c_int), ("fraction", ctypes.c_double), ("elapsed", ctypes.c_double),
                ("remaining", ctypes.c_double), ("samples", ctypes.c_uint64)]


class SceneInfo(ctypes.Structure):
    _fields_ = [("triangles", ctypes.c_uint64), ("skipped_triangles", ctypes.c_uint64), ("meshes", ctypes.c_uint64),
                ("materials", ctypes.c_uint64), ("lights_mesh", ctypes.c_uint64), ("lights_point", ctypes.c_uint64),
                ("lights_spot", ctypes.c_uint64), ("lights_rect", ctypes.c_uint64), ("lights_disk", ctypes.c_uint64),
                ("lights_sun", ctypes.c_uint64), ("bounds_min", ctypes.c_float * 3), ("bounds_max", ctypes.c_float * 3),
                ("bytes", ctypes.c_uint64), ("camera_aspect", ctypes.c_float)]


class LightInfo(ctypes.Structure):
    _fields_ = [("kind", ctypes.c_int), ("power", ctypes.c_float), ("position", ctypes.c_float * 3),
                ("area", ctypes.c_float)]


class ParameterInfo(ctypes.Structure):
    _fields_ = [("name", c_str), ("type", ctypes.c_int), ("default_value", c_str), ("min", ctypes.c_double),
                ("max", ctypes.c_double), ("choices", c_str), ("description", c_str)]


class ExtensionInfo(ctypes.Structure):
    _fields_ = [("name", c_str), ("honoured", ctypes.c_int)]


class StatisticInfo(ctypes.Structure):
    _fields_ = [("name", c_str), ("type", ctypes.c_int), ("unit", c_str), ("description", c_str)]


TYPE_INT, TYPE_FLOAT, TYPE_STRING = 0, 1, 2

ErrorFunction = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_int, c_str)
LogFunction = ctypes.CFUNCTYPE(None, ctypes.c_void_p, c_str)
ProgressFunction = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.POINTER(Progress))

# name: (restype, argtypes)
_SIGNATURES = {
    "ltnGetVersion": (ctypes.c_int, []),
    "ltnGetError": (c_err, [ctypes.POINTER(c_str)]),
    "ltnGetErrorName": (c_str, [ctypes.c_int]),
    "ltnRetain": (None, [c_obj]),
    "ltnRelease": (None, [c_obj]),
    "ltnSetInt": (c_err, [c_obj, c_str, ctypes.c_int64]),
    "ltnSetFloat": (c_err, [c_obj, c_str, ctypes.c_double]),
    "ltnSetFloat3": (c_err, [c_obj, c_str, ctypes.c_float, ctypes.c_float, ctypes.c_float]),
    "ltnSetFloatArray": (c_err, [c_obj, c_str, ctypes.POINTER(ctypes.c_float), ctypes.c_size_t]),
    "ltnSetString": (c_err, [c_obj, c_str, c_str]),
    "ltnSetBool": (c_err, [c_obj, c_str, ctypes.c_int]),
    "ltnGetInt": (c_err, [c_obj, c_str, ctypes.POINTER(ctypes.c_int64)]),
    "ltnGetFloat": (c_err, [c_obj, c_str, ctypes.POINTER(ctypes.c_double)]),
    "ltnGetBool": (c_err, [c_obj, c_str, ctypes.POINTER(ctypes.c_int)]),
    "ltnGetFloatArray": (c_err, [c_obj, c_str, ctypes.POINTER(ctypes.c_float), ctypes.c_size_t,
                                 ctypes.POINTER(ctypes.c_size_t)]),
    "ltnGetString": (c_err, [c_obj, c_str, ctypes.POINTER(c_str)]),
    "ltnCommit": (c_err, [c_obj]),
    "ltnNewDevice": (c_obj, []),
    "ltnSetDeviceErrorFunction": (None, [c_obj, ErrorFunction, ctypes.c_void_p]),
    "ltnSetErrorFunction": (None, [ErrorFunction, ctypes.c_void_p]),
    "ltnSetDeviceLogFunction": (None, [c_obj, LogFunction, ctypes.c_void_p]),
    "ltnNewMaterial": (c_obj, [c_obj, c_str]),
    "ltnSetMaterialImage": (c_err, [c_obj, c_str, ctypes.POINTER(ctypes.c_float), ctypes.c_int, ctypes.c_int,
                                    ctypes.c_int, ctypes.c_int, ctypes.c_int]),
    "ltnNewMesh": (c_obj, [c_obj]),
    "ltnSetMeshBuffer": (c_err, [c_obj, ctypes.c_int, ctypes.c_void_p, ctypes.c_size_t]),
    "ltnNewLight": (c_obj, [c_obj, c_str]),
    "ltnNewCamera": (c_obj, [c_obj, c_str]),
    "ltnNewScene": (c_obj, [c_obj]),
    "ltnSceneAttachMaterial": (ctypes.c_int, [c_obj, c_obj]),
    "ltnSceneAttachMesh": (ctypes.c_int, [c_obj, c_obj]),
    "ltnSceneAttachLight": (ctypes.c_int, [c_obj, c_obj]),
    "ltnSceneSetCamera": (c_err, [c_obj, c_obj]),
    "ltnSceneLoadGLTF": (c_err, [c_obj, c_str, c_str]),
    "ltnSceneLoadGLTFTransformed": (c_err, [c_obj, c_str, c_str, ctypes.POINTER(ctypes.c_float)]),
    "ltnGetLightInfo": (c_err, [c_obj, ctypes.c_uint32, ctypes.POINTER(LightInfo)]),
    "ltnGetSceneInfo": (c_err, [c_obj, ctypes.POINTER(SceneInfo)]),
    "ltnGetSceneExtension": (ctypes.c_int, [c_obj, ctypes.c_int, ctypes.POINTER(ExtensionInfo)]),
    "ltnNewRenderer": (c_obj, [c_obj]),
    "ltnRendererSetCamera": (c_err, [c_obj, c_obj]),
    "ltnSetRendererProgressFunction": (c_err, [c_obj, ProgressFunction, ctypes.c_void_p]),
    "ltnGetParameterInfo": (ctypes.c_int, [ctypes.c_int, ctypes.POINTER(ParameterInfo)]),
    "ltnGetObjectParameterInfo": (ctypes.c_int, [c_str, ctypes.c_int, ctypes.POINTER(ParameterInfo)]),
    "ltnRender": (c_err, [c_obj, c_obj]),
    "ltnRenderAsync": (c_err, [c_obj, c_obj]),
    "ltnCancel": (c_err, [c_obj]),
    "ltnWait": (c_err, [c_obj]),
    "ltnGetProgress": (c_err, [c_obj, ctypes.POINTER(Progress)]),
    "ltnReadFramebuffer": (c_err, [c_obj, ctypes.POINTER(ctypes.c_float), ctypes.c_size_t, ctypes.c_int]),
    "ltnReadPass": (c_err, [c_obj, c_str, ctypes.POINTER(ctypes.c_float), ctypes.c_size_t, ctypes.c_int]),
    "ltnWriteImage": (c_err, [c_obj, c_str]),
    "ltnCheckImagePath": (c_err, [c_str]),
    "ltnGetStatisticInfo": (ctypes.c_int, [ctypes.c_int, ctypes.POINTER(StatisticInfo)]),
    "ltnGetStatisticInt": (c_err, [c_obj, c_str, ctypes.POINTER(ctypes.c_int64)]),
    "ltnGetStatisticFloat": (c_err, [c_obj, c_str, ctypes.POINTER(ctypes.c_double)]),
    "ltnGetStatisticString": (c_err, [c_obj, c_str, ctypes.POINTER(c_str)]),
    "ltnReadPhotons": (c_err, [c_obj, ctypes.c_int, ctypes.POINTER(ctypes.c_float), ctypes.c_size_t,
                               ctypes.POINTER(ctypes.c_size_t)]),
    "ltnWritePhotonTopView": (c_err, [c_obj, c_str, ctypes.c_int]),
    "ltnQueryLights": (c_err, [c_obj, ctypes.POINTER(ctypes.c_float), ctypes.POINTER(ctypes.c_float),
                               ctypes.POINTER(ctypes.c_uint32), ctypes.c_size_t, ctypes.POINTER(ctypes.c_size_t)]),
}

_lib = None


def candidates():
    here = os.path.dirname(os.path.abspath(__file__))
    env = os.environ.get("LANTERN_LIBRARY")
    paths = [env] if env else []
    paths += [os.path.join(here, "lib", "liblantern.so.1"), os.path.join(here, "lib", "liblantern.so")]
    found = ctypes.util.find_library("lantern")
    if found:
        paths.append(found)
    return paths


def load():
    """The loaded library (loaded once); raises LanternLibraryError."""
    global _lib
    if _lib is not None:
        return _lib
    tried = []
    for path in candidates():
        if path and (os.path.exists(path) or not os.path.isabs(path)):
            try:
                lib = ctypes.CDLL(path)
            except OSError as e:
                tried.append("%s (%s)" % (path, e))
                continue
            missing = [name for name in _SIGNATURES if not hasattr(lib, name)]
            if missing:
                tried.append("%s (too old: no %s)" % (path, ", ".join(missing[:3])))
                continue
            for name, (res, args) in _SIGNATURES.items():
                fn = getattr(lib, name)
                fn.restype = res
                fn.argtypes = args
            _lib = lib
            return lib
        tried.append("%s (not found)" % path)
    raise LanternLibraryError("Lantern cannot load its render library liblantern.so. Tried: " + "; ".join(tried) +
                              ". Reinstall the add-on from lantern-blender-addon.zip, or set LANTERN_LIBRARY "
                              "to the path of liblantern.so.")


def last_error():
    msg = c_str()
    code = load().ltnGetError(ctypes.byref(msg))
    return code, (msg.value.decode("utf-8", "replace") if msg.value else "")


class LanternError(RuntimeError):
    def __init__(self, what, code, message):
        super().__init__("%s: %s" % (what, message or "error %d" % code))
        self.code = code


def check(code, what):
    """Raises LanternError with the library's message for a failed call."""
    if code != ERROR_NONE:
        _, message = last_error()
        raise LanternError(what, code, message)


def version():
    v = load().ltnGetVersion()
    return (v // 10000, v // 100 % 100, v % 100)


def statistic(renderer, name):
    """One statistic of the renderer's last render, by name (int, float or str)."""
    lib = load()
    info = StatisticInfo()
    i = 0
    while lib.ltnGetStatisticInfo(i, ctypes.byref(info)):
        if info.name.decode() == name:
            break
        i += 1
    else:
        raise KeyError("Lantern has no statistic %r" % name)
    if info.type == TYPE_INT:
        v = ctypes.c_int64()
        check(lib.ltnGetStatisticInt(renderer, info.name, ctypes.byref(v)), "statistic " + name)
        return v.value
    if info.type == TYPE_FLOAT:
        v = ctypes.c_double()
        check(lib.ltnGetStatisticFloat(renderer, info.name, ctypes.byref(v)), "statistic " + name)
        return v.value
    v = c_str()
    check(lib.ltnGetStatisticString(renderer, info.name, ctypes.byref(v)), "statistic " + name)
    return v.value.decode("utf-8", "replace") if v.value else ""
