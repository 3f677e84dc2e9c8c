#pragma once
// The world model: axis-aligned scene bounds, obstacles, and a spherical robot of radius r.
// A position p is free iff the sphere of radius r at p touches no obstacle and p lies inside the
// bounds. FCL geometry is the ground truth (exact queries); a grid / distance field built once
// per world answers fast, falling back to the exact query wherever it cannot decide, so the fast
// answers equal the exact ones. Units: m. Frame: world.
//
// FCL stays behind this interface (pimpl): no FCL header is included here.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace ompl_kino_ro::world {

struct Bounds {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  bool contains(const Eigen::Vector3d& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
  Eigen::Vector3d size() const { return max - min; }
};

/// One obstacle primitive (CONTRACT.md scene JSON).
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
  double resolution() const;

  /// Fast and exact: same answer as isFreeExact() on every input.
  bool isFree(const Eigen::Vector3d& p) const;
  /// Ground truth: bounds test plus FCL sphere-vs-obstacles collision.
  bool isFreeExact(const Eigen::Vector3d& p) const;

  /// Distance (m) from the robot sphere's surface at p to the nearest obstacle surface
  /// (= distance from p to the nearest obstacle minus r). <= 0 in collision. Bounds are not
  /// obstacles here. Fast, and equal to clearanceExact() to 1e-6 m.
  double clearance(const Eigen::Vector3d& p) const;
  double clearanceExact(const Eigen::Vector3d& p) const;

  /// A lower bound on clearance(p) that costs one grid lookup (may be conservative by up to
  /// one cell diagonal). Used to certify step lengths along trajectories.
  double clearanceLowerBound(const Eigen::Vector3d& p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ompl_kino_ro::world
