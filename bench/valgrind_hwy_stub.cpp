// Preloaded only under valgrind (bench/valgrind.sh). libhwy, which
// OpenImageIO pulls in, measures its timer with RDTSCP in a static
// initializer, an instruction valgrind 3.19 cannot run (SIGILL before main).
// This definition interposes on that one function; nothing else changes.
#include <cstdint>

namespace hwy {
namespace platform {
uint64_t TimerResolution() { return 1; }
}  // namespace platform
}  // namespace hwy
