// A separate project that links the installed ompl_kino_ro package and uses only its public
// headers: the steer, the state space and setup factory, KinoRRTstar with its parameter table,
// the independent validator, a refiner and the planner-study harness.
#include <cmath>
#include <iostream>
#include <memory>

#include <ompl_kino_ro/adapters/kino_setup.h>
#include <ompl_kino_ro/adapters/planner_study.h>
#include <ompl_kino_ro/adapters/trajectory_path.h>
#include <ompl_kino_ro/dynamics/bvp_steer.h>
#include <ompl_kino_ro/evaluation/trajectory_validator.h>
#include <ompl_kino_ro/optimization/base3_bspline.h>
#include <ompl_kino_ro/optimization/trajectory_refiner.h>
#include <ompl_kino_ro/planners/kino_rrt_star.h>
#include <ompl_kino_ro/scenes/scene_generators.h>

namespace {
int fail(const char* what) {
  std::cout << "consumer: " << what << "\n";
  return 1;
}
}  // namespace

int main() {
  using namespace ompl_kino_ro;
  const dynamics::KinoState a = dynamics::KinoState::atRest({0, 0, 0});
  const dynamics::KinoState b = dynamics::KinoState::atRest({10, 0, 0});
  const dynamics::SteerResult r = dynamics::steer(a, b);
  if (!r.ok() || !(r.duration > 0) || (r.segment.position(r.duration) - b.p).norm() > 1e-9) return fail("steer failed");

  const scenes::Scene scene = scenes::makeScene("forest", 1);
  auto ss = adapters::makeSetup(scene);
  if (ss->tripleIntegratorSpace()->getDimension() != 9) return fail("state space is not 9-D");
  auto planner = std::make_shared<planners::KinoRRTstar>(ss->getSpaceInformation());
  planner->setSeed(1);
  if (planner->params().setParam("ro_pieces", "9")) return fail("out-of-range parameter accepted");
  ss->setPlanner(planner);
  if (ss->solve(1.0) != ompl::base::PlannerStatus::EXACT_SOLUTION) return fail("no exact solution");
  const auto path = ss->trajectoryPath();
  if (!path) return fail("no trajectory path");
  const evaluation::TrajectoryValidator validator(ss->world(), ss->limits());
  if (!validator.validate(path->trajectory(), ss->startState(), ss->goalState()).valid)
    return fail("solution failed the independent check");
  const auto refiner = optimization::makeRefiner("base2", ss->world(), ss->limits(), ss->rho());
  const optimization::RefineResult rr = refiner->refine(path->trajectory());
  if (rr.success && !validator.validate(rr.trajectory, ss->startState(), ss->goalState()).valid)
    return fail("refined trajectory failed the independent check");
  // Base 3 runs NLopt inside the library (a private dependency): a consumer needs no NLopt itself.
  collision::Bounds bounds;
  bounds.min = Eigen::Vector3d(-1, -3, -1);
  bounds.max = Eigen::Vector3d(11, 3, 1);
  const auto empty = std::make_shared<const collision::World>(bounds, std::vector<collision::Obstacle>{});
  const optimization::Base3Refiner base3(empty, {}, 50.0);
  const optimization::RefineResult refined = base3.refine(core::PiecewiseTrajectory({r.segment}));
  if (!refined.success || refined.iterations < 1) return fail("Base 3 failed on a straight flight in free space");
  // The planner-study harness: one trial of the same problem and planner seed, judged independently.
  const adapters::PlannerConfig krrt{"kRRTstar", [](const ompl::control::SpaceInformationPtr& si, unsigned long seed) {
                                       auto p = std::make_shared<planners::KinoRRTstar>(si);
                                       p->setSeed(seed);
                                       return p;
                                     }};
  const adapters::TrialRun trial = adapters::runTrial(adapters::makeStudyProblem("forest", 1), krrt, {1.0});
  if (trial.record.exact && !trial.record.validated) return fail("harness trial failed the independent check");
  std::cout << "consumer: ok (tau* = " << r.duration << " s, " << path->trajectory().size() << " segments, "
            << refiner->name() << " " << optimization::toString(rr.status) << ", Base 3 " << refined.iterations
            << " evaluations)\n";
  return 0;
}
