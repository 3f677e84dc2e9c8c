#pragma once
// Front-end-like trajectories for the refiner studies (tests and eval programs): the steer chained
// through the scene's free space, the way a kRRT* first solution looks (one quintic per tree edge,
// a = 0 at the nodes, rest at both ends, collision-free, within the limits).
//
// 1. A coarse grid A* (optimization::gridAstar) from start to goal gives a free path (its moves
//    between lattice points are verified).
// 2. Waypoints: walking along the path, the next waypoint is the farthest path point within a
//    random spacing U(min_segment_m, max_segment_m) whose straight connection keeps
//    `line_clearance_m` of clearance.
// 3. Node velocities: along the bisector of the incoming and outgoing directions, speed
//    |N(mean_speed, sigma_speed)| clipped to 0.8 v_max and to speed_per_metre × the shorter
//    adjacent edge, times (1 + cos turn) / 2; zero acceleration.
// 4. Each pair is joined by the optimal steer (time-enlarged on a limit violation). A colliding
//    edge is split at the middle path point between its ends (recursively, up to the path
//    resolution); an edge between adjacent path points halves its end node's speed, then its
//    start node's speed (redoing the previous edge).
// Returns nullopt if no free trajectory was found.

#include <optional>
#include <random>
#include <vector>

#include "ompl_kino_ro/collision/trajectory_checker.h"
#include "ompl_kino_ro/dynamics/bvp_steer.h"
#include "ompl_kino_ro/dynamics/derivative_limits.h"
#include "ompl_kino_ro/dynamics/time_enlargement.h"
#include "ompl_kino_ro/optimization/grid_astar.h"

namespace okr_test {

struct FrontEndOptions {
  double astar_resolution_m = 0.2;
  double astar_margin_m = 6.0;
  double min_segment_m = 2.0, max_segment_m = 5.0;
  double line_clearance_m = 0.0;
  double mean_speed = 3.0, sigma_speed = 1.0;
  double speed_per_metre = 1.0;
  double rho = 50.0;
  ompl_kino_ro::dynamics::DynamicLimits limits;
};

namespace detail {

inline bool lineClear(const ompl_kino_ro::collision::World& w, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                      double margin) {
  const double len = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(len / 0.05)));
  for (int i = 0; i <= n; ++i) {
    const Eigen::Vector3d p = a + (b - a) * (double(i) / n);
    if (!w.isFree(p) || w.clearance(p) < margin) return false;
  }
  return true;
}

}  // namespace detail

inline std::optional<ompl_kino_ro::core::PiecewiseTrajectory> makeFrontEnd(
    const std::shared_ptr<const ompl_kino_ro::collision::World>& world, const Eigen::Vector3d& start,
    const Eigen::Vector3d& goal, std::mt19937_64& rng, const FrontEndOptions& o = {}) {
  using namespace ompl_kino_ro;
  if (!world->isFree(start) || !world->isFree(goal)) return std::nullopt;
  // Coarse and safe first (clearance >= half a diagonal step certifies the moves between lattice
  // points), finer and tighter for narrow gaps; the first path whose moves are all free wins.
  optimization::GridAstarResult path;
  for (const auto& [res, clearance] : {std::pair{o.astar_resolution_m, 0.9 * o.astar_resolution_m},
                                       std::pair{0.5 * o.astar_resolution_m, 0.45 * o.astar_resolution_m},
                                       std::pair{0.5 * o.astar_resolution_m, 0.0}}) {
    optimization::GridAstarOptions ao;
    ao.resolution_m = res;
    ao.window_margin_m = o.astar_margin_m;
    ao.max_expansions = 4'000'000;
    ao.max_time_s = 0.0;
    ao.min_clearance_m = clearance;
    path = optimization::gridAstar(*world, start, goal, ao);
    bool valid = path.found;
    for (std::size_t i = 0; valid && i + 1 < path.path.size(); ++i)
      valid = detail::lineClear(*world, path.path[i], path.path[i + 1], 0.0);
    if (valid) break;
    path.found = false;
  }
  if (!path.found) return std::nullopt;
  const std::vector<Eigen::Vector3d>& P = path.path;

  // Waypoints as indices into the path.
  std::uniform_real_distribution<double> spacing(o.min_segment_m, o.max_segment_m);
  std::vector<std::size_t> idx{0};
  while (idx.back() + 1 < P.size()) {
    const std::size_t i = idx.back();
    const double L = spacing(rng);
    std::size_t best = i + 1;
    for (std::size_t j = i + 1; j < P.size() && (P[j] - P[i]).norm() <= L; ++j)
      if (detail::lineClear(*world, P[i], P[j], o.line_clearance_m)) best = j;
    idx.push_back(best);
  }

  std::normal_distribution<double> speed(o.mean_speed, o.sigma_speed);
  auto nodeState = [&](std::size_t prev, std::size_t at, std::size_t next) {
    if (at == 0 || at + 1 == P.size()) return dynamics::KinoState::atRest(P[at]);
    const Eigen::Vector3d din = (P[at] - P[prev]).normalized(), dout = (P[next] - P[at]).normalized();
    Eigen::Vector3d dir = din + dout;
    if (dir.norm() < 1e-6) dir = dout;
    // Short edges get slow nodes (at most `speed_per_metre` m/s per metre of the shorter edge), so
    // the steer between close waypoints does not loop.
    const double d = std::min((P[at] - P[prev]).norm(), (P[next] - P[at]).norm());
    const double s =
        std::min({std::abs(speed(rng)), 0.8 * o.limits.v_max, o.speed_per_metre * d}) * 0.5 * (1.0 + din.dot(dout));
    return dynamics::KinoState(P[at], s * dir.normalized(), Eigen::Vector3d::Zero());
  };
  std::vector<dynamics::KinoState> states;
  for (std::size_t k = 0; k < idx.size(); ++k)
    states.push_back(nodeState(k > 0 ? idx[k - 1] : 0, idx[k], k + 1 < idx.size() ? idx[k + 1] : idx[k]));

  const collision::TrajectoryChecker checker(world);
  dynamics::SteerOptions so;
  so.rho = o.rho;
  std::vector<core::PolySegment> segments;
  std::size_t k = 0;
  int guard = 0;
  while (k + 1 < idx.size()) {
    if (++guard > 20000) return std::nullopt;
    bool feasible = false;
    const dynamics::SteerResult r = dynamics::steerWithinLimits(states[k], states[k + 1], so, o.limits, {}, feasible);
    if (feasible && checker.isFree(r.segment)) {
      segments.push_back(r.segment);
      ++k;
      continue;
    }
    if (idx[k + 1] - idx[k] >= 2) {  // split at the middle path point
      const std::size_t mid = (idx[k] + idx[k + 1]) / 2;
      idx.insert(idx.begin() + static_cast<std::ptrdiff_t>(k + 1), mid);
      states.insert(states.begin() + static_cast<std::ptrdiff_t>(k + 1), nodeState(idx[k], mid, idx[k + 2]));
      continue;
    }
    // Adjacent path points: slow the end node down; once it is slow, slow the start node down
    // too and redo the previous edge (backtracking).
    if (k + 2 < idx.size() && states[k + 1].v.norm() > 1e-3) {
      states[k + 1].v *= 0.5;
    } else if (k > 0 && states[k].v.norm() > 1e-3) {
      states[k].v *= 0.5;
      segments.pop_back();
      --k;
    } else {
      return std::nullopt;
    }
  }
  core::PiecewiseTrajectory t(std::move(segments));
  if (!dynamics::withinLimits(t, o.limits) || !checker.isFree(t)) return std::nullopt;
  return t;
}

}  // namespace okr_test
