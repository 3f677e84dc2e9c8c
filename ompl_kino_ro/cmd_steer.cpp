// `ompl_kino_ro steer`: the optimal-time BVP between two states, with its exact maxima.
#include <cstdio>
#include <iostream>

#include "command.h"
#include "ompl_kino_ro/dynamics/bvp_steer.h"
#include "ompl_kino_ro/dynamics/derivative_limits.h"
#include "ompl_kino_ro/dynamics/time_enlargement.h"

namespace ompl_kino_ro::cli {
namespace {

Eigen::Vector3d triple(const Args& a, const std::string& key, const Eigen::Vector3d& fallback) {
  if (!a.has(key)) return fallback;
  const auto t = a.getTriple(key);
  return {t[0], t[1], t[2]};
}

int runSteer(const Args& a) {
  a.rejectUnknown({"from", "to", "from-vel", "to-vel", "from-acc", "to-acc", "rho", "variant", "samples"});
  dynamics::KinoState from(triple(a, "from", {0, 0, 1}), triple(a, "from-vel", {0, 0, 0}),
                           triple(a, "from-acc", {0, 0, 0}));
  dynamics::KinoState to(triple(a, "to", {10, 5, 2}), triple(a, "to-vel", {2, 0, 0}), triple(a, "to-acc", {0, 0, 0}));
  dynamics::SteerOptions o;
  o.rho = a.getDouble("rho", dynamics::kDefaultRho);
  if (!(o.rho > 0)) throw UsageError("--rho must be > 0");
  const std::string v = a.get("variant", "full");
  if (v == "full")
    o.variant = dynamics::BoundaryVariant::kFullyConstrained;
  else if (v == "end-acc-free")
    o.variant = dynamics::BoundaryVariant::kEndAccelerationFree;
  else if (v == "start-acc-free")
    o.variant = dynamics::BoundaryVariant::kStartAccelerationFree;
  else
    throw UsageError("--variant must be full, end-acc-free or start-acc-free");
  const long samples = a.getInt("samples", 11);
  if (samples < 2 || samples > 100000) throw UsageError("--samples must be in [2, 100000]");

  const dynamics::SteerResult r = dynamics::steer(from, to, o);
  std::printf("steer (%s): status %s\n", v.c_str(), dynamics::toString(r.status));
  if (!r.ok()) return 0;
  const dynamics::SegmentMaxima m = dynamics::segmentMaxima(r.segment);
  const dynamics::DynamicLimits limits;
  std::printf("  tau* = %.6f s\n  cost J = %.6f (rho = %g), J/rho = %.6f, jerk integral = %.6f m^2/s^5\n", r.duration,
              r.cost, o.rho, r.cost / o.rho, r.jerk_energy);
  std::printf("  max |v| = %.4f m/s, max |a| = %.4f m/s^2, max |j| = %.4f m/s^3  (limits %g / %g / %g: %s)\n",
              m.max_speed, m.max_acc, m.max_jerk, limits.v_max, limits.a_max, limits.j_max,
              dynamics::withinLimits(r.segment, limits) ? "within" : "violated");
  std::printf("  %8s  %26s  %26s  %26s\n", "t [s]", "p [m]", "v [m/s]", "a [m/s^2]");
  for (long k = 0; k < samples; ++k) {
    const double t = r.duration * static_cast<double>(k) / static_cast<double>(samples - 1);
    const auto p = r.segment.position(t), vv = r.segment.velocity(t), aa = r.segment.acceleration(t);
    std::printf("  %8.3f  (%7.3f, %7.3f, %7.3f)  (%7.3f, %7.3f, %7.3f)  (%7.3f, %7.3f, %7.3f)\n", t, p.x(), p.y(),
                p.z(), vv.x(), vv.y(), vv.z(), aa.x(), aa.y(), aa.z());
  }
  return 0;
}

const Registrar kRegistrar{{"steer", "optimal-time BVP between two states: tau*, cost, maxima, samples", {}, runSteer}};

}  // namespace
}  // namespace ompl_kino_ro::cli
