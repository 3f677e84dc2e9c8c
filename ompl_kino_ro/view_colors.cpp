#include "view_colors.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ompl_kino_ro::cli {
namespace {

constexpr double kSlowHueDeg = 240.0;  // blue
constexpr double kValue = 0.9;         // HSV value: a little below white so yellow stays readable
constexpr int kGradientStops = 9;

/// HSV (hue in degrees, saturation 1, value kValue) to 8-bit RGB.
Rgb hue(double h_deg) {
  const double h = std::fmod(std::max(h_deg, 0.0), 360.0) / 60.0;
  const double x = kValue * (1.0 - std::fabs(std::fmod(h, 2.0) - 1.0));
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(h)) {
    case 0:
      r = kValue, g = x;
      break;
    case 1:
      r = x, g = kValue;
      break;
    case 2:
      g = kValue, b = x;
      break;
    case 3:
      g = x, b = kValue;
      break;
    case 4:
      r = x, b = kValue;
      break;
    default:
      r = kValue, b = x;
      break;
  }
  auto byte = [](double v) { return static_cast<std::uint8_t>(std::lround(255.0 * v)); };
  return {byte(r), byte(g), byte(b)};
}

}  // namespace

Rgb speedColor(double speed_mps, double max_speed_mps) {
  const double f =
      max_speed_mps > 0.0 && std::isfinite(speed_mps) ? std::clamp(speed_mps / max_speed_mps, 0.0, 1.0) : 0.0;
  return hue(kSlowHueDeg * (1.0 - f));
}

std::string cssColor(Rgb c) {
  std::ostringstream o;
  o << "rgb(" << int(c.r) << "," << int(c.g) << "," << int(c.b) << ")";
  return o.str();
}

std::string speedGradientCss() {
  std::ostringstream o;
  o << "linear-gradient(to right";
  for (int k = 0; k < kGradientStops; ++k) o << "," << cssColor(speedColor(k, kGradientStops - 1));
  o << ")";
  return o.str();
}

}  // namespace ompl_kino_ro::cli
