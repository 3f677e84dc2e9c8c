#pragma once
// A yaw given as a function of time, the fourth flat output: pieces of polynomials in ascending
// powers of each piece's local time, played back to back (like core::PiecewiseTrajectory for the
// position). `fly` reads it from the optional "yaw" array of each trajectory segment
// (docs/result-format.md). Units: s, rad, rad/s, rad/s².

#include <vector>

#include "ompl_kino_ro/core/polynomial.h"

namespace ompl_kino_ro::sim {

struct YawSegment {
  double duration_s = 0.0;
  core::Polynomial yaw_rad;  ///< ψ(τ) for the local time τ ∈ [0, duration_s]
};

/// ψ and its first two derivatives at one instant.
struct YawSample {
  double yaw_rad = 0.0;
  double rate_radps = 0.0;
  double acceleration_radps2 = 0.0;
};

class YawProfile {
 public:
  YawProfile() = default;
  /// Throws std::invalid_argument for a non-finite coefficient or a non-positive or non-finite
  /// duration (naming the piece).
  explicit YawProfile(std::vector<YawSegment> segments);

  bool empty() const { return segments_.empty(); }
  const std::vector<YawSegment>& segments() const { return segments_; }
  double duration() const;

  /// ψ, ψ̇, ψ̈ at t (s). Before 0: the start yaw at rest; after the end: the final yaw at rest (the
  /// reference hovers there). Throws std::logic_error on an empty profile.
  YawSample at(double t_s) const;

 private:
  std::vector<YawSegment> segments_;
};

}  // namespace ompl_kino_ro::sim
