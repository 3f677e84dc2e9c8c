#include "planners/solution_shortcut.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ompl_kino_ro/dynamics/trajectory_cost.h"

namespace ompl_kino_ro::planners {

namespace {
// A shortcut must save at least this share of the stretch it replaces: smaller gains are
// round-off, and splicing them in would only churn the tree.
constexpr double kMinRelativeGain = 1e-6;
// Times this close (s) to a node count as the node (no zero-length edge piece).
constexpr double kTimeEpsilonS = 1e-9;
// An unsnapped end this close (s) to a node is the node: splitting an edge there would leave a
// piece of a few µs in the tree, on which the back-end's QP (one piece per edge, its Hessian
// scaling with T⁻⁵) is not positive definite (a 41 µs piece in a cave front-end made the refiner
// and every round of its clearance step fail).
constexpr double kMinSplitPieceS = 0.02;
}  // namespace

core::PiecewiseTrajectory subTrajectory(const core::PiecewiseTrajectory& t, double t0, double t1) {
  core::PiecewiseTrajectory out;
  double start = 0.0;
  for (const core::PolySegment& s : t.segments()) {
    const double end = start + s.duration;
    const double a = std::max(t0, start), b = std::min(t1, end);
    if (b - a > kTimeEpsilonS) out.append(s.subSegment(a - start, b - start));
    start = end;
  }
  return out;
}

SolutionShortcutter::SolutionShortcutter(std::shared_ptr<const collision::World> world,
                                         const SolutionShortcutOptions& options)
    : checker_(std::move(world)), options_(options) {
  if (!(options.min_span_s > 0) || !(options.node_snap_probability >= 0 && options.node_snap_probability <= 1) ||
      !(options.min_clearance_m >= 0))
    throw std::invalid_argument(
        "SolutionShortcutter: min_span_s must be > 0, node_snap_probability in [0, 1] and min_clearance_m >= 0");
}

PathPoint SolutionShortcutter::pointAt(double time, bool snap, double rho) const {
  // The path edge that contains `time`: the first node whose arrival time is >= time.
  const std::size_t i =
      static_cast<std::size_t>(std::lower_bound(node_times_.begin(), node_times_.end(), time) - node_times_.begin());
  TreeNode* child = path_[std::min(i, path_.size() - 1)];
  const double edge_start = child == path_.front() ? 0.0 : node_times_[std::min(i, path_.size() - 1) - 1];
  const double T = child->edge.trajectory.duration();
  const double local = std::clamp(time - edge_start, 0.0, T);
  PathPoint p;
  const bool at_end = snap ? local >= 0.5 * T : local >= T - kMinSplitPieceS;
  const bool at_start = !at_end && (snap || local <= kMinSplitPieceS);
  if (at_end || at_start) {
    p.child = at_end ? child : child->parent;  // the parent of the first path edge is the root
    p.at_node = true;
    p.t = at_end ? T : 0.0;
    p.x = p.child->x;
    p.cost = p.child->cost;
    p.time = at_end ? edge_start + T : edge_start;
    return p;
  }
  p.child = child;
  p.t = local;
  p.time = edge_start + local;
  const core::PiecewiseTrajectory& e = child->edge.trajectory;
  const auto [k, tau] = e.locate(local);
  p.x = dynamics::stateAt(e.segments()[k], tau);
  p.cost = child->parent->cost + dynamics::trajectoryCost(subTrajectory(e, 0.0, local), rho);
  return p;
}

bool SolutionShortcutter::propose(TreeNode* goal, EdgeConnector& connector, double rho, std::mt19937_64& rng,
                                  Shortcut& out) {
  path_.clear();
  for (TreeNode* n = goal; n && n->parent; n = n->parent) path_.push_back(n);
  std::reverse(path_.begin(), path_.end());
  node_times_.clear();
  double time = 0.0;
  for (const TreeNode* n : path_) node_times_.push_back(time += n->edge.trajectory.duration());
  // Every draw is made before any early return, so the generator advances by the same amount per
  // attempt whatever happens (easier to reason about the sequence of a deterministic run).
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const double u_span = u01(rng), u_start = u01(rng), u_snap_from = u01(rng), u_snap_to = u01(rng);
  const double D = time;
  if (path_.empty() || !(D > options_.min_span_s)) return false;
  const double span = options_.min_span_s * std::exp(u_span * std::log(D / options_.min_span_s));
  const double t1 = u_start * (D - span), t2 = t1 + span;
  out.from = pointAt(t1, u_snap_from < options_.node_snap_probability, rho);
  out.to = pointAt(t2, u_snap_to < options_.node_snap_probability, rho);
  // Snapping may have moved the ends closer (or swapped them).
  if (!(out.to.time - out.from.time >= options_.min_span_s)) return false;
  const double stretch = out.to.cost - out.from.cost;
  if (!(stretch > 0)) return false;
  const double limit = stretch * (1 - kMinRelativeGain);
  if (!(connector.steerCost(out.from.x, out.to.x) < limit)) return false;
  if (connector.connect(out.from.x, out.to.x, out.edge) != ConnectOutcome::kFeasible) return false;
  if (!(out.edge.cost < limit)) return false;
  // minClearance() is at most min_step_m (1 mm) above the true minimum.
  return checker_.minClearance(out.edge.trajectory) >= options_.min_clearance_m + checker_.options().min_step_m;
}

}  // namespace ompl_kino_ro::planners
