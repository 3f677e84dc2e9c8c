#pragma once
// Seeded random inputs shared by the optimization tests and the micro benchmark.

#include <random>
#include <vector>

#include "ompl_kino_ro/dynamics/bvp_steer.h"
#include "ompl_kino_ro/optimization/spline_qp.h"

namespace okr_test {

inline Eigen::Vector3d uniformVector(std::mt19937& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  return {u(rng), u(rng), u(rng)};
}

inline ompl_kino_ro::dynamics::KinoState randomState(std::mt19937& rng) {
  return {uniformVector(rng, -10, 10), uniformVector(rng, -4, 4), uniformVector(rng, -4, 4)};
}

/// A continuous m-piece reference: random junction states joined by minimum-jerk quintics.
inline std::vector<ompl_kino_ro::core::PolySegment> randomReference(std::mt19937& rng, int m, double t_lo = 0.2,
                                                                    double t_hi = 3.0) {
  std::uniform_real_distribution<double> dur(t_lo, t_hi);
  std::vector<ompl_kino_ro::core::PolySegment> ref;
  ompl_kino_ro::dynamics::KinoState x = randomState(rng);
  for (int k = 0; k < m; ++k) {
    ompl_kino_ro::dynamics::KinoState y = randomState(rng);
    ref.push_back(ompl_kino_ro::dynamics::minimumJerkSegment(
        x, y, dur(rng), ompl_kino_ro::dynamics::BoundaryVariant::kFullyConstrained));
    x = y;
  }
  return ref;
}

/// A random problem: reference, weights, boundary states, attracting points (and optionally fixed
/// junction positions), configured on `qp`.
inline void randomProblem(std::mt19937& rng, int m, ompl_kino_ro::optimization::SplineQP& qp,
                          bool with_fixed_positions = false) {
  using namespace ompl_kino_ro;
  qp.reset(randomReference(rng, m));
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  optimization::QPWeights w;
  w.smooth = 0.05 + 5.0 * u01(rng);
  w.resemblance = 1.0 + 99.0 * u01(rng);
  w.collision = 500.0 * u01(rng);
  qp.setWeights(w);
  if (u01(rng) < 0.7) qp.setStartState(randomState(rng));
  if (u01(rng) < 0.7) qp.setEndState(randomState(rng));
  std::uniform_int_distribution<int> piece(0, m - 1), count(0, 2 * m);
  const int n_ap = count(rng);
  for (int i = 0; i < n_ap; ++i) {
    optimization::AttractingPoint ap;
    ap.piece = piece(rng);
    const double T = qp.durations()[static_cast<std::size_t>(ap.piece)];
    const double a = u01(rng) * T, b = u01(rng) * T;
    ap.t_begin = std::min(a, b);
    ap.t_end = std::max(a, b) + 1e-3;
    ap.position =
        qp.referencePiece(ap.piece).position(0.5 * (ap.t_begin + std::min(T, ap.t_end))) + uniformVector(rng, -2, 2);
    qp.addAttractingPoint(ap);
  }
  if (with_fixed_positions)
    for (int i = 1; i < m; ++i)
      if (u01(rng) < 0.5) qp.fixJunctionPosition(i, qp.junctionState(i).p + uniformVector(rng, -0.5, 0.5));
}

}  // namespace okr_test
