#include "ompl_kino_ro/ompl/trajectory_path.h"

#include <ompl/control/SpaceInformation.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <cmath>
#include <ostream>
#include <stdexcept>

#include "ompl_kino_ro/ompl/time_jerk_objective.h"
#include "ompl_kino_ro/ompl/triple_integrator_state_space.h"

namespace ompl_kino_ro::adapters {

namespace ob = ::ompl::base;
namespace oc = ::ompl::control;

namespace {

// The reference state at global time t: the exact trajectory on [0, T], then zero jerk.
dynamics::KinoState referenceState(const core::PiecewiseTrajectory& traj, double t) {
  const double T = traj.duration();
  if (t <= T) return {traj.position(t), traj.velocity(t), traj.acceleration(t)};
  const double d = t - T;
  const Eigen::Vector3d p = traj.position(T), v = traj.velocity(T), a = traj.acceleration(T);
  return {p + v * d + 0.5 * a * d * d, v + a * d, a};
}

// Feedback gains of u = ū + λ³ e_p + 3λ² e_v + 3λ e_a (triple pole at -λ): the re-propagated
// states track the exact ones instead of drifting. λ dt = 0.1 at dt = 0.02 s, well inside the
// discrete stability region; the corrections are ~1e-6 m/s³ because the errors are tiny.
constexpr double kLambdaDt = 0.1;

}  // namespace

TrajectoryPath::TrajectoryPath(const oc::SpaceInformationPtr& si, core::PiecewiseTrajectory trajectory, double rho)
    : oc::PathControl(si), trajectory_(std::move(trajectory)), rho_(rho) {
  if (trajectory_.empty()) throw std::invalid_argument("TrajectoryPath: empty trajectory");
  for (const auto& s : trajectory_.segments())
    if (!s.isFinite()) throw std::invalid_argument("TrajectoryPath: non-finite segment");
  const double dt = si->getPropagationStepSize();
  if (!(dt > 0)) throw std::invalid_argument("TrajectoryPath: the propagation step size must be > 0 (call setup())");
  const double T = trajectory_.duration();
  const auto steps = static_cast<std::size_t>(std::max(1.0, std::ceil(T / dt - 1e-9)));
  const double lambda = kLambdaDt / dt;
  const double kp = lambda * lambda * lambda, kv = 3 * lambda * lambda, ka = 3 * lambda;

  ob::State* x = si->allocState();
  fromKinoState(referenceState(trajectory_, 0.0), x);
  states_.push_back(x);
  dynamics::KinoState ref = referenceState(trajectory_, 0.0);
  for (std::size_t k = 0; k < steps; ++k) {
    const dynamics::KinoState next_ref = referenceState(trajectory_, static_cast<double>(k + 1) * dt);
    const dynamics::KinoState cur = toKinoState(x);
    const Eigen::Vector3d u =
        (next_ref.a - ref.a) / dt + kp * (ref.p - cur.p) + kv * (ref.v - cur.v) + ka * (ref.a - cur.a);
    oc::Control* c = si->allocControl();
    double* cv = c->as<oc::RealVectorControlSpace::ControlType>()->values;
    for (int i = 0; i < 3; ++i) cv[i] = u[i];
    ob::State* nx = si->allocState();
    si->propagate(x, c, 1, nx);
    controls_.push_back(c);
    controlDurations_.push_back(dt);
    states_.push_back(nx);
    x = nx;
    ref = next_ref;
  }
}

ob::Cost TrajectoryPath::cost(const ob::OptimizationObjectivePtr& opt) const {
  if (auto* tj = dynamic_cast<const TimeJerkObjective*>(opt.get())) return ob::Cost(tj->trajectoryCost(trajectory_));
  return ob::Cost(trajectoryCost(trajectory_, rho_));
}

double TrajectoryPath::length() const { return trajectory_.duration(); }

void TrajectoryPath::print(std::ostream& out) const {
  out << "TrajectoryPath: " << trajectory_.size() << " exact segments, duration " << trajectory_.duration()
      << " s, J = " << trajectoryCost(trajectory_, rho_) << " (rho = " << rho_ << ")\n";
  for (std::size_t i = 0; i < trajectory_.size(); ++i) {
    const auto& s = trajectory_.segments()[i];
    out << "  segment " << i << ": T = " << s.duration << " s, coefficients (ascending; rows x, y, z):\n";
    for (int k = 0; k < 3; ++k) {
      out << "   ";
      for (int j = 0; j < 6; ++j) out << ' ' << s.coeffs(k, j);
      out << '\n';
    }
  }
  oc::PathControl::print(out);
}

core::PiecewiseTrajectory toTrajectory(const oc::PathControl& path) {
  core::PiecewiseTrajectory t;
  for (unsigned i = 0; i < path.getControlCount(); ++i) {
    const double* u = path.getControl(i)->as<oc::RealVectorControlSpace::ControlType>()->values;
    t.append(dynamics::constantJerkSegment(toKinoState(path.getState(i)), Eigen::Vector3d(u[0], u[1], u[2]),
                                           path.getControlDuration(i)));
  }
  return t;
}

}  // namespace ompl_kino_ro::adapters
