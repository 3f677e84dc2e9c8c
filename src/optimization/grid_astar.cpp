#include "ompl_kino_ro/optimization/grid_astar.h"
#include "core/grid_index.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <stdexcept>
#include <utility>

namespace ompl_kino_ro::optimization {
namespace {

// Per-thread scratch sized to the largest window seen; a generation stamp marks the cells touched
// by the current search, so nothing is cleared between searches.
struct Scratch {
  std::vector<std::uint32_t> stamp;
  std::vector<float> g;
  std::vector<std::int32_t> parent;
  std::vector<std::uint8_t> flags;  // kChecked | kFree | kClosed
  std::vector<std::pair<float, std::int32_t>> heap;
  std::uint32_t generation = 0;
};

constexpr std::uint8_t kChecked = 1, kFree = 2, kClosed = 4;
constexpr long kMaxWindowCells = 8'000'000;

thread_local Scratch scratch;

// Octile distance in 3-D (cells): with sorted |d| = (d1 >= d2 >= d3), √3 d3 + √2 (d2 - d3) + (d1 - d2).
float octile(int dx, int dy, int dz) {
  std::array<int, 3> d = {std::abs(dx), std::abs(dy), std::abs(dz)};
  std::sort(d.begin(), d.end(), std::greater<int>());
  constexpr float s2 = 1.41421356f, s3 = 1.73205081f;
  return s3 * float(d[2]) + s2 * float(d[1] - d[2]) + float(d[0] - d[1]);
}

}  // namespace

void GridAstarOptions::validate() const {
  if (!(heuristic_weight >= 1.0)) throw std::invalid_argument("gridAstar: heuristic_weight must be >= 1");
}

GridAstarResult gridAstar(const collision::World& world, const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                          const GridAstarOptions& options) {
  if (!start.allFinite() || !goal.allFinite()) throw std::invalid_argument("gridAstar: non-finite start or goal");
  GridAstarResult result;
  const double res = options.resolution_m > 0.0 ? options.resolution_m : world.resolution();
  if (!(res > 0.0)) throw std::invalid_argument("gridAstar: resolution must be > 0");
  options.validate();
  const auto& bounds = world.bounds();
  const Eigen::Vector3d lo =
      (start.cwiseMin(goal) - Eigen::Vector3d::Constant(options.window_margin_m)).cwiseMax(bounds.min);
  const Eigen::Vector3d hi =
      (start.cwiseMax(goal) + Eigen::Vector3d::Constant(options.window_margin_m)).cwiseMin(bounds.max);
  // Lattice points start + res (i - s): s cells below the start, n cells in all, inside [lo, hi].
  std::array<int, 3> s{}, n{}, gi{};
  for (int a = 0; a < 3; ++a) {
    s[a] = std::max(0, static_cast<int>(std::floor((start[a] - lo[a]) / res)));
    n[a] = s[a] + std::max(0, static_cast<int>(std::floor((hi[a] - start[a]) / res))) + 1;
    gi[a] = std::clamp(s[a] + static_cast<int>(std::lround((goal[a] - start[a]) / res)), 0, n[a] - 1);
  }
  const long cells = long(n[0]) * n[1] * n[2];
  if (cells > kMaxWindowCells) return result;

  Scratch& w = scratch;
  if (static_cast<long>(w.stamp.size()) < cells) {
    w.stamp.assign(static_cast<std::size_t>(cells), 0);
    w.g.resize(static_cast<std::size_t>(cells));
    w.parent.resize(static_cast<std::size_t>(cells));
    w.flags.resize(static_cast<std::size_t>(cells));
    w.generation = 0;
  }
  if (++w.generation == 0) {  // wrapped: clear once every 2^32 searches
    std::fill(w.stamp.begin(), w.stamp.end(), 0);
    w.generation = 1;
  }
  const std::uint32_t gen = w.generation;
  const core::GridIndex<std::int32_t> lattice(n[0], n[1], n[2]);
  auto index = [&](int x, int y, int z) { return lattice.index(x, y, z); };
  auto touch = [&](std::int32_t c) {
    if (w.stamp[static_cast<std::size_t>(c)] != gen) {
      w.stamp[static_cast<std::size_t>(c)] = gen;
      w.flags[static_cast<std::size_t>(c)] = 0;
      w.g[static_cast<std::size_t>(c)] = std::numeric_limits<float>::infinity();
    }
  };
  auto point = [&](int x, int y, int z) {
    return Eigen::Vector3d(start.x() + res * (x - s[0]), start.y() + res * (y - s[1]), start.z() + res * (z - s[2]));
  };
  const float weight = static_cast<float>(options.heuristic_weight);
  auto heuristic = [&](int x, int y, int z) { return weight * octile(x - gi[0], y - gi[1], z - gi[2]); };
  const auto by_f = [](const std::pair<float, std::int32_t>& a, const std::pair<float, std::int32_t>& b) {
    return a.first > b.first;
  };

  const auto t0 = std::chrono::steady_clock::now();
  w.heap.clear();
  const std::int32_t c0 = index(s[0], s[1], s[2]);
  touch(c0);
  w.flags[static_cast<std::size_t>(c0)] = kChecked | kFree;
  w.g[static_cast<std::size_t>(c0)] = 0.0f;
  w.parent[static_cast<std::size_t>(c0)] = -1;
  w.heap.emplace_back(heuristic(s[0], s[1], s[2]), c0);
  std::int32_t reached = -1;
  while (!w.heap.empty()) {
    std::pop_heap(w.heap.begin(), w.heap.end(), by_f);
    const std::int32_t c = w.heap.back().second;
    w.heap.pop_back();
    std::uint8_t& fc = w.flags[static_cast<std::size_t>(c)];
    if (fc & kClosed) continue;
    fc |= kClosed;
    // Lazy free test: a cell is tested when it is first popped, not when it is generated (most
    // generated cells are never expanded, and the free test dominates the cost).
    if (!(fc & kChecked)) {
      fc |= kChecked;
      std::int32_t cx, cy, cz;
      lattice.cell(c, cx, cy, cz);
      const Eigen::Vector3d q = point(cx, cy, cz);
      if (world.isFree(q) && (options.min_clearance_m <= 0.0 || world.clearance(q) >= options.min_clearance_m))
        fc |= kFree;
    }
    if (!(fc & kFree)) continue;
    std::int32_t x, y, z;
    lattice.cell(c, x, y, z);
    if (std::abs(x - gi[0]) <= 1 && std::abs(y - gi[1]) <= 1 && std::abs(z - gi[2]) <= 1) {
      reached = c;
      break;
    }
    if (++result.expansions >= options.max_expansions) break;
    if (options.max_time_s > 0.0 && (result.expansions & 127) == 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > options.max_time_s)
      break;
    const float gc = w.g[static_cast<std::size_t>(c)];
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0 && dz == 0) continue;
          const int nx = x + dx, ny = y + dy, nz = z + dz;
          if (!lattice.contains(nx, ny, nz)) continue;
          const std::int32_t nc = index(nx, ny, nz);
          touch(nc);
          std::uint8_t& fn = w.flags[static_cast<std::size_t>(nc)];
          if (fn & kClosed) continue;
          if ((fn & kChecked) && !(fn & kFree)) continue;
          const int steps = std::abs(dx) + std::abs(dy) + std::abs(dz);
          const float ng = gc + (steps == 1 ? 1.0f : steps == 2 ? 1.41421356f : 1.73205081f);
          if (ng < w.g[static_cast<std::size_t>(nc)]) {
            w.g[static_cast<std::size_t>(nc)] = ng;
            w.parent[static_cast<std::size_t>(nc)] = c;
            w.heap.emplace_back(ng + heuristic(nx, ny, nz), nc);
            std::push_heap(w.heap.begin(), w.heap.end(), by_f);
          }
        }
  }
  if (reached < 0) return result;
  result.found = true;
  for (std::int32_t c = reached; c >= 0; c = w.parent[static_cast<std::size_t>(c)])
    result.path.push_back(point(c % n[0], (c / n[0]) % n[1], c / (n[0] * n[1])));
  std::reverse(result.path.begin(), result.path.end());
  result.path.push_back(goal);
  return result;
}

}  // namespace ompl_kino_ro::optimization
