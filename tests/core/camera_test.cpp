// Camera rays follow Blender's conventions (as Cycles' viewplane): the fitted
// side spans the field of view, AUTO fits the larger side, and shift moves the
// view window by shift x the fitted side's length.
#include <gtest/gtest.h>

#include <cmath>

#include "scene/camera.h"

using namespace lantern;

namespace {
// The direction through image position (x, y), as the tangent of its angle in x and y.
Vec2 tangents(const Camera& c, float x, float y) {
  Vec3 o, d;
  c.generate(x, y, o, d);
  return {d.x / -d.z, d.y / -d.z};
}
CameraDesc desc(float fov, SensorFit fit, float sx = 0, float sy = 0) {
  CameraDesc d;  // identity transform: looking down -Z, +Y up
  d.fov = fov;
  d.fit = fit;
  d.shift_x = sx;
  d.shift_y = sy;
  return d;
}
}  // namespace

TEST(Camera, AutoFitSpansTheLargerSide) {
  const float fov = float(M_PI / 2);  // 90 degrees: the fitted side's edge is at tangent 1
  Camera wide(desc(fov, SensorFit::Auto), 200, 100);
  EXPECT_NEAR(tangents(wide, 200, 50).x, 1.0f, 1e-5);   // right edge
  EXPECT_NEAR(tangents(wide, 100, 0).y, 0.5f, 1e-5);    // top edge: half, by the aspect
  Camera tall(desc(fov, SensorFit::Auto), 100, 200);
  EXPECT_NEAR(tangents(tall, 50, 0).y, 1.0f, 1e-5);
  EXPECT_NEAR(tangents(tall, 100, 100).x, 0.5f, 1e-5);
}

TEST(Camera, ExplicitFitAndGLTFVerticalFov) {
  Camera v(desc(float(M_PI / 2), SensorFit::Vertical), 200, 100);
  EXPECT_NEAR(tangents(v, 100, 0).y, 1.0f, 1e-5);
  EXPECT_NEAR(tangents(v, 200, 50).x, 2.0f, 1e-5);
  Camera h(desc(float(M_PI / 2), SensorFit::Horizontal), 100, 200);
  EXPECT_NEAR(tangents(h, 100, 100).x, 1.0f, 1e-5);
}

TEST(Camera, ShiftMovesTheViewByTheFittedSide) {
  // 200 x 100, horizontal fit of 90 degrees: the fitted side spans tangents -1..1
  // (length 2), so shift_x 0.25 moves the centre to tangent 0.5, shift_y 0.1 to 0.2.
  Camera c(desc(float(M_PI / 2), SensorFit::Auto, 0.25f, 0.1f), 200, 100);
  Vec2 t = tangents(c, 100, 50);
  EXPECT_NEAR(t.x, 0.5f, 1e-5);
  EXPECT_NEAR(t.y, 0.2f, 1e-5);
}

TEST(Camera, PixelRowsRunTopToBottom) {
  Camera c(desc(1.0f, SensorFit::Auto), 64, 48);
  EXPECT_GT(tangents(c, 32, 0).y, 0);   // row 0 looks up
  EXPECT_LT(tangents(c, 32, 48).y, 0);
  EXPECT_LT(tangents(c, 0, 24).x, 0);   // column 0 looks left
}
