#include "planners/guide_path.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <stdexcept>

#include "core/grid_index.h"

namespace ompl_kino_ro::planners {

namespace {

using Clock = std::chrono::steady_clock;

Eigen::Vector3i cellsPerAxis(const Eigen::Vector3d& extent, double h) {
  Eigen::Vector3i dims;
  for (int k = 0; k < 3; ++k) dims[k] = std::max(1, static_cast<int>(std::ceil(extent[k] / h)));
  return dims;
}

// The coarse grid and its lazily evaluated passability (0 unknown, 1 passable, 2 blocked).
class GuideGrid {
 public:
  GuideGrid(const collision::World& world, double h, double min_clearance)
      : world_(world),
        h_(h),
        min_clearance_(min_clearance),
        origin_(world.bounds().min),
        dims_(cellsPerAxis(world.bounds().size(), h)),
        index_(dims_.x(), dims_.y(), dims_.z()) {
    const std::size_t total = index_.size();
    if (total > 50'000'000) throw std::invalid_argument("findGuidePath: grid too large; use a larger cell size");
    state_.assign(total, 0);
  }
  std::size_t size() const { return state_.size(); }
  const Eigen::Vector3i& dims() const { return dims_; }
  Eigen::Vector3i cellOf(const Eigen::Vector3d& p) const {
    Eigen::Vector3i c;
    for (int k = 0; k < 3; ++k)
      c[k] = std::clamp(static_cast<int>(std::floor((p[k] - origin_[k]) / h_)), 0, dims_[k] - 1);
    return c;
  }
  std::size_t index(const Eigen::Vector3i& c) const { return index_.index(c.x(), c.y(), c.z()); }
  Eigen::Vector3i cell(std::size_t i) const {
    std::size_t x, y, z;
    index_.cell(i, x, y, z);
    return {static_cast<int>(x), static_cast<int>(y), static_cast<int>(z)};
  }
  Eigen::Vector3d center(const Eigen::Vector3i& c) const {
    return origin_ + (c.cast<double>().array() + 0.5).matrix() * h_;
  }
  void forcePassable(std::size_t i) { state_[i] = 1; }
  bool passable(std::size_t i) {
    if (state_[i] == 0) {
      // The cell centre itself must be free for the sphere (clearance() already subtracts the robot
      // radius). Accepting centres up to a half diagonal inside the C-obstacle let the guide thread
      // gaps narrower than the robot, and the frontier sampler then stalled the tree there.
      // One grid lookup decides most cells; only near obstacles is the (analytic) clearance needed.
      const Eigen::Vector3d c = center(cell(i));
      state_[i] = (world_.clearanceLowerBound(c) > min_clearance_ || world_.clearance(c) > min_clearance_) ? 1 : 2;
    }
    return state_[i] == 1;
  }
  // Every cell the segment a-b crosses (sampled at h/2) is passable.
  bool lineOfSight(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    const double len = (b - a).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / (0.5 * h_))));
    for (int k = 0; k <= n; ++k)
      if (!passable(index(cellOf(a + (b - a) * (static_cast<double>(k) / n))))) return false;
    return true;
  }

 private:
  const collision::World& world_;
  double h_, min_clearance_;
  Eigen::Vector3d origin_;
  Eigen::Vector3i dims_;
  core::GridIndex<std::size_t> index_;
  std::vector<std::uint8_t> state_;
};

}  // namespace

namespace {

// Expansions between two looks at the clock and the stop condition.
constexpr std::size_t kStopCheckPeriod = 256;
// Share of max_expansions the strict pass may use. Where no strict path exists (corridor gaps whose
// 0.15 m band for the centre holds no cell centre) it fails only after expanding every strictly free
// cell it reaches, which in two wall chambers of the corridor is more than the whole budget; the
// relaxed pass then never ran and the tree searched without a guide (corridor seeds 7 and 18: no exact
// plan in 10 s). Strict paths take at most ~19k of the 100k expansions in 80 seeded scenes.
constexpr double kStrictPassShare = 0.5;

bool timeUp(const GuideOptions& options, Clock::time_point t0) {
  return std::isfinite(options.max_time_s) &&
         std::chrono::duration<double>(Clock::now() - t0).count() > options.max_time_s;
}

// One weighted A* on the grid whose cells are passable above `min_clearance`; the time limit counts
// from t0 and the expansion budget from `spent` (both shared by the passes of findGuidePath).
GuideResult searchGuide(const collision::World& world, const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                        const GuideOptions& options, double min_clearance, Clock::time_point t0, std::size_t spent,
                        std::size_t budget, const std::function<bool()>& should_stop) {
  GuideResult result;
  GuideGrid grid(world, options.cell_size_m, min_clearance);
  const std::size_t s = grid.index(grid.cellOf(start)), g = grid.index(grid.cellOf(goal));
  grid.forcePassable(s);
  grid.forcePassable(g);
  const double h = options.cell_size_m;
  const Eigen::Vector3d goal_center = grid.center(grid.cell(g));

  std::vector<float> cost(grid.size(), std::numeric_limits<float>::infinity());
  std::vector<std::int32_t> parent(grid.size(), -1);
  std::vector<std::uint8_t> closed(grid.size(), 0);
  using Entry = std::pair<float, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const auto heuristic = [&](std::size_t i) {
    return static_cast<float>(options.heuristic_weight * (grid.center(grid.cell(i)) - goal_center).norm());
  };
  cost[s] = 0.0f;
  open.push({heuristic(s), s});
  const Eigen::Vector3i& dims = grid.dims();
  bool found = false;
  while (!open.empty()) {
    const std::size_t i = open.top().second;
    open.pop();
    if (closed[i]) continue;
    closed[i] = 1;
    ++result.expansions;
    if (i == g) {
      found = true;
      break;
    }
    if (spent + result.expansions >= budget) break;
    if (result.expansions % kStopCheckPeriod == 0 && (timeUp(options, t0) || (should_stop && should_stop()))) break;
    const Eigen::Vector3i c = grid.cell(i);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0 && dz == 0) continue;
          const Eigen::Vector3i n(c.x() + dx, c.y() + dy, c.z() + dz);
          if ((n.array() < 0).any() || (n.array() >= dims.array()).any()) continue;
          const std::size_t j = grid.index(n);
          if (closed[j] || !grid.passable(j)) continue;
          const float step = static_cast<float>(h * std::sqrt(static_cast<double>(dx * dx + dy * dy + dz * dz)));
          if (cost[i] + step < cost[j]) {
            cost[j] = cost[i] + step;
            parent[j] = static_cast<std::int32_t>(i);
            open.push({cost[j] + heuristic(j), j});
          }
        }
  }
  if (found) {
    std::vector<Eigen::Vector3d> cells;
    for (std::int64_t i = static_cast<std::int64_t>(g); i >= 0; i = parent[static_cast<std::size_t>(i)])
      cells.push_back(grid.center(grid.cell(static_cast<std::size_t>(i))));
    std::reverse(cells.begin(), cells.end());
    cells.front() = start;
    cells.back() = goal;
    // Line-of-sight shortcutting: from each anchor, extend while the straight segment stays passable.
    result.waypoints.push_back(start);
    std::size_t anchor = 0;
    while (anchor + 1 < cells.size()) {
      std::size_t j = anchor + 1;
      while (j + 1 < cells.size() && grid.lineOfSight(cells[anchor], cells[j + 1])) ++j;
      result.waypoints.push_back(cells[j]);
      anchor = j;
    }
    result.found = true;
  }
  return result;
}

}  // namespace

GuideResult findGuidePath(const collision::World& world, const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                          const GuideOptions& options, const std::function<bool()>& should_stop) {
  const auto t0 = Clock::now();
  if (!(options.cell_size_m > 0) || !(options.heuristic_weight >= 1.0) || !(options.max_time_s > 0) ||
      options.max_expansions < 1)
    throw std::invalid_argument(
        "findGuidePath: need cell_size_m > 0, heuristic_weight >= 1, max_time_s > 0 and max_expansions >= 1");
  // Pass 1: cells whose centre is free for the sphere (a guide through gaps the robot fits), with at
  // most its share of the expansions, so that the relaxed pass keeps the rest.
  const auto budget = static_cast<std::size_t>(options.max_expansions);
  const auto strict_budget = std::max<std::size_t>(1, static_cast<std::size_t>(kStrictPassShare * budget));
  GuideResult result =
      searchGuide(world, start, goal, options, options.min_clearance_m, t0, 0, strict_budget, should_stop);
  if (!result.found && !timeUp(options, t0) && result.expansions < budget && !(should_stop && should_stop())) {
    // Pass 2: a passage narrower than a cell can hide between free centres (e.g. a 0.75 m gap leaves a
    // 0.15 m band for the centre); relax to "some point of the cell could be free" (clearance is
    // 1-Lipschitz: > -cell·√3/2), which keeps every real passage connected at any cell size.
    const std::size_t strict_expansions = result.expansions;
    result = searchGuide(world, start, goal, options, -options.cell_size_m * std::sqrt(3.0) / 2.0, t0,
                         strict_expansions, budget, should_stop);
    result.expansions += strict_expansions;
    result.relaxed = true;
  }
  result.time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

}  // namespace ompl_kino_ro::planners
