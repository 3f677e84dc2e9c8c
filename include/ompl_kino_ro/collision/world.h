#pragma once
// The world model: axis-aligned scene bounds, obstacles, and a spherical robot of radius r.
// A position p is free iff the sphere of radius r at p touches no obstacle and p lies inside the
// bounds. FCL geometry is the ground truth (exact queries); a grid / distance field built once
// per world answers fast, falling back to the exact query wherever it cannot decide, so the fast
// answers equal the exact ones. Units: m. Frame: world.
//
// FCL stays behind this interface (pimpl): no FCL header is included here.

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace ompl_kino_ro::collision {

struct Bounds {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  bool contains(const Eigen::Vector3d& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
  Eigen::Vector3d size() const { return max - min; }
};

/// One obstacle primitive (the scene JSON's `obstacles`, docs/scene-format.md).
struct Obstacle {
  enum class Type { kBox, kCylinder, kSphere };
  Type type = Type::kBox;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< box: full edge lengths (m)
  double yaw = 0.0;                                ///< box: rotation about +z (rad)
  double radius = 0.0;                             ///< cylinder, sphere (m)
  double height = 0.0;                             ///< cylinder: length along +z (m)

  static Obstacle box(const Eigen::Vector3d& center, const Eigen::Vector3d& size, double yaw = 0.0);
  static Obstacle cylinder(const Eigen::Vector3d& center, double radius, double height);
  static Obstacle sphere(const Eigen::Vector3d& center, double radius);
};

struct WorldOptions {
  double robot_radius = 0.3;  ///< m
  double resolution = 0.1;    ///< m, of the fast grid / distance field
  /// Cell budget of the fast grid (2 bytes per cell, plus 2 more while building). If the
  /// padded bounds at `resolution` need more cells, the grid is built at the coarsest-needed
  /// larger resolution instead (resolution() reports it). Answers stay exact; only the share
  /// of queries that need the exact fallback grows. A request above 1000 x this budget is
  /// rejected as absurd (std::invalid_argument).
  std::size_t max_grid_cells = 30'000'000;
  /// Range (m) of the per-block candidate lists: clearance() is analytic when the nearest
  /// obstacle is closer than this, and falls back to FCL's distance beyond it.
  double candidate_range = 1.0;

  /// Throws std::invalid_argument naming the first option out of range: robot_radius in [0, 1000] m,
  /// resolution in [0.001, 1000] m, max_grid_cells >= 1, candidate_range finite and >= 0.
  void validate() const;
};

/// Geometry of the fast grid: cell (i, j, k) covers origin + h [i, i+1) x [j, j+1) x [k, k+1).
struct GridInfo {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< m, = bounds.min - padding
  double resolution = 0.0;                           ///< m
  int nx = 0, ny = 0, nz = 0;                        ///< cells per axis
  double padding = 0.0;                              ///< m the grid extends beyond each bounds face
};

/// A closed half-space {y : normal · y <= offset} (|normal| = 1) that contains one obstacle.
struct ObstacleHalfSpace {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();
  double offset = 0.0;  ///< m
};

class World {
 public:
  /// Builds FCL geometry and the fast grid. Throws std::invalid_argument on bad input
  /// (empty or inverted bounds, non-finite values, negative sizes, absurd grid size).
  World(const Bounds& bounds, std::vector<Obstacle> obstacles, const WorldOptions& options = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const Bounds& bounds() const;
  const std::vector<Obstacle>& obstacles() const;
  double robotRadius() const;
  /// Resolution (m) of the grid actually built (= options.resolution unless the cell budget
  /// forced a coarser grid).
  double resolution() const;
  const GridInfo& grid() const;
  /// Bytes held by the fast path (grid + candidate lists), not counting FCL's objects.
  std::size_t fastPathBytes() const;

  /// Fast and exact: same answer as isFreeExact() on every input.
  bool isFree(const Eigen::Vector3d& p) const;
  /// Ground truth: bounds test plus FCL sphere-vs-obstacles collision.
  bool isFreeExact(const Eigen::Vector3d& p) const;

  /// Distance (m) from the robot sphere's surface at p to the nearest obstacle surface
  /// (= distance from p to the nearest obstacle minus r). <= 0 in collision. Bounds are not
  /// obstacles here. Fast, and equal to clearanceExact() to 1e-6 m.
  double clearance(const Eigen::Vector3d& p) const;
  double clearanceExact(const Eigen::Vector3d& p) const;

  /// A lower bound on clearance(p) that costs one grid lookup: D(x_c) - |p - x_c| - r with D
  /// the cell centre's stored distance. Near obstacles (within r + 2 cells) it is conservative by
  /// at most one cell diagonal plus 1 mm; farther away, where D comes from the EDT, by up to
  /// about two more half diagonals. Outside the grid it is clearance(p). Used to certify step
  /// lengths along trajectories.
  double clearanceLowerBound(const Eigen::Vector3d& p) const;

  /// clearance(p) and its gradient with respect to p (unit vector from the nearest obstacle
  /// point towards p; zero where p is inside an obstacle or there are no obstacles).
  double clearance(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const;

  /// One half-space per obstacle that comes within `radius` (m) of p: its plane passes through the
  /// obstacle's point nearest to p with the normal towards p, and contains the obstacle (the
  /// obstacles are convex; the offset is the obstacle's support value, rounded outward). Every
  /// obstacle not listed is farther than `radius` from p. Replaces `out`. Returns false (no
  /// verdict) if p lies inside an obstacle or its grid cell, or if `radius` exceeds
  /// halfSpaceRange().
  bool obstacleHalfSpaces(const Eigen::Vector3d& p, double radius, std::vector<ObstacleHalfSpace>& out) const;
  /// The largest radius (m) obstacleHalfSpaces() answers for (the candidate lists' range).
  double halfSpaceRange() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ompl_kino_ro::collision
