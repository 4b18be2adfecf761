#include "scene/camera.h"

namespace lantern {

Camera::Camera(const CameraDesc& d, int width, int height) : ortho_(d.orthographic), near_(d.near_clip) {
  width_ = float(width);
  height_ = float(height);
  float aspect = width_ / height_;
  bool horizontal = d.fit == SensorFit::Horizontal || (d.fit == SensorFit::Auto && width >= height);
  float half = ortho_ ? 0.5f * d.ortho_size : std::tan(0.5f * d.fov);
  float half_w = horizontal ? half : half * aspect;
  float half_h = horizontal ? half / aspect : half;
  float fitted = 2 * (horizontal ? half_w : half_h);
  offset_x_ = d.shift_x * fitted;
  offset_y_ = d.shift_y * fitted;
  origin_ = d.to_world.point({0, 0, 0});
  Vec3 rx = normalize(d.to_world.vector({1, 0, 0}));
  Vec3 ry = normalize(d.to_world.vector({0, 1, 0}));
  forward_ = normalize(d.to_world.vector({0, 0, -1}));
  right_ = rx * half_w;
  up_ = ry * half_h;
  shift_ = rx * offset_x_ + ry * offset_y_;
}

void Camera::generate(float x, float y, Vec3& origin, Vec3& dir) const {
  float sx = 2 * x / width_ - 1, sy = 1 - 2 * y / height_;
  Vec3 plane = right_ * sx + up_ * sy + shift_;
  if (ortho_) {
    origin = origin_ + plane + forward_ * near_;
    dir = forward_;
  } else {
    dir = normalize(forward_ + plane);
    origin = origin_ + dir * (near_ / std::max(1e-6f, dot(dir, forward_)));
  }
}

void Camera::pixel_footprint(Vec3 p, Vec3 n, Vec3& dpdx, Vec3& dpdy) const {
  Vec3 step[2] = {right_ * (2 / width_), up_ * (-2 / height_)};  // one pixel on the view plane at distance 1
  Vec3* out[2] = {&dpdx, &dpdy};
  for (int k = 0; k < 2; ++k) {
    *out[k] = Vec3(0.0f);
    if (ortho_) {  // parallel rays, origins a pixel apart
      float cos_n = dot(forward_, n);
      if (std::abs(cos_n) > 1e-4f) *out[k] = step[k] - forward_ * (dot(step[k], n) / cos_n);
      continue;
    }
    Vec3 to_p = p - origin_;
    float depth = dot(to_p, forward_);
    if (!(depth > 0)) continue;
    Vec3 d = to_p / depth + step[k];  // the neighbouring pixel's ray, forward component 1
    float cos_n = dot(d, n);
    if (std::abs(cos_n) < 1e-4f * length(d)) continue;
    *out[k] = origin_ + d * (dot(to_p, n) / cos_n) - p;
  }
  if (!is_finite(dpdx) || !is_finite(dpdy)) dpdx = dpdy = Vec3(0.0f);
}

}  // namespace lantern
