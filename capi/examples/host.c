/* What a host application does with Lantern, through the C API alone:
 *  - builds a scene from its own buffers: a floor with a UV set and a
 *    checker texture made in memory, a box, an area lamp;
 *  - reads back a parameter and a table's default;
 *  - renders asynchronously, following the render through a progress
 *    function (called on the rendering thread) and ltnGetProgress, then
 *    renders again from a second camera and cancels that render part way,
 *    which leaves a valid image;
 *  - reads the framebuffer, the albedo and normal passes a denoiser takes,
 *    and every statistic, by name, and writes images.
 *   host [OUT_PREFIX] [SPP]     writes OUT_PREFIX.png and OUT_PREFIX-cancelled.png */
#include <lantern/lantern.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static int fail(const char* what) {
  const char* message = "";
  LTNError e = ltnGetError(&message);
  fprintf(stderr, "host: %s failed: %s: %s\n", what, ltnGetErrorName(e), message);
  return 1;
}

static void on_error(void* user, LTNError code, const char* message) {
  (void)user;
  fprintf(stderr, "host: lantern error %s: %s\n", ltnGetErrorName(code), message);
}

static void on_log(void* user, const char* message) {
  (void)user;
  fprintf(stderr, "host: lantern says: %s\n", message);
}

/* Counts the calls; asks for a cancel once `cancel_after` render passes are done (0: never). */
typedef struct Watch {
  int calls, passes, cancel_after;
  LTNPhase last_phase;
} Watch;

static int on_progress(void* user, const LTNProgress* p) {
  Watch* w = (Watch*)user;
  ++w->calls;
  if (p->phase != w->last_phase) printf("  phase %d at %.2f s\n", (int)p->phase, p->elapsed);
  w->last_phase = p->phase;
  if (p->phase == LTN_PHASE_RENDER) ++w->passes;
  return !(w->cancel_after > 0 && w->passes >= w->cancel_after);
}

static void sleep_ms(int ms) {
  struct timespec t;
  t.tv_sec = ms / 1000;
  t.tv_nsec = (long)(ms % 1000) * 1000000L;
  nanosleep(&t, NULL);
}

/* A camera at `eye` looking at the origin, +Y up. */
static LTNCamera camera_at(LTNDevice device, float ex, float ey, float ez) {
  float f[3], r[3], u[3], m[16], l;
  LTNCamera c = ltnNewCamera(device, "perspective");
  f[0] = -ex; f[1] = -ey; f[2] = -ez;
  l = sqrtf(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
  f[0] /= l; f[1] /= l; f[2] /= l;
  r[0] = -f[2]; r[1] = 0; r[2] = f[0]; /* f x (0, 1, 0) */
  l = sqrtf(r[0] * r[0] + r[2] * r[2]);
  r[0] /= l; r[2] /= l;
  u[0] = r[1] * f[2] - r[2] * f[1]; u[1] = r[2] * f[0] - r[0] * f[2]; u[2] = r[0] * f[1] - r[1] * f[0];
  m[0] = r[0]; m[1] = r[1]; m[2] = r[2]; m[3] = 0;
  m[4] = u[0]; m[5] = u[1]; m[6] = u[2]; m[7] = 0;
  m[8] = -f[0]; m[9] = -f[1]; m[10] = -f[2]; m[11] = 0;
  m[12] = ex; m[13] = ey; m[14] = ez; m[15] = 1;
  ltnSetFloatArray(c, "transform", m, 16);
  ltnSetFloat(c, "fov", 0.8);
  ltnCommit(c);
  return c;
}

/* Renders asynchronously, polling progress the way a UI thread would. */
static LTNError render_and_watch(LTNRenderer renderer, LTNScene scene) {
  LTNProgress p;
  if (ltnRenderAsync(renderer, scene) != LTN_ERROR_NONE) return LTN_ERROR_UNKNOWN;
  for (;;) {
    ltnGetProgress(renderer, &p);
    if (p.phase == LTN_PHASE_DONE || p.phase == LTN_PHASE_CANCELLED || p.phase == LTN_PHASE_FAILED) break;
    sleep_ms(20);
  }
  return ltnWait(renderer);
}

static void print_statistics(LTNRenderer renderer) {
  LTNStatisticInfo info;
  int i;
  for (i = 0; ltnGetStatisticInfo(i, &info); ++i) {
    int64_t n;
    double x;
    const char* s;
    if (info.type == LTN_TYPE_INT && ltnGetStatisticInt(renderer, info.name, &n) == LTN_ERROR_NONE)
      printf("  %-22s %lld %s\n", info.name, (long long)n, info.unit);
    else if (info.type == LTN_TYPE_FLOAT && ltnGetStatisticFloat(renderer, info.name, &x) == LTN_ERROR_NONE)
      printf("  %-22s %g %s\n", info.name, x, info.unit);
    else if (info.type == LTN_TYPE_STRING && ltnGetStatisticString(renderer, info.name, &s) == LTN_ERROR_NONE)
      printf("  %-22s %s\n", info.name, s);
  }
}

int main(int argc, char** argv) {
  const char* prefix = argc > 1 ? argv[1] : "host";
  int spp = argc > 2 ? atoi(argv[2]) : 16;
  char path[1024];
  /* A floor 4 m wide with UVs repeating the checker twice, and a box. */
  const float floor_p[12] = {-2, 0, -2, -2, 0, 2, 2, 0, 2, 2, 0, -2};
  const float floor_n[12] = {0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0};
  const float floor_uv[8] = {0, 0, 0, 2, 2, 2, 2, 0};
  const uint32_t quad_idx[6] = {0, 1, 2, 0, 2, 3};
  float box_p[24];
  uint32_t box_idx[36];
  static const uint32_t faces[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  float checker[64 * 64 * 3];
  LTNDevice device;
  LTNScene scene;
  LTNMaterial floor_m, box_m;
  LTNMesh floor_mesh, box_mesh;
  LTNLight lamp;
  LTNCamera front, side;
  LTNRenderer renderer;
  Watch watch = {0, 0, 0, LTN_PHASE_IDLE};
  double roughness = -1;
  int i, f, floor_index, box_index, width = 0;
  int64_t w = 0, h = 0;
  float* rgba;
  LTNError outcome;

  printf("Lantern %d (header %d)\n", ltnGetVersion(), LANTERN_VERSION);
  ltnSetErrorFunction(on_error, NULL); /* errors that name no device */
  device = ltnNewDevice();
  if (!device) return fail("ltnNewDevice");
  ltnSetDeviceErrorFunction(device, on_error, NULL);
  ltnSetDeviceLogFunction(device, on_log, NULL);
  scene = ltnNewScene(device);

  /* An 8 x 8 checker of 64 x 64 texels, made here: an image in memory, sRGB. */
  for (i = 0; i < 64 * 64; ++i) {
    float v = ((i % 64) / 8 + (i / 64) / 8) % 2 ? 0.9f : 0.2f;
    checker[3 * i] = v;
    checker[3 * i + 1] = v;
    checker[3 * i + 2] = 0.7f * v;
  }
  floor_m = ltnNewMaterial(device, "diffuse");
  if (ltnSetMaterialImage(floor_m, "base_color_texture", checker, 64, 64, 3, LTN_ROWS_TOP_DOWN, LTN_COLORSPACE_SRGB) != LTN_ERROR_NONE)
    return fail("ltnSetMaterialImage");
  ltnSetFloat3(floor_m, "base_color", 1, 1, 1);
  if (ltnCommit(floor_m) != LTN_ERROR_NONE) return fail("floor material");
  floor_index = ltnSceneAttachMaterial(scene, floor_m);
  box_m = ltnNewMaterial(device, "principled");
  ltnGetFloat(box_m, "roughness", &roughness); /* the table's default: Blender's 0.5 */
  ltnSetFloat3(box_m, "base_color", 0.9f, 0.6f, 0.2f);
  ltnSetFloat(box_m, "metallic", 1);
  ltnSetFloat(box_m, "roughness", roughness * 0.6);
  if (ltnCommit(box_m) != LTN_ERROR_NONE) return fail("box material");
  box_index = ltnSceneAttachMaterial(scene, box_m);
  printf("principled roughness starts at %g\n", roughness);

  floor_mesh = ltnNewMesh(device);
  ltnSetMeshBuffer(floor_mesh, LTN_BUFFER_POSITION, floor_p, 4);
  ltnSetMeshBuffer(floor_mesh, LTN_BUFFER_NORMAL, floor_n, 4);
  ltnSetMeshBuffer(floor_mesh, LTN_BUFFER_UV, floor_uv, 4);
  ltnSetMeshBuffer(floor_mesh, LTN_BUFFER_INDEX, quad_idx, 2);
  ltnSetInt(floor_mesh, "material", floor_index);
  if (ltnCommit(floor_mesh) != LTN_ERROR_NONE || ltnSceneAttachMesh(scene, floor_mesh) < 0) return fail("floor mesh");

  for (i = 0; i < 8; ++i) { /* corner i: x, y, z from its bits */
    box_p[3 * i] = i & 4 ? 0.5f : -0.5f;
    box_p[3 * i + 1] = i & 2 ? 1.0f : 0.0f;
    box_p[3 * i + 2] = i & 1 ? 0.5f : -0.5f;
  }
  for (f = 0; f < 6; ++f) {
    const uint32_t* q = faces[f];
    uint32_t t[6];
    t[0] = q[0]; t[1] = q[1]; t[2] = q[2]; t[3] = q[0]; t[4] = q[2]; t[5] = q[3];
    memcpy(box_idx + 6 * f, t, sizeof t);
  }
  box_mesh = ltnNewMesh(device);
  ltnSetMeshBuffer(box_mesh, LTN_BUFFER_POSITION, box_p, 8);
  ltnSetMeshBuffer(box_mesh, LTN_BUFFER_INDEX, box_idx, 12);
  ltnSetInt(box_mesh, "material", box_index);
  if (ltnCommit(box_mesh) != LTN_ERROR_NONE || ltnSceneAttachMesh(scene, box_mesh) < 0) return fail("box mesh");

  lamp = ltnNewLight(device, "rect");
  ltnSetFloat3(lamp, "position", 0, 2.5f, 0);
  ltnSetFloat3(lamp, "direction", 0, -1, 0);
  ltnSetFloat3(lamp, "up", 0, 0, 1);
  ltnSetFloat(lamp, "size_x", 1.5);
  ltnSetFloat(lamp, "size_y", 1.5);
  ltnSetFloat(lamp, "strength", 8);
  if (ltnCommit(lamp) != LTN_ERROR_NONE || ltnSceneAttachLight(scene, lamp) < 0) return fail("lamp");

  front = camera_at(device, 0, 1.6f, 3.5f);
  side = camera_at(device, 3, 2, 1);
  if (ltnSceneSetCamera(scene, front) != LTN_ERROR_NONE) return fail("camera");
  if (ltnCommit(scene) != LTN_ERROR_NONE) return fail("ltnCommit(scene)");
  /* The scene holds what is attached: the host's references can go now. */
  ltnRelease(floor_m);
  ltnRelease(box_m);
  ltnRelease(floor_mesh);
  ltnRelease(box_mesh);
  ltnRelease(front);

  renderer = ltnNewRenderer(device);
  ltnSetInt(renderer, "width", 320);
  ltnSetInt(renderer, "height", 240);
  ltnSetInt(renderer, "spp", spp);
  ltnSetString(renderer, "filter_type", "blackman_harris");
  ltnSetFloat(renderer, "filter_width", 1.5);
  ltnSetBool(renderer, "use_pass_albedo", 1);
  ltnSetBool(renderer, "use_pass_normal", 1);
  if (ltnCommit(renderer) != LTN_ERROR_NONE) return fail("ltnCommit(renderer)");
  ltnSetRendererProgressFunction(renderer, on_progress, &watch);

  printf("render 1: %d spp, asynchronously\n", spp);
  if (render_and_watch(renderer, scene) != LTN_ERROR_NONE) return fail("render 1");
  printf("  %d progress calls, %d in the render phase\n", watch.calls, watch.passes);
  ltnGetStatisticInt(renderer, "width", &w);
  ltnGetStatisticInt(renderer, "height", &h);
  width = (int)w;
  rgba = (float*)malloc((size_t)w * (size_t)h * 4 * sizeof(float));
  if (!rgba || ltnReadFramebuffer(renderer, rgba, (size_t)w * (size_t)h * 4 * sizeof(float), LTN_ROWS_TOP_DOWN) != LTN_ERROR_NONE)
    return fail("ltnReadFramebuffer");
  printf("  centre pixel %.3f %.3f %.3f\n", rgba[4 * (h / 2 * width + width / 2)], rgba[4 * (h / 2 * width + width / 2) + 1],
         rgba[4 * (h / 2 * width + width / 2) + 2]);
  /* The passes, 3 floats a pixel: the mean albedo, and the share of pixels
   * whose normal points up (the floor). */
  if (ltnReadPass(renderer, "albedo", rgba, (size_t)w * (size_t)h * 3 * sizeof(float), LTN_ROWS_TOP_DOWN) != LTN_ERROR_NONE)
    return fail("ltnReadPass(albedo)");
  {
    double mean = 0;
    int up = 0;
    for (i = 0; i < (int)(w * h); ++i) mean += (rgba[3 * i] + rgba[3 * i + 1] + rgba[3 * i + 2]) / (3.0 * (double)(w * h));
    if (ltnReadPass(renderer, "normal", rgba, (size_t)w * (size_t)h * 3 * sizeof(float), LTN_ROWS_TOP_DOWN) != LTN_ERROR_NONE)
      return fail("ltnReadPass(normal)");
    for (i = 0; i < (int)(w * h); ++i) up += rgba[3 * i + 1] > 0.99f;
    printf("  passes: mean albedo %.3f, %.0f%% of the pixels face up\n", mean, 100.0 * up / (double)(w * h));
  }
  free(rgba);
  print_statistics(renderer);
  snprintf(path, sizeof path, "%s.png", prefix);
  if (ltnWriteImage(renderer, path) != LTN_ERROR_NONE) return fail("ltnWriteImage");
  printf("wrote %s\n", path);

  /* Render 2: the side camera on the renderer (the scene keeps its own), far
   * more samples than wanted, cancelled by the progress function after two
   * passes. The image holds the passes done. */
  ltnRendererSetCamera(renderer, side);
  ltnRelease(side);
  ltnSetInt(renderer, "spp", 100000);
  ltnCommit(renderer);
  watch.calls = watch.passes = 0;
  watch.cancel_after = 2;
  outcome = render_and_watch(renderer, scene);
  if (outcome != LTN_ERROR_CANCELLED) return fail("render 2 (expected a cancel)");
  ltnGetStatisticInt(renderer, "spp_done", &w);
  printf("render 2: cancelled after %lld spp, as asked\n", (long long)w);
  snprintf(path, sizeof path, "%s-cancelled.png", prefix);
  if (ltnWriteImage(renderer, path) != LTN_ERROR_NONE) return fail("ltnWriteImage");
  printf("wrote %s\n", path);

  ltnRelease(renderer);
  ltnRelease(lamp);
  ltnRelease(scene);
  ltnRelease(device);
  return 0;
}
