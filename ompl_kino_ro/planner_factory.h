#pragma once
// The planners `plan --planner NAME` and `bench` construct, by their command-line names: one place
// that builds each (bench's rows and plan's --planner use the same construction). The control
// planners run on the problem's own control space, propagator and jerk-ball control sampler
// (adapters::KinoSetup installs them); the geometric pipelines plan on positions and turn the path
// into a trajectory (planners::GeometricPipeline).

#include <ompl/base/Planner.h>
#include <ompl/control/SpaceInformation.h>
#include <string>
#include <vector>

namespace ompl_kino_ro::cli {

/// krrtstar, kfmtstar, kastar, rrt, sst, kpiece, est, pdst, geometric-rrtstar,
/// geometric-informed-rrtstar, geometric-bitstar.
const std::vector<std::string>& plannerNames();

/// "a, b, ..." of plannerNames(), for messages.
std::string plannerNameList();

/// How a planner is built: `regional_optimization` for krrtstar and kfmtstar, `seed` (> 0) for
/// the planners with their own seed (krrtstar, kfmtstar).
struct PlannerChoice {
  std::string name;
  bool regional_optimization = true;
  unsigned long seed = 0;
};

/// The planner called `choice.name`; a UsageError listing the valid names for an unknown one.
::ompl::base::PlannerPtr makePlanner(const PlannerChoice& choice, const ::ompl::control::SpaceInformationPtr& si);

}  // namespace ompl_kino_ro::cli
