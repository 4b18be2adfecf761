#include "light/light_bvh.h"

#include <algorithm>
#include <cmath>

#include "light/emission.h"

namespace lantern {

namespace {

struct Cone {
  Vec3 axis;
  float cos_theta;  // -1: every direction
};

// The smallest cone holding both (pbrt-v4's DirectionCone::Union, re-derived).
Cone cone_union(Cone a, Cone b) {
  if (a.cos_theta <= -1 || b.cos_theta <= -1) return {a.axis, -1};
  float ta = std::acos(std::min(1.0f, a.cos_theta)), tb = std::acos(std::min(1.0f, b.cos_theta));
  float td = std::acos(std::max(-1.0f, std::min(1.0f, dot(a.axis, b.axis))));
  if (std::min(td + tb, kPi) <= ta) return a;
  if (std::min(td + ta, kPi) <= tb) return b;
  float to = 0.5f * (ta + td + tb);
  if (to >= kPi) return {a.axis, -1};
  Vec3 k = cross(a.axis, b.axis);
  if (dot(k, k) < 1e-12f) return {a.axis, -1};
  k = normalize(k);
  float tr = to - ta;  // rotate a's axis towards b's by tr
  Vec3 axis = normalize(a.axis * std::cos(tr) + cross(k, a.axis) * std::sin(tr));
  return {axis, std::cos(to)};
}

// cos(max(0, theta_a - theta_b)) from the cosines of both angles.
float cos_minus_clamped(float cos_a, float cos_b) {
  if (cos_a >= cos_b) return 1;
  float sin_a = std::sqrt(std::max(0.0f, 1 - cos_a * cos_a)), sin_b = std::sqrt(std::max(0.0f, 1 - cos_b * cos_b));
  return cos_a * cos_b + sin_a * sin_b;
}

}  // namespace

LightBvh::LightBvh(const std::vector<Light>& lights) {
  trail_.assign(lights.size(), 0);
  depth_.assign(lights.size(), 255);
  std::vector<uint32_t> ids;
  for (uint32_t i = 0; i < lights.size(); ++i) {
    if (lights[i].kind == LightKind::Sun) {
      if (lights[i].power > 0) infinite_.push_back(i);
    } else if (lights[i].power > 0) {
      ids.push_back(i);
    }
  }
  if (ids.empty()) return;
  nodes_.reserve(2 * ids.size());
  nodes_.emplace_back();
  struct Item {
    size_t lo, hi;
    uint32_t slot;
    uint64_t bits;
    int depth;
  };
  // Iterative top-down build: median split on the longest axis of the
  // lights' centres; children take two adjacent slots.
  std::vector<Item> stack{{0, ids.size(), 0, 0, 0}};
  std::vector<Item> order;  // nodes in creation order, for the bottom-up pass
  while (!stack.empty()) {
    Item it = stack.back();
    stack.pop_back();
    order.push_back(it);
    Node& node = nodes_[it.slot];
    if (it.hi - it.lo == 1 || it.depth >= 63) {
      // depth 63 cannot happen with median splits below 2^63 lights; keep the rest in one leaf anyway
      uint32_t li = ids[it.lo];
      node.leaf = true;
      node.child_or_light = li;
      trail_[li] = it.bits;
      depth_[li] = uint8_t(it.depth);
      continue;
    }
    Vec3 cmin(1e30f), cmax(-1e30f);
    for (size_t k = it.lo; k < it.hi; ++k) {
      const Light& l = lights[ids[k]];
      Vec3 c = (l.bounds_min + l.bounds_max) * 0.5f;
      cmin = vmin(cmin, c);
      cmax = vmax(cmax, c);
    }
    Vec3 e = cmax - cmin;
    int a = e.x >= e.y && e.x >= e.z ? 0 : (e.y >= e.z ? 1 : 2);
    size_t mid = (it.lo + it.hi) / 2;
    std::nth_element(ids.begin() + it.lo, ids.begin() + mid, ids.begin() + it.hi, [&](uint32_t x, uint32_t y) {
      const Light &lx = lights[x], &ly = lights[y];
      float cx = lx.bounds_min[a] + lx.bounds_max[a], cy = ly.bounds_min[a] + ly.bounds_max[a];
      return cx < cy || (cx == cy && x < y);
    });
    uint32_t first = uint32_t(nodes_.size());
    nodes_[it.slot].leaf = false;
    nodes_[it.slot].child_or_light = first;
    nodes_.emplace_back();
    nodes_.emplace_back();
    stack.push_back({mid, it.hi, first + 1, it.bits | (uint64_t(1) << it.depth), it.depth + 1});
    stack.push_back({it.lo, mid, first, it.bits, it.depth + 1});
  }
  // Bottom-up: a parent's bounds, cone and power from its children.
  for (size_t k = order.size(); k-- > 0;) {
    Node& node = nodes_[order[k].slot];
    if (node.leaf) {
      const Light& l = lights[node.child_or_light];
      node.bmin = l.bounds_min;
      node.bmax = l.bounds_max;
      node.axis = l.cone_axis;
      node.cos_theta_o = l.cos_theta_o;
      node.power = l.power;
      node.two_sided = l.two_sided;
      continue;
    }
    const Node &c0 = nodes_[node.child_or_light], &c1 = nodes_[node.child_or_light + 1];
    node.bmin = vmin(c0.bmin, c1.bmin);
    node.bmax = vmax(c0.bmax, c1.bmax);
    Cone c = cone_union({c0.axis, c0.cos_theta_o}, {c1.axis, c1.cos_theta_o});
    node.axis = c.axis;
    node.cos_theta_o = c.cos_theta;
    node.power = c0.power + c1.power;
    node.two_sided = c0.two_sided || c1.two_sided;
  }
}

float LightBvh::importance(const Node& node, Vec3 p, Vec3 /*n*/) const {
  Vec3 centre = (node.bmin + node.bmax) * 0.5f;
  Vec3 half = (node.bmax - node.bmin) * 0.5f;
  float r2 = dot(half, half);  // bounding sphere radius^2
  Vec3 d = p - centre;
  float dist2 = dot(d, d);
  float d2 = std::max(std::max(dist2, r2), 1e-8f);
  if (node.cos_theta_o <= -1 || dist2 <= r2) return node.power / d2;  // every direction, or p inside the bounds
  Vec3 w = d / std::sqrt(dist2);
  float cos_w = dot(node.axis, w);
  if (node.two_sided) cos_w = std::abs(cos_w);
  // theta_b: the half angle the bounding sphere subtends at p.
  float cos_b = std::sqrt(std::max(0.0f, 1 - r2 / dist2));
  float cos_x = cos_minus_clamped(cos_w, node.cos_theta_o);  // angle outside the emission cone
  float cos_p = cos_minus_clamped(cos_x, cos_b);             // less what the bounds' extent allows
  if (cos_p <= 0) return 0;  // theta_e = 90 degrees: nothing leaves further out
  return node.power * cos_p / d2;
}

float LightBvh::infinite_probability() const {
  if (infinite_.empty()) return 0;
  return float(infinite_.size()) / float(infinite_.size() + (nodes_.empty() ? 0 : 1));
}

bool LightBvh::sample(Vec3 p, Vec3 n, float u, uint32_t& light, float& pmf) const {
  float p_inf = infinite_probability();
  if (u < p_inf) {
    size_t k = std::min(infinite_.size() - 1, size_t(u / p_inf * float(infinite_.size())));
    light = infinite_[k];
    pmf = p_inf / float(infinite_.size());
    return true;
  }
  if (nodes_.empty()) return false;
  u = std::min((u - p_inf) / (1 - p_inf), 0x1.fffffep-1f);
  if (!(importance(nodes_[0], p, n) > 0)) return false;
  pmf = 1 - p_inf;
  const Node* node = &nodes_[0];
  while (!node->leaf) {
    const Node &c0 = nodes_[node->child_or_light], &c1 = nodes_[node->child_or_light + 1];
    float i0 = importance(c0, p, n), i1 = importance(c1, p, n);
    if (!(i0 + i1 > 0)) return false;
    float p0 = i0 / (i0 + i1);
    if (u < p0) {
      u = std::min(u / p0, 0x1.fffffep-1f);
      pmf *= p0;
      node = &c0;
    } else {
      u = std::min((u - p0) / (1 - p0), 0x1.fffffep-1f);
      pmf *= 1 - p0;
      node = &c1;
    }
  }
  light = node->child_or_light;
  return pmf > 0;
}

float LightBvh::pmf(Vec3 p, Vec3 n, uint32_t light) const {
  if (light >= depth_.size()) return 0;
  if (depth_[light] == 255) {
    for (uint32_t s : infinite_)
      if (s == light) return infinite_probability() / float(infinite_.size());
    return 0;
  }
  if (!(importance(nodes_[0], p, n) > 0)) return 0;
  float pmf = 1 - infinite_probability();
  const Node* node = &nodes_[0];
  for (int d = 0; !node->leaf; ++d) {
    const Node &c0 = nodes_[node->child_or_light], &c1 = nodes_[node->child_or_light + 1];
    float i0 = importance(c0, p, n), i1 = importance(c1, p, n);
    if (!(i0 + i1 > 0)) return 0;
    float p0 = i0 / (i0 + i1);
    bool right = (trail_[light] >> d) & 1;
    pmf *= right ? 1 - p0 : p0;
    node = right ? &c1 : &c0;
  }
  return pmf;
}

size_t LightBvh::bytes() const {
  return nodes_.capacity() * sizeof(Node) + trail_.capacity() * sizeof(uint64_t) + depth_.capacity() +
         infinite_.capacity() * sizeof(uint32_t);
}

}  // namespace lantern
