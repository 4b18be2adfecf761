/* A Cornell box built from buffers through the C API alone, rendered and
 * written to an image: what any C host does to embed Lantern.
 *   cornell_c [OUT.png] [SPP] */
#include <lantern/lantern.h>
#include <stdio.h>
#include <stdlib.h>

static int fail(const char* what) {
  const char* message = "";
  LTNError e = ltnGetError(&message);
  fprintf(stderr, "cornell: %s failed: error %d: %s\n", what, (int)e, message);
  return 1;
}

/* Appends a quad (4 corners, counter-clockwise seen from the front). */
static void quad(float* p, unsigned* idx, unsigned* mat, int* nq, const float c[12], unsigned material) {
  int i, q = *nq;
  for (i = 0; i < 12; ++i) p[q * 12 + i] = c[i];
  idx[q * 6 + 0] = q * 4; idx[q * 6 + 1] = q * 4 + 1; idx[q * 6 + 2] = q * 4 + 2;
  idx[q * 6 + 3] = q * 4; idx[q * 6 + 4] = q * 4 + 2; idx[q * 6 + 5] = q * 4 + 3;
  mat[q * 2] = mat[q * 2 + 1] = material;
  *nq = q + 1;
}

/* A diffuse material attached to the scene (lamp: a warm emitter); its index. */
static int diffuse(LTNDevice device, LTNScene scene, float r, float g, float b, int lamp) {
  int index;
  LTNMaterial m = ltnNewMaterial(device, "diffuse");
  ltnSetFloat3(m, "base_color", r, g, b);
  if (lamp) ltnSetFloat3(m, "emission", 17, 12, 4);
  ltnCommit(m);
  index = ltnSceneAttachMaterial(scene, m);
  ltnRelease(m); /* the scene holds it */
  return index;
}

int main(int argc, char** argv) {
  const char* out = argc > 1 ? argv[1] : "cornell.png";
  int spp = argc > 2 ? atoi(argv[2]) : 64;
  float pos[7 * 12];
  unsigned idx[7 * 6], mat[7 * 2];
  int nq = 0, white, red, green, light;
  const float floor_[12] = {-1, 0, -1, -1, 0, 1, 1, 0, 1, 1, 0, -1};
  const float ceiling[12] = {-1, 2, -1, 1, 2, -1, 1, 2, 1, -1, 2, 1};
  const float back[12] = {-1, 0, -1, 1, 0, -1, 1, 2, -1, -1, 2, -1};
  const float left[12] = {-1, 0, -1, -1, 2, -1, -1, 2, 1, -1, 0, 1};
  const float right[12] = {1, 0, -1, 1, 0, 1, 1, 2, 1, 1, 2, -1};
  const float lamp[12] = {-0.25f, 1.99f, -0.2f, 0.25f, 1.99f, -0.2f, 0.25f, 1.99f, 0.2f, -0.25f, 1.99f, 0.2f};
  const float cam[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 1, 3.9f, 1};
  LTNDevice device;
  LTNScene scene;
  LTNMesh mesh;
  LTNCamera camera;
  LTNRenderer renderer;
  int64_t spp_done = 0, rays = 0;
  double seconds = 0;

  printf("Lantern %d (header %d)\n", ltnGetVersion(), LANTERN_VERSION);
  device = ltnNewDevice();
  if (!device) return fail("ltnNewDevice");
  scene = ltnNewScene(device);

  /* Objects are live: each material is an object of its own. */
  white = diffuse(device, scene, 0.725f, 0.71f, 0.68f, 0);
  red = diffuse(device, scene, 0.63f, 0.065f, 0.05f, 0);
  green = diffuse(device, scene, 0.14f, 0.45f, 0.091f, 0);
  light = diffuse(device, scene, 0, 0, 0, 1);
  if (light < 0) return fail("materials");

  quad(pos, idx, mat, &nq, floor_, (unsigned)white);
  quad(pos, idx, mat, &nq, ceiling, (unsigned)white);
  quad(pos, idx, mat, &nq, back, (unsigned)white);
  quad(pos, idx, mat, &nq, left, (unsigned)red);
  quad(pos, idx, mat, &nq, right, (unsigned)green);
  quad(pos, idx, mat, &nq, lamp, (unsigned)light);
  mesh = ltnNewMesh(device);
  ltnSetMeshBuffer(mesh, LTN_BUFFER_POSITION, pos, (size_t)nq * 4);
  ltnSetMeshBuffer(mesh, LTN_BUFFER_INDEX, idx, (size_t)nq * 2);
  ltnSetMeshBuffer(mesh, LTN_BUFFER_MATERIAL, mat, (size_t)nq * 2);
  if (ltnCommit(mesh) != LTN_ERROR_NONE || ltnSceneAttachMesh(scene, mesh) < 0) return fail("mesh");
  ltnRelease(mesh);

  camera = ltnNewCamera(device, "perspective");
  ltnSetFloatArray(camera, "transform", cam, 16);
  ltnSetFloat(camera, "fov", 0.686f);
  ltnSetString(camera, "sensor_fit", "vertical");
  if (ltnCommit(camera) != LTN_ERROR_NONE || ltnSceneSetCamera(scene, camera) != LTN_ERROR_NONE) return fail("camera");
  ltnRelease(camera);
  if (ltnCommit(scene) != LTN_ERROR_NONE) return fail("ltnCommit(scene)");

  renderer = ltnNewRenderer(device);
  ltnSetInt(renderer, "width", 320);
  ltnSetInt(renderer, "height", 240);
  ltnSetInt(renderer, "spp", spp);
  if (ltnCommit(renderer) != LTN_ERROR_NONE) return fail("ltnCommit(renderer)");
  if (ltnRender(renderer, scene) != LTN_ERROR_NONE) return fail("ltnRender");
  if (ltnWriteImage(renderer, out) != LTN_ERROR_NONE) return fail("ltnWriteImage");
  ltnGetStatisticInt(renderer, "spp_done", &spp_done);
  ltnGetStatisticInt(renderer, "rays", &rays);
  ltnGetStatisticFloat(renderer, "render_seconds", &seconds);
  printf("wrote %s: %d spp, %.2f s, %.1f Mrays/s\n", out, (int)spp_done, seconds, seconds > 0 ? (double)rays / seconds * 1e-6 : 0.0);
  ltnRelease(renderer);
  ltnRelease(scene);
  ltnRelease(device);
  return 0;
}
