// A balanced kd-tree over points, stored as the points themselves reordered:
// the node of range [lo, hi) is the median element at (lo + hi) / 2, split on
// the axis recorded for it. No pointers, no per-query allocation (the k
// nearest go into a caller-provided heap). A k-nearest query scans ranges of
// kLeafSize items or fewer instead of descending them. Used for importons
// and photons.
#pragma once
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "math/vec.h"

namespace lantern {

struct Neighbour {
  float dist2;
  uint32_t index;
  bool operator<(const Neighbour& o) const { return dist2 < o.dist2; }  // max-heap on distance
};

// Puts n in place of the farthest of a full max-heap of k and restores the
// heap: one sift down, where pop_heap + push_heap would sift twice (the
// heap was a fifth of a 32-nearest query).
inline void replace_farthest(Neighbour* heap, int k, Neighbour n) {
  int i = 0;
  for (;;) {
    int child = 2 * i + 1;
    if (child >= k) break;
    if (child + 1 < k && heap[child + 1].dist2 > heap[child].dist2) ++child;
    if (heap[child].dist2 <= n.dist2) break;
    heap[i] = heap[child];
    i = child;
  }
  heap[i] = n;
}

template <typename T>  // T has Vec3 position() const
class KdTree {
 public:
  static constexpr uint32_t kLeafSize = 16;  // ranges this small are scanned, not descended
  KdTree() = default;
  // `cancel` set stops the build (checked at large nodes): the tree is then
  // not to be queried, as happens only when a render is being cancelled.
  explicit KdTree(std::vector<T> items, const std::atomic<bool>* cancel = nullptr)
      : items_(std::move(items)), axis_(items_.size(), 0) {
    build(0, items_.size(), 0, cancel);
  }

  const std::vector<T>& items() const { return items_; }
  size_t size() const { return items_.size(); }
  size_t bytes() const { return items_.capacity() * sizeof(T) + axis_.capacity(); }

  // The k nearest items within sqrt(max_dist2) of p, into heap[0..k) (a
  // max-heap on dist2, not sorted). Returns how many were found.
  int nearest(Vec3 p, int k, float max_dist2, Neighbour* heap) const {
    int found = 0;
    // A query far from every item (a photon in a room the camera never
    // sees) ends here.
    Vec3 box_off = box_offset(p);
    float box_d2 = dot(box_off, box_off);
    if (box_d2 >= max_dist2) return 0;
    float bound = max_dist2;
    // Each cell carries p's offset from it per axis and the squared distance
    // they make (Arya and Mount's incremental distance): a far cell is
    // pruned by its whole distance, not only by the last split plane's,
    // which matters for queries whose nearest items are far (the importons
    // a photon in the next room looks for).
    struct Entry {
      uint32_t lo, hi;
      float d2;
      Vec3 off;
    } stack[64];
    int sp = 0;
    stack[sp++] = {0, uint32_t(items_.size()), box_d2, box_off};
    auto offer = [&](uint32_t i) {
      Vec3 d = items_[i].position() - p;
      float d2 = dot(d, d);
      if (d2 >= bound) return;
      if (found < k) {
        heap[found++] = {d2, i};
        std::push_heap(heap, heap + found);
        if (found == k) bound = heap[0].dist2;
      } else {
        replace_farthest(heap, k, {d2, i});
        bound = heap[0].dist2;
      }
    };
    while (sp) {
      Entry e = stack[--sp];
      if (e.d2 >= bound || e.lo >= e.hi) continue;
      // A small subtree's items lie side by side: testing them all in order
      // costs less than descending to each (a stack entry and a hard-to-
      // predict branch per item). Its whole range is tested, so the result
      // is what the descent finds.
      if (e.hi - e.lo <= kLeafSize) {
        for (uint32_t i = e.lo; i < e.hi; ++i) offer(i);
        continue;
      }
      uint32_t mid = (e.lo + e.hi) / 2;
      Vec3 q = items_[mid].position();
      offer(mid);
      int a = axis_[mid];
      float delta = p[a] - q[a];
      Entry near_side = delta < 0 ? Entry{e.lo, mid, e.d2, e.off} : Entry{mid + 1, e.hi, e.d2, e.off};
      Entry far_side = delta < 0 ? Entry{mid + 1, e.hi, 0, e.off} : Entry{e.lo, mid, 0, e.off};
      far_side.d2 = e.d2 - e.off[a] * e.off[a] + delta * delta;
      far_side.off[a] = delta;
      if (far_side.d2 < bound && sp < 63) stack[sp++] = far_side;
      stack[sp++] = near_side;
    }
    return found;
  }

  // The nearest item within sqrt(max_dist2) of p that accept(index, dist2)
  // takes, among its kMaxTried nearest; -1 if none. A lookup into
  // precomputed sites (radiance cache, importance) wants the nearest site
  // facing the same way: the nearest usually does, and a one-nearest search
  // is cheaper (its bound shrinks at the first item found), so the wider
  // search runs only when it does not.
  template <typename Accept>
  int nearest_accepted(Vec3 p, float max_dist2, Accept&& accept) const {
    constexpr int kMaxTried = 4;
    Neighbour heap[kMaxTried];
    if (nearest(p, 1, max_dist2, heap) == 0) return -1;
    if (accept(heap[0].index, heap[0].dist2)) return int(heap[0].index);
    int found = nearest(p, kMaxTried, max_dist2, heap), pick = -1;
    float best = 1e30f;
    for (int i = 0; i < found; ++i)
      if (heap[i].dist2 < best && accept(heap[i].index, heap[i].dist2)) {
        best = heap[i].dist2;
        pick = int(heap[i].index);
      }
    return pick;
  }

  // Calls f(index, dist2) for every item within sqrt(r2) of p, in a fixed
  // order; an f that returns bool ends the search by returning false.
  template <typename F>
  void within(Vec3 p, float r2, F&& f) const {
    if (box_distance2(p) > r2) return;
    struct Entry {
      uint32_t lo, hi;
    } stack[64];
    int sp = 0;
    stack[sp++] = {0, uint32_t(items_.size())};
    while (sp) {
      Entry e = stack[--sp];
      if (e.lo >= e.hi) continue;
      uint32_t mid = (e.lo + e.hi) / 2;
      Vec3 q = items_[mid].position();
      Vec3 d = q - p;
      float d2 = dot(d, d);
      if (d2 <= r2) {
        if constexpr (std::is_same_v<decltype(f(mid, d2)), bool>) {
          if (!f(mid, d2)) return;
        } else {
          f(mid, d2);
        }
      }
      int a = axis_[mid];
      float delta = p[a] - q[a];
      if (delta < 0 || delta * delta <= r2) stack[sp++] = {e.lo, mid};
      if (delta >= 0 || delta * delta <= r2) stack[sp++] = {mid + 1, e.hi};
    }
  }

 private:
  void build(size_t lo, size_t hi, int depth, const std::atomic<bool>* cancel) {
    if (hi - lo <= 1 || (cancel && hi - lo > 4096 && cancel->load(std::memory_order_relaxed))) return;
    Vec3 bmin(1e30f), bmax(-1e30f);
    for (size_t i = lo; i < hi; ++i) {
      Vec3 q = items_[i].position();
      bmin = vmin(bmin, q);
      bmax = vmax(bmax, q);
    }
    if (depth == 0) {
      bounds_min_ = bmin;
      bounds_max_ = bmax;
    }
    Vec3 ext = bmax - bmin;
    int a = ext.x >= ext.y && ext.x >= ext.z ? 0 : (ext.y >= ext.z ? 1 : 2);
    size_t mid = (lo + hi) / 2;
    std::nth_element(items_.begin() + lo, items_.begin() + mid, items_.begin() + hi,
                     [a](const T& x, const T& y) { return x.position()[a] < y.position()[a]; });
    axis_[mid] = uint8_t(a);
    // The two halves are independent; nth_element is deterministic, so the
    // tree is the same at any thread count.
    if (hi - lo > 20000 && depth < 12)
      tbb::parallel_invoke([&] { build(lo, mid, depth + 1, cancel); }, [&] { build(mid + 1, hi, depth + 1, cancel); });
    else {
      build(lo, mid, depth + 1, cancel);
      build(mid + 1, hi, depth + 1, cancel);
    }
  }

  // Squared distance from p to the items' bounding box (0 inside).
  // p's offset from the bounding box per axis (0 inside it along that axis).
  Vec3 box_offset(Vec3 p) const {
    if (items_.empty()) return Vec3(1e19f);
    return vmax(vmax(bounds_min_ - p, p - bounds_max_), Vec3(0.0f));
  }
  float box_distance2(Vec3 p) const {
    Vec3 d = box_offset(p);
    return dot(d, d);
  }

  std::vector<T> items_;
  std::vector<uint8_t> axis_;
  Vec3 bounds_min_{-1e30f}, bounds_max_{1e30f};  // until built: everything is inside
};

}  // namespace lantern
