/* Each handle kind is a C type of its own (lantern.h): the right kind
 * compiles; with WRONG_KIND a material is passed where a mesh is wanted, and
 * the compiler must refuse it (C: -Werror=incompatible-pointer-types; C++:
 * no conversion). ctest `wrong_handle_kind_does_not_compile`. */
#include <lantern/lantern.h>

int attach_a_mesh(LTNDevice device, LTNScene scene) {
#ifdef WRONG_KIND
  LTNMaterial part = ltnNewMaterial(device, "diffuse");
#else
  LTNMesh part = ltnNewMesh(device);
#endif
  int index = ltnSceneAttachMesh(scene, part);
  ltnRelease(part); /* any kind is an LTNObject */
  return index;
}
