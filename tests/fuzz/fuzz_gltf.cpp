// libFuzzer target: the glTF loader (JSON or .glb, with embedded and data-URI
// buffers) and the scene validation that follows it (issue 6). Any input must
// end in a loaded scene or a lantern::Error; a crash, a sanitizer report, a
// leak or another exception type is a bug. Regression inputs for every crash
// found live in corpus/gltf/ and are replayed by every ./test.sh.
#include <embree3/rtcore.h>

#include <cstddef>
#include <cstdint>

#include "io/gltf_loader.h"
#include "scene/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static RTCDevice device = rtcNewDevice("threads=1");
  lantern::SceneDesc desc;
  lantern::Warnings quiet;
  try {
    // A base directory that does not exist: external URIs fail cleanly
    // instead of reading whatever the fuzzer names.
    lantern::load_gltf_memory(data, size, "/nonexistent-lantern-fuzz", {}, quiet, desc);
    lantern::Scene scene(device, desc, quiet);
  } catch (const lantern::Error&) {
    // A clear refusal is a correct answer.
  }
  return 0;
}
