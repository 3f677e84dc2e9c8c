#include "ompl_kino_ro/adapters/trajectory_path.h"

#include <ompl/control/SpaceInformation.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <Eigen/LU>
#include <cmath>
#include <ostream>
#include <stdexcept>

#include "ompl_kino_ro/adapters/time_jerk_objective.h"
#include "ompl_kino_ro/adapters/triple_integrator_state_space.h"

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

// State feedback u = ū + K (x_ref - x) per axis, K by Ackermann's formula for the discrete triple
// integrator x+ = A x + B u (A = [1 dt dt²/2; 0 1 dt; 0 0 1], B = [dt³/6; dt²/2; dt]) with all
// three closed-loop poles at z = kPole: the re-propagated states track the exact trajectory
// instead of drifting (open-loop step averaging drifts by ~4e-4 m over 5 s).
constexpr double kPole = 0.3;

Eigen::RowVector3d feedbackGain(double dt) {
  Eigen::Matrix3d A;
  A << 1, dt, dt * dt / 2, 0, 1, dt, 0, 0, 1;
  const Eigen::Vector3d B(dt * dt * dt / 6, dt * dt / 2, dt);
  Eigen::Matrix3d C;
  C << B, A * B, A * A * B;
  const Eigen::Matrix3d M = A - kPole * Eigen::Matrix3d::Identity();
  return Eigen::RowVector3d(0, 0, 1) * C.inverse() * (M * M * M);
}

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
  const Eigen::RowVector3d K = feedbackGain(dt);

  ob::State* x = si->allocState();
  fromKinoState(referenceState(trajectory_, 0.0), x);
  states_.push_back(x);
  dynamics::KinoState ref = referenceState(trajectory_, 0.0);
  for (std::size_t k = 0; k < steps; ++k) {
    const dynamics::KinoState next_ref = referenceState(trajectory_, static_cast<double>(k + 1) * dt);
    const dynamics::KinoState cur = toKinoState(x);
    const Eigen::Vector3d u =
        (next_ref.a - ref.a) / dt + K(0) * (ref.p - cur.p) + K(1) * (ref.v - cur.v) + K(2) * (ref.a - cur.a);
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
  return ob::Cost(dynamics::trajectoryCost(trajectory_, rho_));
}

double TrajectoryPath::length() const { return trajectory_.duration(); }

void TrajectoryPath::print(std::ostream& out) const {
  out << "TrajectoryPath: " << trajectory_.size() << " exact segments, duration " << trajectory_.duration()
      << " s, J = " << dynamics::trajectoryCost(trajectory_, rho_) << " (rho = " << rho_ << ")\n";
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
