#pragma once
// Internal: a free-segment certificate that does not shrink with the clearance near an obstacle.
//
// On a part [u, w] of a segment (normalized time τ), the curve lies in the convex hull of its six
// Bernstein control points b_j, hence in the ball B(x, ρ) around x = q((u + w) / 2) with
// ρ = max_j |b_j - x|. An obstacle farther than ρ + r from x cannot touch the robot on the part.
// Each nearer obstacle O lies in a half-space n · y <= h (World::obstacleHalfSpaces, the plane
// through O's point nearest to x); n · q(τ) is a polynomial whose Bernstein coefficients are
// n · b_j, so min_j n · b_j - h > r means the robot clears O on the whole part. A part where the
// clearance lower bound at x already exceeds ρ needs no plane. Parts that fail are halved (the
// control points converge to the curve quadratically) until a budget of parts is spent: then there
// is no verdict. Every test keeps kMarginM in hand, so a certified segment is truly free.
//
// Each certified part also yields a lower bound L on the clearance of every curve within L of it
// (pointwise, at the same τ): the ball's clearance bound less ρ, or the smallest plane slack and
// the reach kept beyond the ball (obstacles farther than x's reach ρ + r + e are at least e away).
// IncrementalChecker remembers these like a march's bounds.

#include <vector>

#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/core/piecewise_trajectory.h"

namespace ompl_kino_ro::collision::detail {

class HalfSpaceCertificate {
 public:
  /// Kept in hand (m) by every test: covers the closed forms' agreement with FCL's distances.
  static constexpr double kMarginM = 1e-5;
  /// Parts examined per segment before giving up (no verdict).
  static constexpr int kMaxParts = 64;
  /// e (m): obstacles up to this far beyond a part's ball get a plane too, so that its bound does
  /// not vanish (reach ρ + r + e, capped by World::halfSpaceRange()).
  static constexpr double kReachSlackM = 0.05;

  /// A certified part [tau_a, tau_b] and its bound (m, > 0, kMarginM already taken off).
  struct Part {
    double tau_a, tau_b, bound;
  };

  /// `scratch` holds the half-spaces of one part at a time (reused across calls to save allocations).
  HalfSpaceCertificate(const World& world, std::vector<ObstacleHalfSpace>& scratch) : world_(world), planes_(scratch) {}

  /// True if no point of the segment collides with an obstacle (the bounds are not checked).
  /// False is no verdict. Non-finite input gives false.
  /// With `parts`, a certified segment's parts (covering [0, 1]) replace its content.
  bool certifiesFree(const core::PolySegment& s, std::vector<Part>* parts = nullptr);

 private:
  const World& world_;
  std::vector<ObstacleHalfSpace>& planes_;
};

}  // namespace ompl_kino_ro::collision::detail
