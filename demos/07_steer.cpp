// 01: the optimal-time steer between two states of the triple integrator (paper §III-A).
// The two-point BVP of J = ∫(ρ + ½|j|²)dt in closed form: optimal duration τ*, cost, the quintic,
// and its exact maxima of |v|, |a|, |j|.
#include <cstdio>

#include "ompl_kino_ro/dynamics/bvp_steer.h"
#include "ompl_kino_ro/dynamics/derivative_limits.h"

int main() {
  using namespace ompl_kino_ro::dynamics;
  const KinoState from({0, 0, 1}, {0, 0, 0}, {0, 0, 0});  // p (m), v (m/s), a (m/s²)
  const KinoState to({10, 5, 2}, {2, 0, 0}, {0, 0, 0});
  SteerOptions options;
  options.rho = 50.0;  // time weight; J/ρ is the paper's "cost/100"
  const SteerResult r = steer(from, to, options);
  if (!r.ok()) return 1;
  const SegmentMaxima m = segmentMaxima(r.segment);
  std::printf("tau* = %.4f s, J = %.3f, J/rho = %.4f, jerk integral = %.3f\n", r.duration, r.cost, r.cost / options.rho,
              r.jerk_energy);
  std::printf("max |v| = %.3f m/s, |a| = %.3f m/s^2, |j| = %.3f m/s^3 (within 7/5/15: %s)\n", m.max_speed, m.max_acc,
              m.max_jerk, withinLimits(r.segment, DynamicLimits{}) ? "yes" : "no");
  const auto end = stateAt(r.segment, r.duration);
  std::printf("end p = (%.4f, %.4f, %.4f), v = (%.4f, %.4f, %.4f)\n", end.p.x(), end.p.y(), end.p.z(), end.v.x(),
              end.v.y(), end.v.z());
  return (end.p - to.p).norm() < 1e-6 ? 0 : 1;
}
