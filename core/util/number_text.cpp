#include "util/number_text.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace lantern {

std::string number_text(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char text[64];
  if (v == std::floor(v) && std::fabs(v) < 1e15) {
    std::snprintf(text, sizeof text, "%.0f", v);
    return text;
  }
  // A value a float holds exactly came (most likely) from one: it reads back
  // as that float in at most 9 digits.
  const bool is_float = std::fabs(v) <= 3.4e38 && double(float(v)) == v;
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, v);
    const double back = std::strtod(text, nullptr);
    if (is_float ? float(back) == float(v) : back == v) break;
  }
  return text;
}

}  // namespace lantern
