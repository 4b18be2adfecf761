// A coarse grid that answers "is any point of a set within radius r of x?"
// with no false "no": a cell is marked when a point lies in it or in a cell
// close enough that one of its points could be within r of some position in
// this cell. A "yes" may be wrong (the caller then searches); a "no" is
// exact, so a query far from every importon (a photon in a room the camera
// never sees) returns its zero density without a k-nearest search, which
// costs most there: the whole region within r must be searched to find
// nothing.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "math/vec.h"

namespace lantern {

class NearGrid {
 public:
  NearGrid() = default;
  // points: anything with Vec3 position(); r > 0.
  template <typename T>
  NearGrid(const std::vector<T>& points, float r) {
    if (points.empty() || !(r > 0) || !std::isfinite(r)) return;
    Vec3 lo(1e30f), hi(-1e30f);
    for (const T& p : points) {
      lo = vmin(lo, p.position());
      hi = vmax(hi, p.position());
    }
    lo = lo - Vec3(r);
    hi = hi + Vec3(r);
    // Cells of r / 2, at most kMaxCells a side (then larger).
    constexpr int kMaxCells = 64;
    Vec3 ext = hi - lo;
    cell_ = std::max(0.5f * r, max_component(ext) / float(kMaxCells));
    for (int a = 0; a < 3; ++a) dims_[a] = std::max(1, std::min(kMaxCells, int(std::ceil(ext[a] / cell_))));
    lo_ = lo;
    std::vector<uint8_t> occupied(size_t(dims_[0]) * dims_[1] * dims_[2], 0);
    for (const T& p : points) occupied[index(cell_of(p.position()))] = 1;
    // Two positions within r lie at most ceil(r / cell) cells apart on each
    // axis; one more covers rounding in cell_of.
    const int reach = int(std::ceil(r / cell_)) + 1;
    marked_ = dilate(std::move(occupied), reach);
  }

  size_t bytes() const { return marked_.capacity(); }

  // False only if no point lies within r of x.
  bool maybe_near(Vec3 x) const {
    if (marked_.empty()) return false;
    for (int a = 0; a < 3; ++a) {
      float c = (x[a] - lo_[a]) / cell_;
      if (!(c >= 0 && c < float(dims_[a]))) return false;  // outside the points' bounds grown by r (or NaN)
    }
    return marked_[index(cell_of(x))] != 0;
  }

 private:
  struct Cell {
    int i[3];
  };
  Cell cell_of(Vec3 x) const {
    Cell c;
    for (int a = 0; a < 3; ++a) c.i[a] = std::min(dims_[a] - 1, std::max(0, int((x[a] - lo_[a]) / cell_)));
    return c;
  }
  size_t index(const Cell& c) const { return (size_t(c.i[2]) * dims_[1] + c.i[1]) * dims_[0] + c.i[0]; }

  // Marks every cell within `reach` cells (per axis) of an occupied one: a
  // running maximum along each axis in turn.
  std::vector<uint8_t> dilate(std::vector<uint8_t> g, int reach) const {
    std::vector<uint8_t> out(g.size());
    const size_t stride[3] = {1, size_t(dims_[0]), size_t(dims_[0]) * dims_[1]};
    for (int a = 0; a < 3; ++a) {
      for (size_t i = 0; i < g.size(); ++i) {
        const int pos = int(i / stride[a] % size_t(dims_[a]));
        uint8_t m = 0;
        for (int d = std::max(0, pos - reach); d <= std::min(dims_[a] - 1, pos + reach) && !m; ++d)
          m = g[i + (ptrdiff_t(d) - pos) * ptrdiff_t(stride[a])];
        out[i] = m;
      }
      std::swap(g, out);
    }
    return g;
  }

  Vec3 lo_{0.0f};
  float cell_ = 1;
  int dims_[3] = {0, 0, 0};
  std::vector<uint8_t> marked_;
};

}  // namespace lantern
