#pragma once
// The front-end `ompl_kino_ro plan --scene S --seed N --time T` plans (no safety margin, kRRT* with
// its defaults and the CLI's planner seed N + 1), as a planner-study harness trial: the evaluation
// programs of the refiner back-end start from it.
#include <memory>
#include <string>

#include "ompl_kino_ro/adapters/planner_study.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"
#include "ompl_kino_ro/scenes/scene_io.h"

namespace okr_eval {

struct PlannedFrontEnd {
  ompl_kino_ro::adapters::TrialRun run;
  ompl_kino_ro::core::PiecewiseTrajectory front_end;  ///< the search's trajectory, before any refinement
};

/// Plans scene `name_or_path` (a built-in scene generated with `seed`, or a scene file) for `time_s`.
inline PlannedFrontEnd planFrontEnd(const std::string& name_or_path, unsigned long seed, double time_s) {
  using namespace ompl_kino_ro;
  const adapters::PlannerConfig cli_krrt{"kRRTstar",
                                         [](const ::ompl::control::SpaceInformationPtr& si, unsigned long trial_seed) {
                                           auto p = std::make_shared<planners::KinoRRTstar>(si);
                                           p->setSeed(trial_seed + 1);  // as the CLI
                                           return p;
                                         }};
  PlannedFrontEnd out;
  out.run = adapters::runTrial(adapters::makeStudyProblem(scenes::loadOrGenerateScene(name_or_path, seed), seed),
                               cli_krrt, {time_s});
  out.front_end = std::static_pointer_cast<planners::KinoRRTstar>(out.run.planner)->frontEndTrajectory();
  return out;
}

}  // namespace okr_eval
