// Helpers shared by the scene generators: start/goal zones, the free start/goal check, walls.
#include "scene_support.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "scene_rng.h"

namespace ompl_kino_ro::scenes::detail {

double zoneDistance(const collision::detail::Primitive& prim, const Zone& zone) {
  constexpr double kSpacing = 0.02;
  const double len = (zone.b - zone.a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(len / kSpacing)));
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i) best = std::min(best, prim.distance(zone.a + (zone.b - zone.a) * (double(i) / n)));
  return best - 0.5 * len / n;
}

std::vector<Zone> startGoalZones(const StartGoalParams& p) {
  const Eigen::Vector3d dx(p.offset_range, 0.0, 0.0);
  const Eigen::Vector3d s(p.start_x, p.start_y, p.z), g(p.goal_x, p.goal_y, p.z);
  return {{s - dx, s + dx}, {g - dx, g + dx}};
}

void requireFreeStartGoal(const Scene& s) {
  for (const auto& [name, p] : {std::pair<const char*, Eigen::Vector3d>{"start", s.start}, {"goal", s.goal}}) {
    if (!s.bounds.contains(p)) throw std::invalid_argument(std::string(name) + " lies outside the scene bounds");
    for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
      const collision::detail::Primitive prim = collision::detail::compilePrimitive(s.obstacles[i]);
      if (prim.squaredDistance(p) <= s.robot_radius * s.robot_radius) {
        std::ostringstream m;
        m << name << " (" << p.x() << ", " << p.y() << ", " << p.z() << ") collides with obstacle " << i;
        throw std::invalid_argument(m.str());
      }
    }
  }
}

std::vector<collision::Obstacle> wallWithGaps(SceneRng& rng, double y, double thickness, double x0, double x1, int gaps,
                                              double gap_width, double z0, double z1, double overrun) {
  const double solid = (x1 - x0) - gaps * gap_width;
  if (!(solid > 0.0)) throw std::invalid_argument("the gaps are wider than the wall");
  const double min_len = solid / (gaps + 1) / 6.0, allo = solid * 5.0 / 6.0;
  std::vector<double> r(static_cast<std::size_t>(gaps) + 1);
  double sum = 0.0;
  for (double& v : r) {
    v = -std::log(1.0 - rng.uniform());  // Exp(1); normalised below => Dirichlet(1, ..., 1)
    sum += v;
  }
  std::vector<collision::Obstacle> out;
  double x = x0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const double len = min_len + allo * r[i] / sum;
    double a = x, b = x + len;
    if (i == 0) a -= overrun;
    if (i + 1 == r.size()) b = x1 + overrun;  // absorb rounding: the last block ends at x1
    out.push_back(collision::Obstacle::box({0.5 * (a + b), y, 0.5 * (z0 + z1)}, {b - a, thickness, z1 - z0}));
    x += len + gap_width;
  }
  return out;
}

Scene sceneFrame(const std::string& name, unsigned long seed, double w, double l, double h, double r, double res,
                 bool floor_ceiling) {
  Scene s;
  s.name = s.generator = name;
  s.seed = seed;
  s.robot_radius = r;
  s.resolution = res;
  s.bounds = collision::Bounds{{-0.5 * w, -0.5 * l, 0.0}, {0.5 * w, 0.5 * l, h}};
  s.has_start_goal = true;
  if (floor_ceiling) {
    // 1 m slabs just outside the bounds, 1 m wider on every side.
    s.obstacles.push_back(collision::Obstacle::box({0.0, 0.0, -0.5}, {w + 2.0, l + 2.0, 1.0}));
    s.obstacles.push_back(collision::Obstacle::box({0.0, 0.0, h + 0.5}, {w + 2.0, l + 2.0, 1.0}));
  }
  return s;
}

}  // namespace ompl_kino_ro::scenes::detail
