#pragma once
// The 2-D tab of the viewer page: the scene's top (x-y) and side (y-z) views as inline SVG, with
// the trajectory coloured by speed and the start and goal.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "ompl_kino_ro/scenes/scene.h"
#include "view_inputs.h"

namespace ompl_kino_ro::cli {

/// At most this many obstacles are drawn per view (the largest in that view), so a big map keeps
/// the page small; svgView says how many it left out.
constexpr std::size_t kMaxSvgObstacles = 4000;

/// One <svg> element. Top view: obstacles entirely above or below the bounds' heights (a floor or
/// ceiling slab) are left out, as they would cover the whole map; the others are shaded by height.
/// The side view draws obstacles faint. `vmax` is the top of the speed colour scale (m/s).
std::string svgView(const scenes::Scene& scene, const std::vector<TrajectorySample>& trajectory,
                    const Eigen::Vector3d* start, const Eigen::Vector3d* goal, bool top, double vmax);

}  // namespace ompl_kino_ro::cli
