// The render border (Blender's render region, render.use_border): the part of
// the frame that is traced, in pixels. Blender gives it as fractions of the
// frame with y measured from the frame's bottom; Lantern's pixels run from
// the top, so the rows are turned over here, once.
#pragma once

namespace lantern {

struct RenderSettings;

// Pixels [x0, x1) x [y0, y1) of the frame, y0 the top row.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
  double area() const { return double(width()) * double(height()); }
  bool contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

// The whole frame without use_border; with it, the border's pixels as Blender
// counts them (RE_InitState: min * size and max * size, truncated, so a
// pixel is inside when its lower-left corner is). Throws Error naming the
// parameters when a minimum is not below its maximum or the border holds no
// whole pixel.
PixelRect border_pixels(const RenderSettings& s);

}  // namespace lantern
