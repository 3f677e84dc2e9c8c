// Cave (C.), after the authors' cave (docs/reference.md §10.1: mockamap's noise): 3-D Perlin noise
// thresholded at the (1 - fill) quantile, so `fill` is the occupied fraction; voxels merged into
// boxes. Our own generator.
//
// Connectivity guarantee. On the voxel grid (edge h, half diagonal delta), e_c = distance from
// voxel centre x_c to the nearest occupied voxel centre (exact EDT) gives d(x_c) >= e_c - delta.
// Call a cell free if e_c - delta - r > h / 2: the robot sphere is then free on the whole ball
// of radius h / 2 around x_c, which contains the segment to each 6-neighbour's midpoint, so a
// 6-connected chain of free cells is a collision-free path. If the start and goal cells are not
// connected, a 0-1 BFS finds the cell path through the fewest non-free cells, and the voxels
// within r + delta + 2h of those cells are removed (they become free; free cells stay free).
#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>

#include "collision/squared_edt.h"
#include "collision/voxel_map.h"
#include "core/grid_index.h"
#include "ompl_kino_ro/scenes/scene_generators.h"
#include "perlin_noise.h"
#include "scene_params.h"
#include "scene_rng.h"
#include "scene_support.h"

namespace ompl_kino_ro::scenes {
namespace {

using Index = std::int64_t;

// The voxel grid's cells, indexed x fastest.
using Grid = core::GridIndex<Index>;

// Cells whose certified free ball of radius h/2 exists (see the file comment).
std::vector<std::uint8_t> freeCells(const collision::VoxelMap& vm, double r) {
  const Grid g(vm.nx(), vm.ny(), vm.nz());
  std::vector<std::uint16_t> e(static_cast<std::size_t>(g.size()));
  for (long k = 0; k < g.nz(); ++k)
    for (long j = 0; j < g.ny(); ++j)
      for (long i = 0; i < g.nx(); ++i)
        e[static_cast<std::size_t>(g.index(i, j, k))] = vm.get(i, j, k) ? 0 : collision::detail::kEdtInfinity;
  collision::detail::squaredEdt3d(e, static_cast<int>(g.nx()), static_cast<int>(g.ny()), static_cast<int>(g.nz()));
  const double h = vm.voxelSize(), delta = 0.5 * std::sqrt(3.0) * h;
  const double need = (r + delta + 0.5 * h) / h;  // e (cells) must exceed this
  const double need2 = need * need;
  std::vector<std::uint8_t> f(e.size());
  for (std::size_t i = 0; i < e.size(); ++i) f[i] = static_cast<double>(e[i]) > need2 ? 1 : 0;
  return f;
}

// 0-1 BFS from `from`: cost 0 to enter a free cell, 1 otherwise. Returns the cells of a cheapest
// path to `to` (inclusive).
std::vector<Index> cheapestPath(const Grid& g, const std::vector<std::uint8_t>& free, Index from, Index to) {
  std::vector<std::uint32_t> cost(static_cast<std::size_t>(g.size()), std::numeric_limits<std::uint32_t>::max());
  std::vector<std::uint8_t> dir(static_cast<std::size_t>(g.size()), 255);
  std::deque<Index> q;
  cost[static_cast<std::size_t>(from)] = 0;
  q.push_back(from);
  const Index step[6] = {
      1, -1, g.nx(), -g.nx(), static_cast<Index>(g.nx()) * g.ny(), -static_cast<Index>(g.nx()) * g.ny()};
  while (!q.empty()) {
    const Index c = q.front();
    q.pop_front();
    if (c == to) break;
    Index i, j, k;
    g.cell(c, i, j, k);
    const bool ok[6] = {i + 1 < g.nx(), i > 0, j + 1 < g.ny(), j > 0, k + 1 < g.nz(), k > 0};
    for (int d = 0; d < 6; ++d) {
      if (!ok[d]) continue;
      const Index n = c + step[d];
      const std::uint32_t w = free[static_cast<std::size_t>(n)] ? 0 : 1;
      const std::uint32_t nc = cost[static_cast<std::size_t>(c)] + w;
      if (nc < cost[static_cast<std::size_t>(n)]) {
        cost[static_cast<std::size_t>(n)] = nc;
        dir[static_cast<std::size_t>(n)] = static_cast<std::uint8_t>(d);
        if (w == 0)
          q.push_front(n);
        else
          q.push_back(n);
      }
    }
  }
  std::vector<Index> path;
  for (Index c = to; c != from; c -= step[dir[static_cast<std::size_t>(c)]]) path.push_back(c);
  path.push_back(from);
  return path;
}

bool connected(const Grid& g, const std::vector<std::uint8_t>& free, Index from, Index to) {
  if (!free[static_cast<std::size_t>(from)] || !free[static_cast<std::size_t>(to)]) return false;
  const auto path = cheapestPath(g, free, from, to);
  for (const Index c : path)
    if (!free[static_cast<std::size_t>(c)]) return false;
  return true;
}

// Clears the voxels whose centre lies within `radius` of p.
long clearBall(collision::VoxelMap& vm, const Eigen::Vector3d& p, double radius) {
  const double h = vm.voxelSize();
  long n = 0;
  const Eigen::Vector3d lo = (p - vm.origin()) / h - Eigen::Vector3d::Constant(radius / h + 1);
  const Eigen::Vector3d hi = (p - vm.origin()) / h + Eigen::Vector3d::Constant(radius / h + 1);
  for (long k = std::max(0L, static_cast<long>(lo.z())); k <= std::min(vm.nz() - 1, static_cast<long>(hi.z())); ++k)
    for (long j = std::max(0L, static_cast<long>(lo.y())); j <= std::min(vm.ny() - 1, static_cast<long>(hi.y())); ++j)
      for (long i = std::max(0L, static_cast<long>(lo.x())); i <= std::min(vm.nx() - 1, static_cast<long>(hi.x())); ++i)
        if (vm.get(i, j, k) && (vm.center(i, j, k) - p).norm() <= radius) {
          vm.set(i, j, k, false);
          ++n;
        }
  return n;
}

Index cellOf(const collision::VoxelMap& vm, const Grid& g, const Eigen::Vector3d& p) {
  const Eigen::Vector3d f = (p - vm.origin()) / vm.voxelSize();
  return g.index(std::clamp(static_cast<long>(f.x()), 0L, g.nx() - 1),
                 std::clamp(static_cast<long>(f.y()), 0L, g.ny() - 1),
                 std::clamp(static_cast<long>(f.z()), 0L, g.nz() - 1));
}

}  // namespace

Scene makeCave(const CaveParams& params, unsigned long seed) {
  CaveParams p = params;
  detail::Bindings bs = detail::bind(p);
  detail::checkRanges(bs, "cave");
  Scene s = detail::sceneFrame("cave", seed, p.width, p.length, p.height, p.robot_radius, p.resolution);
  s.parameters = detail::asMap(bs);
  detail::SceneRng rng_sg(seed, 1);
  const double b = rng_sg.uniform(-p.start_goal.offset_range, p.start_goal.offset_range);
  s.start = {p.start_goal.start_x + b, p.start_goal.start_y, p.start_goal.z};
  s.goal = {p.start_goal.goal_x + b, p.start_goal.goal_y, p.start_goal.z};
  s.parameters["derived.start_goal_offset"] = b;
  s.has_start_goal = true;
  if (!s.bounds.contains(s.start) || !s.bounds.contains(s.goal))
    throw std::invalid_argument("cave: start or goal outside the bounds");

  const double h = p.voxel;
  collision::VoxelMap vm(s.bounds.min, h, std::max(1L, std::lround(p.width / h)),
                         std::max(1L, std::lround(p.length / h)), std::max(1L, std::lround(p.height / h)));
  const Grid g(vm.nx(), vm.ny(), vm.nz());

  // Noise at the voxel centres, thresholded at the (1 - fill) quantile.
  const PerlinNoise noise(seed);
  const double inv_f = 1.0 / p.feature_size;
  std::vector<float> value(static_cast<std::size_t>(g.size()));
  for (long k = 0; k < g.nz(); ++k)
    for (long j = 0; j < g.ny(); ++j)
      for (long i = 0; i < g.nx(); ++i) {
        const Eigen::Vector3d c = vm.center(i, j, k) * inv_f;
        value[static_cast<std::size_t>(g.index(i, j, k))] =
            static_cast<float>(noise.fractal(c.x(), c.y(), c.z(), p.octaves, p.persistence));
      }
  const auto n_occ = static_cast<std::size_t>(std::floor(p.fill * static_cast<double>(value.size())));
  if (n_occ > 0) {
    std::vector<float> sorted = value;
    const std::size_t cut = sorted.size() - n_occ;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(cut), sorted.end());
    const float threshold = sorted[cut];
    for (long k = 0; k < g.nz(); ++k)
      for (long j = 0; j < g.ny(); ++j)
        for (long i = 0; i < g.nx(); ++i)
          if (value[static_cast<std::size_t>(g.index(i, j, k))] >= threshold) vm.set(i, j, k);
  }
  value = {};
  s.parameters["derived.occupied_voxels"] = static_cast<double>(vm.count());

  // Carve every possible start and goal free (zones along the b range).
  long carved = 0;
  const double keep = p.start_goal.clear_radius + p.robot_radius + 2.0 * h;
  for (const auto& z : detail::startGoalZones(p.start_goal)) {
    const int n = std::max(1, static_cast<int>(std::ceil((z.b - z.a).norm() / h)));
    for (int i = 0; i <= n; ++i) carved += clearBall(vm, z.a + (z.b - z.a) * (double(i) / n), keep);
  }

  // Connect start and goal for the sphere.
  const Index from = cellOf(vm, g, s.start), to = cellOf(vm, g, s.goal);
  std::vector<std::uint8_t> free = freeCells(vm, p.robot_radius);
  int tunnels = 0;
  if (!connected(g, free, from, to)) {
    ++tunnels;
    const double radius = p.robot_radius + 0.5 * std::sqrt(3.0) * h + 2.0 * h;
    for (const Index c : cheapestPath(g, free, from, to)) {
      if (free[static_cast<std::size_t>(c)]) continue;
      Index i, j, k;
      g.cell(c, i, j, k);
      carved += clearBall(vm, vm.center(i, j, k), radius);
    }
    free = freeCells(vm, p.robot_radius);
    if (!connected(g, free, from, to)) throw std::logic_error("cave: carving failed to connect start and goal");
  }
  s.parameters["derived.carved_voxels"] = static_cast<double>(carved);
  s.parameters["derived.tunnels"] = tunnels;
  s.obstacles = vm.toBoxes();
  s.parameters["derived.boxes"] = static_cast<double>(s.obstacles.size());
  detail::requireFreeStartGoal(s);
  return s;
}

}  // namespace ompl_kino_ro::scenes
