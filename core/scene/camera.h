// Camera rays with Blender's conventions (Cycles' viewplane): the fitted side
// of the image spans the field of view; lens shift moves the view window by
// shift x the fitted side's length. glTF's yfov is a vertical fit.
#pragma once
#include "math/vec.h"
#include "scene/scene_desc.h"

namespace lantern {

class Camera {
 public:
  Camera() = default;
  Camera(const CameraDesc& desc, int width, int height);

  // Primary ray through image position (x, y) in pixels, (0,0) the top-left corner.
  void generate(float x, float y, Vec3& origin, Vec3& dir) const;
  // How a point p (normal n) seen by this camera moves on its tangent plane
  // when the pixel moves by one in x and in y: the rays through the
  // neighbouring pixels met with the plane (Igehy's ray differentials for a
  // camera hit). pbrt-v4 uses the same for every hit of a path, seen as if
  // directly from the camera; so do the integrators (texture footprints).
  // Zero where the plane is edge-on to the neighbouring rays.
  void pixel_footprint(Vec3 p, Vec3 n, Vec3& dpdx, Vec3& dpdy) const;

 private:
  bool ortho_ = false;
  Vec3 origin_, right_, up_, forward_;  // right_/up_ scaled to the half extents
  Vec3 shift_;                          // lens shift, in the view plane
  float width_ = 1, height_ = 1, offset_x_ = 0, offset_y_ = 0, near_ = 0;
};

}  // namespace lantern
