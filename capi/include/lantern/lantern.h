/* Lantern: a physically based renderer behind a stable C API.
 *
 * Conventions (as Embree and Open Image Denoise):
 *  - objects are opaque handles with reference counts (ltnRetain / ltnRelease);
 *  - objects are configured by named parameters (ltnSetInt, ltnSetFloat, ...)
 *    and take effect at ltnCommit, so new parameters never change the ABI;
 *  - every call returns or records an error; the first error of each thread
 *    is kept until ltnGetError reads it, and every error also reaches one
 *    callback: the device's (ltnSetDeviceErrorFunction) for a call that
 *    names a live object of that device, the process's (ltnSetErrorFunction)
 *    for one that names none (a NULL or released handle, ltnNewDevice,
 *    ltnCheckImagePath, ltnGetParameterInfo: there is no device to ask, as
 *    in Embree and Open Image Denoise); no C++ exception ever crosses this
 *    boundary;
 *  - enum values are explicit and never reused.
 *
 * Units: metres; radiance in W/m^2/sr; point/spot intensity in W/sr; sun
 * irradiance in W/m^2. Colours are linear Rec.709 RGB.
 */
#ifndef LANTERN_LANTERN_H
#define LANTERN_LANTERN_H

#include <stddef.h>
#include <stdint.h>

#define LANTERN_VERSION_MAJOR 1
#define LANTERN_VERSION_MINOR 1
#define LANTERN_VERSION_PATCH 0
#define LANTERN_VERSION (LANTERN_VERSION_MAJOR * 10000 + LANTERN_VERSION_MINOR * 100 + LANTERN_VERSION_PATCH)

#if defined(_WIN32) && defined(LANTERN_BUILDING_LIBRARY)
#define LTN_API __declspec(dllexport)
#elif defined(_WIN32)
#define LTN_API __declspec(dllimport)
#elif defined(LANTERN_BUILDING_LIBRARY)
#define LTN_API __attribute__((visibility("default")))
#else
#define LTN_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* Error codes. */
typedef enum LTNError {
  LTN_ERROR_NONE = 0,
  LTN_ERROR_UNKNOWN = 1,
  LTN_ERROR_INVALID_ARGUMENT = 2,   /* NULL handle, bad value, wrong size */
  LTN_ERROR_INVALID_OPERATION = 3,  /* e.g. render before commit, use after release */
  LTN_ERROR_OUT_OF_MEMORY = 4,
  LTN_ERROR_UNSUPPORTED_FEATURE = 5,
  LTN_ERROR_IO = 6,                 /* a file could not be read or written */
  LTN_ERROR_INVALID_SCENE = 7,      /* the scene data is inconsistent (NaN, index out of range, ...) */
  LTN_ERROR_CANCELLED = 8,          /* ltnRender / ltnWait: ltnCancel stopped the render; returned only,
                                       never recorded (ltnGetError and the error callback do not see it) */
  LTN_ERROR_UNKNOWN_PARAMETER = 9
} LTNError;

/* Handles. Each kind of object has a C type of its own, so a compiler
 * refuses a light where a scene is wanted (C++: an error; C: the
 * incompatible-pointer-types diagnostic, an error from GCC 14). LTNObject is
 * any handle, for the calls every kind shares (retain, release, set, get,
 * commit); given the wrong kind at run time a call fails with
 * LTN_ERROR_INVALID_ARGUMENT. A handle is a name, not an address (never
 * dereference it). It names its object while any reference lives, the
 * host's or a scene's (a scene holds what is attached to it); once the last
 * is released the handle is invalid for good, and a call given it fails
 * with LTN_ERROR_INVALID_OPERATION, whatever objects were made since. */
typedef struct LTNDeviceTy* LTNDevice;
typedef struct LTNSceneTy* LTNScene;
typedef struct LTNMeshTy* LTNMesh;
typedef struct LTNMaterialTy* LTNMaterial;
typedef struct LTNLightTy* LTNLight;
typedef struct LTNCameraTy* LTNCamera;
typedef struct LTNRendererTy* LTNRenderer;
typedef void* LTNObject;

/* ---- version and errors ------------------------------------------------ */

/* The library's version as LANTERN_VERSION computes it (may differ from the header's). */
LTN_API int ltnGetVersion(void);

/* Returns the first error this thread recorded since the last call, and its
 * message (valid until the thread's next Lantern call); clears it. */
LTN_API LTNError ltnGetError(const char** message);
/* The code's name as this header spells it ("LTN_ERROR_INVALID_ARGUMENT"), or
 * "LTN_ERROR_UNKNOWN_CODE" for a value it does not define. Static storage;
 * records nothing. */
LTN_API const char* ltnGetErrorName(LTNError code);

typedef void (*LTNErrorFunction)(void* user, LTNError code, const char* message);
typedef void (*LTNLogFunction)(void* user, const char* message);
/* The callback for errors of calls that name no live device (see the
 * conventions above); NULL: none, the default. Called on the erring thread,
 * one call at a time; it may not call Lantern. Since 1.1. */
LTN_API void ltnSetErrorFunction(LTNErrorFunction fn, void* user);

/* ---- objects ------------------------------------------------------------- */

/* Adds one reference. */
LTN_API void ltnRetain(LTNObject object);
/* Drops one reference; the object is destroyed at zero. Releasing an object
 * that is already gone is detected and reported, never a crash. ltnRetain
 * and ltnRelease of NULL do nothing and report nothing, as free(NULL). */
LTN_API void ltnRelease(LTNObject object);

/* Named parameters (every kind's table: ltnGetObjectParameterInfo). Each
 * value is checked on its own when it is set, for every kind of object:
 * unknown names fail with LTN_ERROR_UNKNOWN_PARAMETER, wrong types,
 * NaN, infinities and out-of-range values with LTN_ERROR_INVALID_ARGUMENT,
 * and the object keeps its previous value. What depends on several values
 * (a zero light direction, a singular camera transform, a mesh without
 * indices, spp 0 without a time limit) is checked at ltnCommit. */
LTN_API LTNError ltnSetInt(LTNObject object, const char* name, int64_t value);
LTN_API LTNError ltnSetFloat(LTNObject object, const char* name, double value);
LTN_API LTNError ltnSetFloat3(LTNObject object, const char* name, float x, float y, float z);
LTN_API LTNError ltnSetFloatArray(LTNObject object, const char* name, const float* values, size_t count);
LTN_API LTNError ltnSetString(LTNObject object, const char* name, const char* value);
LTN_API LTNError ltnSetBool(LTNObject object, const char* name, int value);

/* Reads back a parameter's value: what was last set, else the default
 * (renderers and every scene-object kind; meshes' buffers are not
 * parameters). Unknown names fail with LTN_ERROR_UNKNOWN_PARAMETER, a getter
 * of another type with LTN_ERROR_INVALID_ARGUMENT (ltnGetFloat also reads an
 * INT, ltnGetInt a BOOL). ltnGetFloatArray copies up to `capacity` floats
 * (1, 3 or 16 of them) and sets *count to how many the value has.
 * ltnGetString's text stays valid until the object's next set or release. */
LTN_API LTNError ltnGetInt(LTNObject object, const char* name, int64_t* value);
LTN_API LTNError ltnGetFloat(LTNObject object, const char* name, double* value);
LTN_API LTNError ltnGetBool(LTNObject object, const char* name, int* value);
LTN_API LTNError ltnGetFloatArray(LTNObject object, const char* name, float* values, size_t capacity, size_t* count);
LTN_API LTNError ltnGetString(LTNObject object, const char* name, const char** value);

/* Validates the parameters set so far and makes them take effect. One rule
 * for every kind: an object with changes since its last ltnCommit (a set, a
 * buffer, a loaded file, an attach) is refused wherever it is used (attach,
 * a scene's commit, ltnRender) with LTN_ERROR_INVALID_OPERATION naming the
 * change, so an edit never silently goes missing; commit it first. */
LTN_API LTNError ltnCommit(LTNObject object);

/* ---- device ---------------------------------------------------------------- */

LTN_API LTNDevice ltnNewDevice(void);
LTN_API void ltnSetDeviceErrorFunction(LTNDevice device, LTNErrorFunction fn, void* user);
/* Warnings (skipped triangles, ignored glTF features, ...) go here; default: none. */
LTN_API void ltnSetDeviceLogFunction(LTNDevice device, LTNLogFunction fn, void* user);

/* ---- scene content ------------------------------------------------------- */

/* Materials: Blender's BSDFs. kind "diffuse" (Lambert), "glossy" (GGX, no
 * Fresnel; "mirror" is glossy at roughness 0), "glass" (a dielectric, smooth
 * or GGX-rough), "principled" (Blender 3.4's Principled BSDF, for Blender
 * 3.x hosts) or "principled_v2" (Blender 4.x's Principled BSDF as Cycles 4.2
 * renders it: sheen over coat over metal, glass and a specular layer over
 * diffuse, multiple-scattering GGX). Parameters:
 *   base_color (float3, 0.8), base_color_texture (string: image path; sRGB
 *   colour, its alpha channel the coverage), roughness (float in [0, 1]; 0,
 *   principled and principled_v2 0.5; alpha = roughness^2), metallic,
 *   specular (0.5), transmission, transmission_roughness (principled,
 *   [0, 1]; principled_v2 reads metallic and transmission, its Transmission
 *   Weight, not specular or transmission_roughness), ior (float, 1.5: glass,
 *   principled transmission, principled_v2 specular and transmission).
 *   principled_v2 only, in Blender 4.x's words: specular_ior_level ([0, 1],
 *   0.5: F0 of the IOR x 2 x level), specular_tint (float3, 1: dielectric F0
 *   tint, metals' edge tint), coat_weight ([0, 1], 0), coat_roughness ([0, 1],
 *   0.03), coat_ior (>= 1, 1.5), coat_tint (float3, 1: absorption through the
 *   coat), sheen_weight ([0, 1], 0), sheen_roughness ([0, 1], 0.5),
 *   sheen_tint (float3, 1), subsurface_weight ([0, 1], 0: rendered as
 *   diffuse for now; the scene's commit warns once). Common to all kinds:
 *   emission (float3, 0), emission_strength (float, 1), emission_texture
 *   (string: image path,
 *   multiplies emission), normal_texture (string: tangent-space normal map,
 *   +Y up, read as data), normal_strength (float, 1: scales the map's X and Y),
 *   alpha (float in [0, 1], 1), alpha_mode ("opaque", "mask": covered where
 *   alpha >= alpha_cutoff (0.5), "blend": a ray passes with probability
 *   1 - alpha), metallic_roughness_texture (string: image path, read as data,
 *   as glTF packs it: G multiplies roughness, B metallic),
 *   transmission_texture (string: image path, data: R multiplies
 *   transmission). Each texture slot has its UV set (int 0: the mesh's UV
 *   buffer, the default, 1: UV1): base_color_texture_uv, emission_texture_uv,
 *   normal_texture_uv, metallic_roughness_texture_uv,
 *   transmission_texture_uv. Images are read from files at commit (.png, .jpg, .exr,
 *   .hdr, .tif, .tga, .bmp: what OpenImageIO reads), or given in memory by
 *   ltnSetMaterialImage. A missing or unreadable file warns and renders
 *   (colour slots: magenta; data slots: as if no texture). */
LTN_API LTNMaterial ltnNewMaterial(LTNDevice device, const char* kind);

typedef enum LTNColorSpace {
  LTN_COLORSPACE_SRGB = 0,  /* Blender's "sRGB": decoded to linear after filtering, as Cycles does */
  LTN_COLORSPACE_LINEAR = 1 /* Blender's "Linear Rec.709" / "Non-Color": used as given */
} LTNColorSpace;
/* Gives a texture slot (a "..._texture" parameter's name) an image from
 * memory instead of a file: width x height pixels of `channels` floats each
 * (1 grey, 2 grey and alpha, 3 RGB, 4 RGBA), rows in `order` (Blender's
 * Image.pixels is LTN_ROWS_BOTTOM_UP). The pixels are copied at once; the
 * slot's string parameter then reads "<memory>". Setting the slot's path
 * again replaces the image. Takes effect at the material's commit. */
typedef enum LTNRowOrder { LTN_ROWS_TOP_DOWN = 0, LTN_ROWS_BOTTOM_UP = 1 } LTNRowOrder;
LTN_API LTNError ltnSetMaterialImage(LTNMaterial material, const char* slot, const float* pixels, int width, int height,
                                     int channels, LTNRowOrder order, LTNColorSpace space);

typedef enum LTNBufferType {
  LTN_BUFFER_POSITION = 0, /* float x3 per vertex */
  LTN_BUFFER_NORMAL = 1,   /* float x3 per vertex (optional) */
  LTN_BUFFER_UV = 2,       /* float x2 per vertex (optional); as glTF: u = 0 the image's left column, v = 0 its top row */
  LTN_BUFFER_INDEX = 3,    /* uint32 x3 per triangle */
  LTN_BUFFER_MATERIAL = 4, /* uint32 per triangle: index into the scene's materials (optional) */
  LTN_BUFFER_UV1 = 5       /* float x2 per vertex (optional): the second UV set, read by textures whose X_uv is 1 */
} LTNBufferType;

/* Meshes: parameters transform (float[16], column-major object-to-world),
 * material (int: scene material index for all triangles without a MATERIAL buffer). */
LTN_API LTNMesh ltnNewMesh(LTNDevice device);
/* Copies `count` elements of the buffer's fixed format (the mesh then has
 * changes to commit). */
LTN_API LTNError ltnSetMeshBuffer(LTNMesh mesh, LTNBufferType type, const void* data, size_t count);

/* Lights: kind "point", "spot", "rect", "disk" or "sun". Parameters:
 *   color (float3, 1), strength (float, 1: W/sr point/spot, W/m^2/sr rect/disk, W/m^2 sun),
 *   position (float3), direction (float3: spot axis, area normal, sun travel direction),
 *   up (float3: rect/disk orientation), radius (point/spot), size_x, size_y (rect/disk),
 *   spot_size, spot_blend (Blender's), spot_axis_cosine (bool, 1: the cone's mask times the
 *   cosine to its axis, as Cycles 3.x; 0: the mask alone, as Cycles 4.0 and later),
 *   angle (sun angular diameter, radians). */
LTN_API LTNLight ltnNewLight(LTNDevice device, const char* kind);

/* Cameras: kind "perspective" or "orthographic". Parameters:
 *   transform (float[16] camera-to-world; the camera looks down -Z, +Y up),
 *   fov (radians across the fitted side), sensor_fit ("auto", "horizontal", "vertical"),
 *   ortho_size, shift_x, shift_y, near_clip, aspect (the width / height the
 *   camera was made for, 0: unknown; `lantern` sizes images by it). */
LTN_API LTNCamera ltnNewCamera(LTNDevice device, const char* kind);

/* Scenes. Parameters: world_color (float3). Objects are live: Attach*
 * makes the scene hold a reference to a committed object (an uncommitted
 * or changed-since-commit one is refused) and returns its index among the
 * scene's objects of that kind (materials: the index meshes refer to), or
 * -1 on error. The scene's ltnCommit reads each attached object's committed
 * state, so an edit shows once the object and then the scene are committed;
 * ltnRender refuses a scene one of whose objects has changed since the
 * scene's commit. An object is attached to a scene at most once (again:
 * LTN_ERROR_INVALID_OPERATION); releasing the host's handle leaves it in the
 * scene. Light indices are not light ids (ltnGetLightInfo): ids count
 * emissive mesh primitives first. The camera is live too (ltnSceneSetCamera
 * replaces it). Not thread-safe against itself: commit a scene and its
 * objects from one thread at a time. */
LTN_API LTNScene ltnNewScene(LTNDevice device);
LTN_API int ltnSceneAttachMaterial(LTNScene scene, LTNMaterial material);
LTN_API int ltnSceneAttachMesh(LTNScene scene, LTNMesh mesh);
LTN_API int ltnSceneAttachLight(LTNScene scene, LTNLight light);
LTN_API LTNError ltnSceneSetCamera(LTNScene scene, LTNCamera camera);
/* Adds a glTF 2.0 file's content (.gltf or .glb). `camera` picks a camera by
 * node or camera name, replacing the scene's. With NULL or "" the file's first
 * camera is taken only if the scene has none yet (ltnSceneSetCamera or an
 * earlier load gave it one); a scene that then still has none gets a default
 * camera that frames it. ltnSceneSetCamera always replaces the camera. The
 * file's content is copied into the scene (it is not live). */
LTN_API LTNError ltnSceneLoadGLTF(LTNScene scene, const char* path, const char* camera);
/* The same with the whole file placed by `transform` (float[16],
 * column-major, applied after the file's own node transforms: its meshes,
 * lights and camera move with it). NULL is the identity. */
LTN_API LTNError ltnSceneLoadGLTFTransformed(LTNScene scene, const char* path, const char* camera, const float transform[16]);

typedef enum LTNLightKind {
  LTN_LIGHT_MESH = 0, LTN_LIGHT_POINT = 1, LTN_LIGHT_SPOT = 2, LTN_LIGHT_RECT = 3, LTN_LIGHT_DISK = 4, LTN_LIGHT_SUN = 5
} LTNLightKind;
typedef struct LTNLightInfo {
  LTNLightKind kind;
  float power;       /* emitted power (luminance-weighted W), what power sampling uses */
  float position[3]; /* centre of its bounds (suns: 0) */
  float area;        /* emitting area (0 for points, spots, suns) */
} LTNLightInfo;
/* Light ids run from 0 to the scene's light count - 1: emissive mesh
 * primitives first (in glTF / attach order), then light objects in order. */
LTN_API LTNError ltnGetLightInfo(LTNScene scene, uint32_t light_id, LTNLightInfo* info);

typedef struct LTNSceneInfo {
  uint64_t triangles, skipped_triangles, meshes, materials;
  uint64_t lights_mesh, lights_point, lights_spot, lights_rect, lights_disk, lights_sun;
  float bounds_min[3], bounds_max[3];
  uint64_t bytes;
  /* the camera's intended width/height ratio (0 when unknown) */
  float camera_aspect;
} LTNSceneInfo;
/* Information about a committed scene. */
LTN_API LTNError ltnGetSceneInfo(LTNScene scene, LTNSceneInfo* info);

typedef struct LTNExtensionInfo {
  const char* name; /* e.g. "KHR_materials_transmission"; valid while the scene lives and loads nothing more */
  int honoured;     /* 1: Lantern renders what it describes; 0: ignored (the load warned) */
} LTNExtensionInfo;
/* The glTF extensions that the files loaded into `scene` use (extensionsUsed),
 * index 0, 1, ...: returns 1 and fills `info`, or 0 past the last (or on an
 * error, which ltnGetError reports). */
LTN_API int ltnGetSceneExtension(LTNScene scene, int index, LTNExtensionInfo* info);

/* ---- rendering ----------------------------------------------------------- */

/* Renderers. Parameters (see ltnGetParameterInfo): integrator, width, height,
 * spp, time_limit, seed, threads, path.*, photon.* */
LTN_API LTNRenderer ltnNewRenderer(LTNDevice device);
/* Renders through `camera` (committed, live: its state at each ltnRender)
 * instead of the scene's, so one scene serves several cameras; NULL goes back
 * to the scene's camera. The renderer holds a reference to it. */
LTN_API LTNError ltnRendererSetCamera(LTNRenderer renderer, LTNCamera camera);

typedef enum LTNParameterType {
  LTN_TYPE_INT = 0, LTN_TYPE_FLOAT = 1, LTN_TYPE_STRING = 2, LTN_TYPE_BOOL = 3,
  LTN_TYPE_FLOAT3 = 4, /* ltnSetFloat3 (or a 3-float array) */
  LTN_TYPE_MATRIX = 5  /* a 16-float array, column-major */
} LTNParameterType;
typedef struct LTNParameterInfo {
  const char* name;
  LTNParameterType type;
  const char* default_value;
  double min, max;
  const char* choices; /* '|'-separated, or "" */
  const char* description;
} LTNParameterInfo;
/* Enumerates the renderer's parameters: index from 0; returns 0 past the end
 * (no error), and 0 with LTN_ERROR_INVALID_ARGUMENT recorded when `info` is NULL. */
LTN_API int ltnGetParameterInfo(int index, LTNParameterInfo* info);
/* The same for every kind of object: `kind` is "renderer", "material", "mesh",
 * "light", "camera" or "scene" (an unknown kind records
 * LTN_ERROR_INVALID_ARGUMENT). A new object holds each default_value
 * ("identity" for a matrix, numbers separated by spaces for a float3, "" for
 * none, e.g. no texture); min and max bound every number set (for some, the
 * bound itself is refused: ior, sizes, ortho_size, spot_size and fov above 0,
 * fov and a sun's angle below pi). */
LTN_API int ltnGetObjectParameterInfo(const char* kind, int index, LTNParameterInfo* info);

/* Renders the committed scene with the committed renderer; blocks. A renderer
 * renders one scene at a time: while it renders (ltnRender or ltnRenderAsync,
 * from any thread) another ltnRender or ltnRenderAsync on it fails with
 * LTN_ERROR_INVALID_OPERATION and leaves the running render as it is; of two
 * threads calling at once exactly one starts. ltnWait may be called from any
 * thread. Different renderers render concurrently. */
LTN_API LTNError ltnRender(LTNRenderer renderer, LTNScene scene);
/* Starts rendering on a background thread and returns at once. */
LTN_API LTNError ltnRenderAsync(LTNRenderer renderer, LTNScene scene);
/* Asks a render to stop; it stops within milliseconds, leaving a valid image. */
LTN_API LTNError ltnCancel(LTNRenderer renderer);
/* Waits for an asynchronous render; returns its outcome: LTN_ERROR_NONE,
 * LTN_ERROR_CANCELLED (not recorded), or the error it failed with (recorded
 * as this thread's error, and passed to the error callback, here). */
LTN_API LTNError ltnWait(LTNRenderer renderer);

typedef enum LTNPhase {
  LTN_PHASE_IDLE = 0, LTN_PHASE_PREPROCESS = 1, LTN_PHASE_RENDER = 2,
  LTN_PHASE_DONE = 3, LTN_PHASE_CANCELLED = 4, LTN_PHASE_FAILED = 5,
  LTN_PHASE_IMPORTONS = 6, /* photon integrator: tracing importons from the camera */
  LTN_PHASE_PHOTONS = 7,   /* photon integrator: tracing photons and building the maps */
  LTN_PHASE_BUILD = 8,
  LTN_PHASE_LIGHT_IDS = 9  /* light.sampler photon / photon-guided: tracing photons that tell which lights reach where */
} LTNPhase;
typedef struct LTNProgress {
  LTNPhase phase;
  double fraction;   /* 0..1 of the current phase */
  double elapsed;    /* seconds */
  double remaining;  /* estimated seconds, -1 if unknown */
  uint64_t samples;  /* pixel samples so far */
} LTNProgress;
LTN_API LTNError ltnGetProgress(LTNRenderer renderer, LTNProgress* progress);
/* Called on the rendering thread (ltnRender's caller, or ltnRenderAsync's
 * background thread; never two calls at once) when the phase changes and
 * after each pass over the image, with the progress then; return 0 to cancel
 * the render (as ltnCancel), non-zero to go on. NULL removes it. It must not
 * call Lantern on this renderer, except ltnGetProgress and
 * ltnReadFramebuffer. Set between renders. */
typedef int (*LTNProgressFunction)(void* user, const LTNProgress* progress);
LTN_API LTNError ltnSetRendererProgressFunction(LTNRenderer renderer, LTNProgressFunction fn, void* user);

/* Copies the current image as RGBA float32 (linear); `size` must be at least
 * width * height * 4 * sizeof(float), with the statistics "width" and
 * "height" (the render border's size under use_crop_to_border, else the
 * renderer's width and height). Pixels outside a render border without crop
 * are 0, alpha included. film_exposure is applied. Safe to call while
 * rendering. */
LTN_API LTNError ltnReadFramebuffer(LTNRenderer renderer, float* rgba, size_t size, LTNRowOrder order);
/* Copies a pass of the current image, laid out as ltnReadFramebuffer's:
 * "combined" (RGBA, 4 floats a pixel: the framebuffer), or a first-hit pass
 * the renderer was set to keep: "z" (1 float: depth along the camera's view
 * axis, 1e10 where nothing is hit; use_pass_z), "normal" (3: the world
 * shading normal facing the camera; use_pass_normal), "albedo" (3: the base
 * colour, textures included, 0 on lamps and the background;
 * use_pass_albedo). First-hit passes are the mean over a pixel's samples and
 * are not scaled by film_exposure. A pass that was not kept fails with
 * LTN_ERROR_INVALID_OPERATION naming its parameter, an unknown name with
 * LTN_ERROR_INVALID_ARGUMENT. */
LTN_API LTNError ltnReadPass(LTNRenderer renderer, const char* pass, float* data, size_t size, LTNRowOrder order);
/* Writes the current image, in the format its extension names: .exr (linear
 * float, zip), .hdr, .tif/.tiff (linear float), .png, .jpg, .bmp, .tga (sRGB
 * 8-bit), with the render settings in the file's metadata. An extension with
 * no format fails with LTN_ERROR_INVALID_ARGUMENT (as ltnCheckImagePath
 * says), a file that cannot be written with LTN_ERROR_IO. */
LTN_API LTNError ltnWriteImage(LTNRenderer renderer, const char* path);
/* Checks, before a render, that ltnWriteImage and ltnWritePhotonTopView have
 * a format for `path` (chosen by its extension): LTN_ERROR_NONE if so, else
 * LTN_ERROR_INVALID_ARGUMENT with a message naming the extension. It reads
 * only the name: whether the directory exists or can be written is the
 * host's to check. Needs no device; the error is this thread's. */
LTN_API LTNError ltnCheckImagePath(const char* path);

/* Statistics of the last (or running) render, by name, so new ones never
 * change the ABI: ltnGetStatisticInfo enumerates them (index from 0; returns 0
 * past the end, and 0 with LTN_ERROR_INVALID_ARGUMENT recorded when `info` is
 * NULL); each has a type (LTN_TYPE_INT, LTN_TYPE_FLOAT or LTN_TYPE_STRING), a
 * unit ("", "s", "bytes", "m") and a description. ltnGetStatisticFloat also
 * reads INT statistics; a string stays valid while the library is loaded.
 * Statistics of another integrator read 0. Before any render:
 * LTN_ERROR_INVALID_OPERATION. The statistics (each one's description says
 * what it measures): samples, rays, invalid_samples, preprocess_seconds,
 * render_seconds, film_bytes, scene_bytes, peak_memory_bytes (the whole
 * process's peak resident memory, the host's included), spp_done, width,
 * height (of the image ltnReadFramebuffer writes: the border's with
 * use_crop_to_border), importons, photons_traced, global_photons,
 * caustic_photons, photon_map_bytes, importon_map_bytes,
 * photon_record_bytes, importance_scale, photon_trace_seconds,
 * photon_build_seconds, light_sampler, shading_points, average_lights_on,
 * light_id_photons, light_id_bytes, light_query_radius. */
typedef struct LTNStatisticInfo {
  const char* name;
  LTNParameterType type;
  const char* unit;
  const char* description;
} LTNStatisticInfo;
LTN_API int ltnGetStatisticInfo(int index, LTNStatisticInfo* info);
LTN_API LTNError ltnGetStatisticInt(LTNRenderer renderer, const char* name, int64_t* value);
LTN_API LTNError ltnGetStatisticFloat(LTNRenderer renderer, const char* name, double* value);
LTN_API LTNError ltnGetStatisticString(LTNRenderer renderer, const char* name, const char** value);

/* ---- photon maps (integrator "photon") ------------------------------------ */

typedef enum LTNPhotonMap { LTN_PHOTON_MAP_GLOBAL = 0, LTN_PHOTON_MAP_CAUSTIC = 1 } LTNPhotonMap;
/* Copies up to `capacity` stored photon positions (3 floats each) of the last
 * render's photon map; *count receives how many the map holds. */
LTN_API LTNError ltnReadPhotons(LTNRenderer renderer, LTNPhotonMap map, float* xyz, size_t capacity, size_t* count);
/* Writes the stored photons seen from above (XZ plane; global blue, caustic
 * orange) as an image `width` pixels wide: Keller & Wald's Figures 1, 2, 4. */
LTN_API LTNError ltnWritePhotonTopView(LTNRenderer renderer, const char* path, int width);

/* ---- direct light (light.sampler photon / photon-guided) ------------------ */

/* The lights the last render's light-id photons found around point p whose
 * surface faces n (Keller & Wald's L_on): up to `capacity` ids, ascending, in
 * `ids`; *count receives how many there are (at most 64). */
LTN_API LTNError ltnQueryLights(LTNRenderer renderer, const float p[3], const float n[3], uint32_t* ids, size_t capacity,
                                size_t* count);

#ifdef __cplusplus
}
#endif

#endif /* LANTERN_LANTERN_H */
