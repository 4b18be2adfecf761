#include "util/memory.h"

#include <unistd.h>

#include <cstdio>

#include "util/error.h"

namespace lantern {

size_t physical_memory_bytes() { return size_t(sysconf(_SC_PHYS_PAGES)) * size_t(sysconf(_SC_PAGE_SIZE)); }

std::string human_bytes(double b) {
  char buf[32];
  if (b >= double(1ull << 30)) std::snprintf(buf, sizeof buf, "%.1f GiB", b / double(1ull << 30));
  else std::snprintf(buf, sizeof buf, "%.1f MiB", b / double(1 << 20));
  return buf;
}

void check_scene_allocation(double bytes, const std::string& what, const std::string& lower) {
  const double budget = 0.75 * double(physical_memory_bytes());
  if (bytes <= budget) return;
  throw Error(ErrorCode::OutOfMemory, what + " would need about " + human_bytes(bytes) +
                                          ", more than 3/4 of this machine's memory (" + human_bytes(budget) + "): lower " + lower);
}

}  // namespace lantern
