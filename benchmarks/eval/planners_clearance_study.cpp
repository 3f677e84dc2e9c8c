// The refiner's clearance step on planned front-ends (issue 13): seeded kRRT* plans per scene (as
// `ompl_kino_ro plan --scene S --seed N --time T` plans them, no safety margin), then the same
// front-end refined plainly and with the clearance step at each target margin. Each row is about
// the trajectory the planner would return (the refined one, else the front-end). Prints per scene and
// target: refinements that succeeded, clearance iterates taken, the minimum and median of the
// trajectories' minimum clearance (exact: FCL-only continuous checker, true robot radius), the median
// smallest local target, median J/ρ and the paired median and worst cost ratio J / J without the
// step (same seed, same front-end), median refine time, and independent-check failures (FCL at every
// millisecond plus the exact limits). A program, not a unit test.
//
//   eval_planners_clearance_study [--trials 20] [--first-seed 1] [--time 1.0]
//                                 [--scenes forest,cave,corridor,walls] [--targets 0.05,0.1,0.15] [--json FILE]
#include <ompl/util/Console.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../../tests/optimization/eval_support.h"
#include "../../tests/optimization/independent_check.h"
#include "ompl_kino_ro/dynamics/trajectory_cost.h"
#include "ompl_kino_ro/optimization/proposed_refiner.h"
#include "plan_front_end.h"

using namespace ompl_kino_ro;

namespace {

struct Row {
  int trials = 0, refined = 0, improved = 0, check_failures = 0;
  std::vector<double> min_clearance, local_target, cost_over_rho, cost_ratio, time_ms;
};

}  // namespace

int main(int argc, char** argv) try {
  const okr_test::Args args(argc, argv,
                            {{"trials", "20"},
                             {"first-seed", "1"},
                             {"time", "1.0"},
                             {"scenes", "forest,cave,corridor,walls"},
                             {"targets", "0.05,0.1,0.15"},
                             {"json", ""}});
  ::ompl::msg::setLogLevel(::ompl::msg::LOG_WARN);
  std::vector<double> targets = {0.0};
  for (const std::string& t : args.list("targets")) targets.push_back(std::stod(t));
  nlohmann::json all = nlohmann::json::array();

  std::printf(
      "| scene | target m | refined | clearance taken | min / median min clearance m | median local target m "
      "| median J/ρ | J / J without: median / max | time ms median | check failures |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& scene_name : args.list("scenes")) {
    std::map<double, Row> rows;
    for (long i = 0; i < args.integer("trials"); ++i) {
      const unsigned long seed = static_cast<unsigned long>(args.integer("first-seed") + i);
      const okr_eval::PlannedFrontEnd planned = okr_eval::planFrontEnd(scene_name, seed, args.num("time"));
      const core::PiecewiseTrajectory& front = planned.front_end;
      if (front.size() < 2) continue;
      const adapters::KinoSetup* ss = planned.run.setup.get();
      const auto world = ss->world();
      collision::TrajectoryCheckOptions exact;
      exact.exact_only = true;
      const collision::TrajectoryChecker oracle(world, exact);
      // "Without": what the planner returns without the step (the refined trajectory, or the front-end
      // one when the plain refinement fails).
      double plain_cost = NAN;
      for (const double target : targets) {
        optimization::ProposedRefinerOptions o;
        o.clearance.target_margin_m = target;
        const optimization::ProposedRefiner refiner(world, ss->limits(), ss->rho(), o);
        const optimization::RefineResult r = refiner.refine(front);
        Row& row = rows[target];
        ++row.trials;
        if (target == 0.0) plain_cost = dynamics::trajectoryCost(r.trajectory, ss->rho()) / ss->rho();
        if (r.success) ++row.refined;  // else r.trajectory is the front-end (what the planner returns then)
        if (r.clearance.improved) ++row.improved;
        if (!okr_test::independentCheck(*world, r.trajectory, ss->limits()).ok()) ++row.check_failures;
        const double c = oracle.minClearance(r.trajectory);
        const double j = dynamics::trajectoryCost(r.trajectory, ss->rho()) / ss->rho();
        row.min_clearance.push_back(c);
        if (target > 0.0) row.local_target.push_back(r.clearance.min_local_target_m);
        row.cost_over_rho.push_back(j);
        if (target > 0.0) row.cost_ratio.push_back(j / plain_cost);
        row.time_ms.push_back(1e3 * r.time_s);
        all.push_back({{"scene", scene_name},
                       {"seed", seed},
                       {"target_m", target},
                       {"min_clearance_m", c},
                       {"cost_over_rho", j},
                       {"clearance_improved", r.clearance.improved},
                       {"clearance_rounds", r.clearance.rounds},
                       {"clearance_solves", r.clearance.solves},
                       {"min_local_target_m", r.clearance.min_local_target_m},
                       {"time_s", r.time_s}});
      }
    }
    for (const auto& [target, row] : rows) {
      const auto c = okr_test::summarize(row.min_clearance), lt = okr_test::summarize(row.local_target),
                 j = okr_test::summarize(row.cost_over_rho), ratio = okr_test::summarize(row.cost_ratio),
                 tm = okr_test::summarize(row.time_ms);
      std::printf("| %s | %.2f | %d/%d | %d | %.4f / %.4f | %.4f | %.3f | %.4f / %.4f | %.2f | %d |\n",
                  scene_name.c_str(), target, row.refined, row.trials, row.improved, c.min, c.median, lt.median,
                  j.median, ratio.median, ratio.max, tm.median, row.check_failures);
    }
    std::fflush(stdout);
  }
  if (!args.str("json").empty()) std::ofstream(args.str("json")) << all.dump(1) << "\n";
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "eval_planners_clearance_study: %s\n", e.what());
  return 2;
}
