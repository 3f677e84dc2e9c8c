// makeRefiner(): the back-end refiners by name.
#include <stdexcept>

#include "ompl_kino_ro/optimization/base1_homotopy.h"
#include "ompl_kino_ro/optimization/base2_fixed_waypoints.h"
#include "ompl_kino_ro/optimization/proposed_refiner.h"
#include "ompl_kino_ro/optimization/trajectory_refiner.h"

namespace ompl_kino_ro::optimization {

const std::vector<std::string>& refinerNames() {
  static const std::vector<std::string> names = {"proposed", "base1", "base1_ref", "base2"};
  return names;
}

std::unique_ptr<TrajectoryRefiner> makeRefiner(const std::string& name, std::shared_ptr<const collision::World> world,
                                               const dynamics::DynamicLimits& limits, double rho) {
  if (name == "proposed") return std::make_unique<ProposedRefiner>(std::move(world), limits, rho);
  if (name == "base1") return std::make_unique<Base1Refiner>(std::move(world), limits, rho);
  if (name == "base1_ref") {
    Base1Options reference_sweep;
    reference_sweep.include_identity = true;
    return std::make_unique<Base1Refiner>(std::move(world), limits, rho, reference_sweep);
  }
  if (name == "base2") return std::make_unique<Base2Refiner>(std::move(world), limits, rho);
  std::string valid;
  for (const std::string& n : refinerNames()) valid += (valid.empty() ? "" : ", ") + n;
  throw std::invalid_argument("makeRefiner: unknown refiner \"" + name + "\" (valid: " + valid + ")");
}

}  // namespace ompl_kino_ro::optimization
