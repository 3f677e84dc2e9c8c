#pragma once
// The viewer's speed colour map, shared by the 2-D (SVG) and 3-D views of `ompl_kino_ro view`:
// fully saturated hues from blue (at rest) through cyan, green and yellow to red (the fastest
// speed of the drawn trajectory), so the trajectory stands out against the grey obstacles.

#include <cstdint>
#include <string>

namespace ompl_kino_ro::cli {

struct Rgb {
  std::uint8_t r, g, b;
};

/// Colour of `speed_mps` on a scale whose top (red) is `max_speed_mps`; clamped to [0, max].
Rgb speedColor(double speed_mps, double max_speed_mps);

/// "rgb(r,g,b)".
std::string cssColor(Rgb c);

/// A CSS linear-gradient (left to right: slow to fast) matching speedColor, for colour bars.
std::string speedGradientCss();

}  // namespace ompl_kino_ro::cli
