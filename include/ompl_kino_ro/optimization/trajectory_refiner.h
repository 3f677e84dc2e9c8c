#pragma once
// The interface of the back-end refiners (paper "Integrating Fast Regional Optimization into
// Sampling-based Kinodynamic Planning for Multirotor Flight", §III-E and §IV-D, Table II):
// ProposedRefiner, Base1Refiner and Base2Refiner implement it, so a caller (the planner's refine
// step, adapters::RefinerPlanner, the CLI, the benchmarks) holds any of them the same way.
// makeRefiner() builds one by name.

#include <memory>
#include <string>
#include <vector>

#include "ompl_kino_ro/collision/world.h"
#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"
#include "ompl_kino_ro/optimization/refine_result.h"

namespace ompl_kino_ro::optimization {

class TrajectoryRefiner {
 public:
  virtual ~TrajectoryRefiner() = default;
  /// Refines a collision-free front-end trajectory; on failure the result holds the input
  /// unchanged and success = false. Thread-safe (const, no shared scratch).
  virtual RefineResult refine(const core::PiecewiseTrajectory& front_end) const = 0;
  /// The name in reports and benchmark logs ("Proposed", "Base1", "Base1_ref", "Base2").
  virtual std::string name() const = 0;
};

/// The names makeRefiner() accepts: "proposed", "base1", "base1_ref" (Base 1 with the identity
/// weight at the end of its sweep, as the paper's table counts it), "base2".
const std::vector<std::string>& refinerNames();

/// The refiner called `name` (see refinerNames()) with its default options. Throws
/// std::invalid_argument for an unknown name (the message lists the valid ones), a null world,
/// invalid limits or rho <= 0.
std::unique_ptr<TrajectoryRefiner> makeRefiner(const std::string& name, std::shared_ptr<const collision::World> world,
                                               const dynamics::DynamicLimits& limits, double rho);

}  // namespace ompl_kino_ro::optimization
