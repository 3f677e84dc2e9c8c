// Forest (F.), after the authors' forest (docs/reference.md §10.1): Halton-placed square pillars with a
// random yaw, and elliptic rings as chains of small spheres. Our own generator.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ompl_kino_ro/scenes/scene_generators.h"
#include "scene_params.h"
#include "scene_rng.h"
#include "scene_support.h"

namespace ompl_kino_ro::scenes {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Radical inverse of i in `base` (Halton sequence).
double halton(unsigned long i, unsigned base) {
  double f = 1.0, r = 0.0;
  while (i > 0) {
    f /= base;
    r += f * static_cast<double>(i % base);
    i /= base;
  }
  return r;
}

// Sphere centres along one random ellipse; empty if the ring would come near a start/goal zone.
std::vector<Eigen::Vector3d> drawRing(detail::SceneRng& rng, const ForestParams& p,
                                      const std::vector<detail::Zone>& zones) {
  const double hw = 0.5 * p.width, hf = 0.5 * p.forest_length;
  const Eigen::Vector3d c(rng.uniform(-hw + 1.0, hw - 1.0), rng.uniform(-hf + 1.0, hf - 1.0),
                          rng.uniform(p.ring_z_min, p.ring_z_max));
  const double R = rng.uniform(p.ring_scale_min, p.ring_scale_max);
  const double a = R * rng.uniform(p.ring_axis_min, p.ring_axis_max),
               b = R * rng.uniform(p.ring_axis_min, p.ring_axis_max);
  const double roll = rng.uniform(-kPi, kPi);
  double pitch = rng.uniform(kPi / 4, kPi / 2), yaw = rng.uniform(kPi / 4, kPi / 2);
  if (rng.uniform() < 0.5) pitch = yaw = kPi / 2;  // half the rings stand vertical
  const Eigen::Matrix3d rot =
      (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  // Sphere spacing <= 1.5 radii along the curve (|d/dtheta| <= max(a, b)): a closed tube whose
  // thickness varies between ring_thickness (at the centres) and 0.66 ring_thickness (midway).
  const double rho = 0.5 * p.ring_thickness;
  const int n = std::max(8, static_cast<int>(std::ceil(2 * kPi * std::max(a, b) / (1.5 * rho))));
  const double keep = p.start_goal.clear_radius + p.robot_radius + rho;
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < n; ++i) {
    const double th = 2 * kPi * i / n;
    const Eigen::Vector3d q = c + rot * Eigen::Vector3d(a * std::cos(th), b * std::sin(th), 0.0);
    if (q.z() < -rho || q.z() > p.height + rho) continue;  // only what can touch the flight volume
    for (const auto& z : zones) {
      const Eigen::Vector3d d = z.b - z.a;
      const double s = std::clamp((q - z.a).dot(d) / std::max(1e-12, d.squaredNorm()), 0.0, 1.0);
      if ((z.a + s * d - q).norm() < keep) return {};
    }
    pts.push_back(q);
  }
  return pts;
}

}  // namespace

Scene makeForest(const ForestParams& params, unsigned long seed) {
  ForestParams p = params;
  detail::Bindings bs = detail::bind(p);
  detail::checkRanges(bs, "forest");
  if (p.pillar_side_min > p.pillar_side_max || p.ring_scale_min > p.ring_scale_max ||
      p.ring_axis_min > p.ring_axis_max || p.ring_z_min > p.ring_z_max)
    throw std::invalid_argument("forest: every *_min parameter must be <= its *_max");
  if (p.width <= 2.0 || p.forest_length <= 2.0)
    throw std::invalid_argument("forest: width and forest_length must exceed 2 m");

  Scene s = detail::sceneFrame("forest", seed, p.width, p.length, p.height, p.robot_radius, p.resolution,
                               p.floor_ceiling != 0);
  s.parameters = detail::asMap(bs);
  detail::SceneRng rng_sg(seed, 1), rng_rings(seed, 2), rng_pillars(seed, 3);
  const double b = rng_sg.uniform(-p.start_goal.offset_range, p.start_goal.offset_range);
  s.start = {p.start_goal.start_x + b, p.start_goal.start_y, p.start_goal.z};
  s.goal = {p.start_goal.goal_x + b, p.start_goal.goal_y, p.start_goal.z};
  s.parameters["derived.start_goal_offset"] = b;
  s.has_start_goal = true;
  const auto zones = detail::startGoalZones(p.start_goal);

  // Rings first: pillars keep away from them (as the authors' generator does).
  std::vector<Eigen::Vector3d> ring_points;
  for (int i = 0; i < p.rings; ++i) {
    for (int attempt = 0; attempt < 100; ++attempt) {
      const auto pts = drawRing(rng_rings, p, zones);
      if (pts.empty()) continue;
      for (const auto& q : pts) s.obstacles.push_back(collision::Obstacle::sphere(q, 0.5 * p.ring_thickness));
      ring_points.insert(ring_points.end(), pts.begin(), pts.end());
      break;
    }
  }

  // Pillars: Halton (bases 2, 3) with a seeded Cranley-Patterson shift, through the full height
  // and 1 m beyond (2.5-D).
  const double sx = rng_pillars.uniform(), sy = rng_pillars.uniform();
  const double hw = 0.5 * p.width, hf = 0.5 * p.forest_length;
  const double pillar_keep = std::max(p.pillar_clearance, p.start_goal.clear_radius) + p.robot_radius;
  int placed = 0;
  for (unsigned long idx = 1; placed < p.pillars && idx <= 100ul * static_cast<unsigned long>(p.pillars + 1); ++idx) {
    const double hx = std::fmod(halton(idx, 2) + sx, 1.0), hy = std::fmod(halton(idx, 3) + sy, 1.0);
    const double side = rng_pillars.uniform(p.pillar_side_min, p.pillar_side_max);
    const double yaw = rng_pillars.uniform(-kPi, kPi);
    const collision::Obstacle pillar = collision::Obstacle::box(
        {-hw + p.width * hx, -hf + p.forest_length * hy, 0.5 * p.height}, {side, side, p.height + 2.0}, yaw);
    const collision::detail::Primitive prim = collision::detail::compilePrimitive(pillar);
    bool ok = true;
    for (const auto& z : zones) ok = ok && detail::zoneDistance(prim, z) > pillar_keep;
    for (std::size_t i = 0; ok && i < ring_points.size(); ++i) ok = prim.distance(ring_points[i]) > p.ring_pillar_gap;
    if (!ok) continue;
    s.obstacles.push_back(pillar);
    ++placed;
  }
  s.parameters["derived.pillars_placed"] = placed;
  detail::requireFreeStartGoal(s);
  return s;
}

}  // namespace ompl_kino_ro::scenes
