#pragma once
// Obstacle-aware distance to the goal for the kinodynamic A*'s guidance: Dijkstra from the goal
// over a 26-connected grid of cells (edge weights = centre distances), a cell being passable if
// it could hold a free position (some sub-cell centre with clearance above minus the sub-cell's
// half diagonal; clearance is 1-Lipschitz). Every continuous free path therefore runs through passable cells,
// 26-adjacent in turn, so a cell the goal cannot reach in the grid cannot reach it at all: that
// part is exact. A passable cell whose centre is not free ("doubtful": the passage may be
// narrower than the robot) costs `doubtful_penalty` times its length, so the field leads through
// clearly open space where there is some and through doubtful cells only where there is none.
// The distance is a grid path length, close to the free-space geodesic where the route is open,
// but not a proven lower bound, which is why the planner uses it to order its search and never
// to bound its cost.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "ompl_kino_ro/collision/world.h"

namespace ompl_kino_ro::planners {

class GeodesicField {
 public:
  /// Builds the field over the world's bounds (cell edge `cell_m`). Throws std::invalid_argument
  /// for a cell size <= 0 or a grid above `max_cells`.
  GeodesicField(const collision::World& world, const Eigen::Vector3d& goal, double cell_m, double doubtful_penalty,
                std::size_t max_cells);

  /// Grid distance (m, doubtful cells weighted) from p's cell to the goal; +inf if the goal is
  /// unreachable from there (or p is outside the bounds).
  double distance(const Eigen::Vector3d& p) const;
  /// Unit direction of the grid path's first step from p's cell (towards the goal); zero at the
  /// goal's cell or where the goal is unreachable.
  Eigen::Vector3d direction(const Eigen::Vector3d& p) const;

  double buildTimeSeconds() const { return build_time_s_; }
  std::size_t cells() const { return dist_.size(); }

 private:
  bool cellOf(const Eigen::Vector3d& p, int& i, int& j, int& k) const;
  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * ny_ + static_cast<std::size_t>(j)) * nx_ + static_cast<std::size_t>(i);
  }

  Eigen::Vector3d origin_;
  double h_;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<float> dist_;        // +inf: unreachable or blocked
  std::vector<std::int8_t> next_;  // neighbour code (0..26, 13 = none) of the first step
  double build_time_s_ = 0.0;
};

}  // namespace ompl_kino_ro::planners
