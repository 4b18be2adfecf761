// tinygltf's implementation compiled with Lantern's own flags. Only the fuzz
// build (LANTERN_FUZZ) uses it, so that libFuzzer's coverage and the
// sanitizers see inside the JSON and .glb parser; every other build links
// Debian's prebuilt libtinygltf. stb_image comes from Debian's libstb.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
