#include "ompl_kino_ro/adapters/triple_integrator_state_space.h"

#include <ompl/base/spaces/RealVectorStateProjections.h>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ompl_kino_ro::adapters {

namespace ob = ::ompl::base;

TripleIntegratorStateSpace::TripleIntegratorStateSpace() : TripleIntegratorStateSpace(Weights{}) {}

TripleIntegratorStateSpace::TripleIntegratorStateSpace(const Weights& weights)
    : ob::RealVectorStateSpace(9), weights_(weights) {
  if (!(weights.velocity > 0 && weights.acceleration > 0 && std::isfinite(weights.velocity) &&
        std::isfinite(weights.acceleration)))
    throw std::invalid_argument("TripleIntegratorStateSpace: metric weights must be finite and > 0");
  setName("TripleIntegrator" + getName());
  static const char* kNames[9] = {"x", "y", "z", "vx", "vy", "vz", "ax", "ay", "az"};
  for (unsigned i = 0; i < 9; ++i) setDimensionName(i, kNames[i]);
}

void TripleIntegratorStateSpace::setBounds(const collision::Bounds& bounds, const dynamics::DynamicLimits& limits) {
  if (!(bounds.min.allFinite() && bounds.max.allFinite() && (bounds.max.array() > bounds.min.array()).all()))
    throw std::invalid_argument("TripleIntegratorStateSpace: position bounds must be finite with max > min");
  if (!limits.isValid()) throw std::invalid_argument("TripleIntegratorStateSpace: invalid dynamic limits");
  ob::RealVectorBounds b(9);
  for (int k = 0; k < 3; ++k) {
    b.setLow(k, bounds.min[k]);
    b.setHigh(k, bounds.max[k]);
    b.setLow(3 + k, -limits.v_max);
    b.setHigh(3 + k, limits.v_max);
    b.setLow(6 + k, -limits.a_max);
    b.setHigh(6 + k, limits.a_max);
  }
  ob::RealVectorStateSpace::setBounds(b);
}

double TripleIntegratorStateSpace::distance(const ob::State* a, const ob::State* b) const {
  const double* x = a->as<StateType>()->values;
  const double* y = b->as<StateType>()->values;
  double dp = 0, dv = 0, da = 0;
  for (int k = 0; k < 3; ++k) {
    dp += (x[k] - y[k]) * (x[k] - y[k]);
    dv += (x[3 + k] - y[3 + k]) * (x[3 + k] - y[3 + k]);
    da += (x[6 + k] - y[6 + k]) * (x[6 + k] - y[6 + k]);
  }
  return std::sqrt(dp + weights_.velocity * dv + weights_.acceleration * da);
}

double TripleIntegratorStateSpace::getMaximumExtent() const {
  // The diameter of the box under the same weighted metric as distance().
  double dp = 0, dv = 0, da = 0;
  for (int k = 0; k < 3; ++k) {
    const auto e = [&](int i) { return bounds_.high[i] - bounds_.low[i]; };
    dp += e(k) * e(k);
    dv += e(3 + k) * e(3 + k);
    da += e(6 + k) * e(6 + k);
  }
  return std::sqrt(dp + weights_.velocity * dv + weights_.acceleration * da);
}

void TripleIntegratorStateSpace::registerProjections() {
  double smallest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) smallest = std::min(smallest, bounds_.high[k] - bounds_.low[k]);
  const double cell = std::isfinite(smallest) && smallest > 0 ? std::max(0.25, smallest / 20.0) : 1.0;
  registerDefaultProjection(std::make_shared<ob::RealVectorOrthogonalProjectionEvaluator>(
      this, std::vector<double>{cell, cell, cell}, std::vector<unsigned>{0, 1, 2}));
}

dynamics::KinoState toKinoState(const ob::State* s) {
  const double* x = s->as<ob::RealVectorStateSpace::StateType>()->values;
  return {Eigen::Vector3d(x[0], x[1], x[2]), Eigen::Vector3d(x[3], x[4], x[5]), Eigen::Vector3d(x[6], x[7], x[8])};
}

void fromKinoState(const dynamics::KinoState& x, ob::State* s) {
  double* y = s->as<ob::RealVectorStateSpace::StateType>()->values;
  for (int k = 0; k < 3; ++k) {
    y[k] = x.p[k];
    y[3 + k] = x.v[k];
    y[6 + k] = x.a[k];
  }
}

}  // namespace ompl_kino_ro::adapters
