// The parallel loop of every step of the photon pass (importons, photon
// trajectories, cache sites, light-id sets): items [0, n) in fixed chunks,
// each chunk filling a part of its own, merged in chunk order. The result is
// then the same at any thread count, each part is allocated by the thread
// that fills it (one zeroed array of all items up front cost 40-60 ms of
// page faults, time a cancel would wait for), and the loop stops early when
// `cancel` is set.
#pragma once
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <vector>

namespace lantern {

// Calls body(begin, end, part) for every chunk [begin, end) of [0, n), in
// parallel, with parts[c] for chunk c (parts is resized to the chunk count).
// The body polls `cancel` as often as its items need. False when cancelled.
template <class Part, class Body>
bool for_each_chunk(uint64_t n, uint64_t chunk, const std::atomic<bool>& cancel, std::vector<Part>& parts, Body&& body) {
  parts.clear();
  parts.resize(size_t((n + chunk - 1) / chunk));
  tbb::parallel_for(uint64_t(0), uint64_t(parts.size()), [&](uint64_t c) {
    if (cancel.load(std::memory_order_relaxed)) return;
    body(c * chunk, std::min(n, (c + 1) * chunk), parts[size_t(c)]);
  });
  return !cancel.load();
}

// Appends each part's vector `member` to `out` in chunk order, freeing it
// as it goes; polled per part (copying 400k importons into fresh pages took
// 42 ms here, most of the 50 ms ltnCancel may take). False when cancelled.
template <class Part, class T>
bool concat_parts(std::vector<Part>& parts, std::vector<T> Part::*member, std::vector<T>& out,
                  const std::atomic<bool>& cancel) {
  size_t total = out.size();
  for (const Part& p : parts) total += (p.*member).size();
  out.reserve(total);
  for (Part& p : parts) {
    if (cancel.load(std::memory_order_relaxed)) return false;
    out.insert(out.end(), (p.*member).begin(), (p.*member).end());
    std::vector<T>().swap(p.*member);
  }
  return true;
}

}  // namespace lantern
