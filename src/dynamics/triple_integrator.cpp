#include "ompl_kino_ro/dynamics/triple_integrator.h"

namespace ompl_kino_ro::dynamics {

bool statesClose(const KinoState& x, const KinoState& y, double tolerance) {
  return (x.p - y.p).norm() <= tolerance && (x.v - y.v).norm() <= tolerance && (x.a - y.a).norm() <= tolerance;
}

KinoState propagate(const KinoState& x, const Eigen::Vector3d& j, double dt) {
  // Exact solution of p''' = j (constant): Taylor series terminates at dt³.
  const double dt2 = dt * dt, dt3 = dt2 * dt;
  KinoState r;
  r.p = x.p + x.v * dt + x.a * (0.5 * dt2) + j * (dt3 / 6.0);
  r.v = x.v + x.a * dt + j * (0.5 * dt2);
  r.a = x.a + j * dt;
  return r;
}

core::PolySegment constantJerkSegment(const KinoState& x, const Eigen::Vector3d& j, double dt) {
  core::PolySegment s;
  s.duration = dt;
  s.coeffs.col(0) = x.p;
  s.coeffs.col(1) = x.v;
  s.coeffs.col(2) = 0.5 * x.a;
  s.coeffs.col(3) = j / 6.0;
  return s;
}

KinoState stateAt(const core::PolySegment& s, double t) { return {s.position(t), s.velocity(t), s.acceleration(t)}; }

}  // namespace ompl_kino_ro::dynamics
