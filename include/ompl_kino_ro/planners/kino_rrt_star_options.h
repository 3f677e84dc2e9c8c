#pragma once
// The options of KinoRRTstar's components that a user can set (through the planner's parameters).

namespace ompl_kino_ro::planners {

/// The geometric guide path (A* on a coarse grid) that biases the sampler.
struct GuideOptions {
  double cell_size_m = 0.25;      ///< grid cell (m); 0.1-0.5 is sensible
  double heuristic_weight = 2.0;  ///< weighted A* (>= 1; 1 = optimal on the grid)
  double min_clearance_m =
      0.0;  ///< a cell is passable if its centre has at least this clearance (m, robot radius excluded)
  double max_time_s = 0.25;  ///< give up after this (the planner then samples without a guide)
};

/// The guide-biased state sampler.
struct GuideSamplerOptions {
  double uniform_fraction = 0.1;     ///< probability of a uniform sample, in [0, 1]
  double speed_mean = 4.0;           ///< μ (m/s)
  double speed_sigma = 1.5;          ///< σ_s (m/s)
  double lateral_sigma = 1.0;        ///< σ_h (m)
  double vertical_sigma = 0.5;       ///< σ_v (m)
  double heading_sigma = 0.3;        ///< σ_ψ (rad)
  double frontier_fraction = 0.7;    ///< share of guided samples near the tree's progress, in [0, 1]
  double frontier_window_m = 7.0;    ///< half-width of that window along the guide (m)
  int frontier_stall_samples = 300;  ///< guided samples without progress before the window is dropped (0 = never)
  int max_tries = 50;
};

}  // namespace ompl_kino_ro::planners
