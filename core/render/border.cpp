#include "render/border.h"

#include <string>

#include "integrator/settings.h"
#include "util/error.h"
#include "util/number_text.h"

namespace lantern {

namespace {

// Pixels [lo, hi) of `size` for the fractions [min, max], as Blender's
// RE_InitState: float to int, truncated.
void span(float min, float max, int size, const char* axis, int& lo, int& hi) {
  const std::string n_min = std::string("border_min_") + axis, n_max = std::string("border_max_") + axis;
  if (!(min < max))
    throw Error(ErrorCode::InvalidArgument, n_min + " = " + number_text(min) + " is not below " + n_max + " = " +
                                                number_text(max) + ": the render border would be empty");
  lo = int(min * float(size));
  hi = int(max * float(size));
  if (hi <= lo)
    throw Error(ErrorCode::InvalidArgument, n_min + " = " + number_text(min) + " and " + n_max + " = " + number_text(max) +
                                                " hold no whole pixel of " + std::to_string(size) +
                                                ": widen the render border");
}

}  // namespace

PixelRect border_pixels(const RenderSettings& s) {
  PixelRect r{0, 0, s.width, s.height};
  if (!s.use_border) return r;
  span(s.border_min_x, s.border_max_x, s.width, "x", r.x0, r.x1);
  int bottom = 0, top = 0;  // rows counted from the bottom, as Blender does
  span(s.border_min_y, s.border_max_y, s.height, "y", bottom, top);
  r.y0 = s.height - top;
  r.y1 = s.height - bottom;
  return r;
}

}  // namespace lantern
