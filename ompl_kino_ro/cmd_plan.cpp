// `ompl_kino_ro plan`: plans in a scene with kRRT* (regional optimization on unless --no-ro,
// optionally refined) and writes DIR/result.json (docs/result-format.md).
#include <ompl/base/PlannerData.h>
#include <ompl/util/Console.h>
#include <cmath>
#include <cstdio>

#include "command.h"
#include "ompl_kino_ro/adapters/kino_setup.h"
#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/evaluation/trajectory_metrics.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"
#include "ompl_kino_ro/scenes/scene_io.h"
#include "result_json.h"

namespace ompl_kino_ro::cli {
namespace {

namespace ob = ::ompl::base;
using nlohmann::json;

Eigen::Vector3d positionArg(const Args& a, const std::string& key, const Eigen::Vector3d& fallback) {
  if (!a.has(key)) return fallback;
  const auto t = a.getTriple(key);
  return {t[0], t[1], t[2]};
}

/// `--param name=value` (repeatable): any parameter of the planner's table, applied in order after
/// the other options (so it wins over --no-ro / --refine / --seed). A UsageError (exit 2) for a
/// malformed pair, an unknown name or a bad value, listing every valid name with its range.
json applyPlannerParams(const Args& a, planners::KinoRRTstar& planner) {
  const auto& table = planners::kinoRRTstarParameters();
  json applied = json::object();
  for (const std::string& kv : a.getAll("param")) {
    const std::size_t eq = kv.find('=');
    const std::string name = eq == std::string::npos ? kv : kv.substr(0, eq);
    std::string problem;
    if (eq == std::string::npos || eq == 0)
      problem = "--param expects name=value, got '" + kv + "'";
    else if (!table.find(name))
      problem = "--param: unknown planner parameter '" + name + "'";
    else
      try {
        planner.setParameter(name, kv.substr(eq + 1));
        applied[name] = table.value(planner.options(), name);
      } catch (const std::invalid_argument& e) {
        problem = std::string("--param ") + kv + ": " + e.what();
      }
    if (!problem.empty()) throw UsageError(problem + "; valid parameters: " + table.summary());
  }
  return applied;
}

}  // namespace

double marginArg(const Args& a) {
  const double m = a.getDouble("margin", 0.0);
  if (!(m >= 0.0 && m <= adapters::SetupOptions::kMaxSafetyMarginM)) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "--margin must be in [0, %g] m", adapters::SetupOptions::kMaxSafetyMarginM);
    throw UsageError(buf);
  }
  return m;
}

namespace {

int runPlan(const Args& a) {
  a.rejectUnknown(
      {"scene", "seed", "planner", "no-ro", "refine", "start", "goal", "time", "margin", "out", "verbose", "param"});
  const std::string out = a.require("out");
  const long seed = a.getInt("seed", 1);
  if (seed < 0) throw UsageError("--seed must be >= 0");
  const std::string planner_name = a.get("planner", "krrtstar");
  if (planner_name != "krrtstar")
    throw UsageError("--planner: only krrtstar is available (got '" + planner_name + "')");
  const double time_s = a.getDouble("time", 1.0);
  if (!(time_s > 0 && time_s <= 3600)) throw UsageError("--time must be in (0, 3600] seconds");
  const double margin = marginArg(a);
  const bool ro = !a.has("no-ro"), refine = a.has("refine");
  if (!a.has("verbose")) ::ompl::msg::setLogLevel(::ompl::msg::LOG_WARN);

  scenes::Scene scene;
  try {
    scene = scenes::loadOrGenerateScene(a.require("scene"), static_cast<unsigned long>(seed));
  } catch (const std::exception& e) {
    throw UsageError(e.what());
  }
  const Eigen::Vector3d start = positionArg(a, "start", scene.start), goal = positionArg(a, "goal", scene.goal);
  // Plans in the world whose robot radius is inflated by the margin; the metrics (min clearance)
  // are computed in the scene's own world, for the true robot radius.
  adapters::SetupOptions options;
  options.safety_margin_m = margin;
  auto ss = adapters::makeSetup(scene, dynamics::KinoState::atRest(start), dynamics::KinoState::atRest(goal), options);
  const std::shared_ptr<const collision::World> world = margin > 0.0 ? scenes::buildWorld(scene) : ss->world();

  json result = {{"planner", planner_name},
                 {"seed", seed},
                 {"scene", scene.name},
                 {"regional_optimization", ro},
                 {"refine", refine},
                 {"time_budget_s", time_s},
                 {"limits", limitsToJson(ss->limits())},
                 {"rho", ss->rho()},
                 {"safety_margin_m", margin},
                 {"robot_radius_m", scene.robot_radius},
                 {"start", vec3(start)},
                 {"goal", vec3(goal)}};
  const std::string problem = ss->problemError();
  if (!problem.empty()) {
    result["status"] = ss->startValid() ? "invalid_goal" : "invalid_start";
    result["message"] = problem;
    writeResult(out, result);
    throw UsageError("invalid problem: " + problem);
  }

  auto planner = std::make_shared<planners::KinoRRTstar>(ss->getSpaceInformation());
  planner->setRegionalOptimization(ro);
  planner->setRefine(refine);
  planner->setSeed(static_cast<unsigned long>(seed) + 1);  // 0 would mean "from OMPL's RNG"
  const json planner_params = applyPlannerParams(a, *planner);
  if (!planner_params.empty()) result["planner_parameters"] = planner_params;
  result["regional_optimization"] = planner->getRegionalOptimization();  // --param may have changed them
  result["refine"] = planner->getRefine();
  ss->setPlanner(planner);
  const ob::PlannerStatus status = ss->solve(time_s);
  const auto& st = planner->statistics();

  switch (ob::PlannerStatus::StatusType(status)) {
    case ob::PlannerStatus::EXACT_SOLUTION:
      result["status"] = "exact";
      break;
    case ob::PlannerStatus::APPROXIMATE_SOLUTION:
      result["status"] = "approximate";
      break;
    case ob::PlannerStatus::INVALID_START:
      result["status"] = "invalid_start";
      break;
    case ob::PlannerStatus::INVALID_GOAL:
      result["status"] = "invalid_goal";
      break;
    default:
      result["status"] = "failed";
      break;
  }
  json metrics = {{"planning_time_s", st.solve_time_s},
                  {"first_solution_time_s", st.first_solution_time_s >= 0 ? json(st.first_solution_time_s) : json()},
                  {"ro_calls", st.ro_calls},
                  {"ro_successes", st.ro_successes},
                  {"iterations", st.iterations},
                  {"steer_calls_per_sample", st.steerCallsPerSample()},
                  {"guide_time_s", st.guide_time_s},
                  {"validated", st.validated}};
  if (planner->getRefine()) {
    metrics["refine_time_s"] = st.refine_time_s;
    metrics["refined"] = st.refined;
  }
  if (auto path = ss->trajectoryPath()) {
    const evaluation::TrajectoryMetrics m = evaluation::computeMetrics(path->trajectory(), ss->rho(), world);
    metrics.update(metricsToJson(m));
    result["trajectory"] = trajectoryToJson(path->trajectory());
    if (st.refined) result["front_end_trajectory"] = trajectoryToJson(planner->frontEndTrajectory());
    if (status == ob::PlannerStatus::APPROXIMATE_SOLUTION)
      result["goal_distance"] = ss->getProblemDefinition()->getSolutionDifference();
  }
  if (!st.validation_message.empty()) result["validation_message"] = st.validation_message;
  ob::PlannerData data(ss->getSpaceInformation());
  planner->getPlannerData(data);
  metrics["tree_size"] = data.numVertices();
  result["metrics"] = metrics;
  writeResult(out, result);
  printMetrics(result);
  return 0;
}

const Registrar kRegistrar{{"plan",
                            "plan with kRRT* (+ regional optimization, --refine) in a scene; writes DIR/result.json",
                            {"no-ro", "refine", "verbose"},
                            runPlan}};

}  // namespace
}  // namespace ompl_kino_ro::cli
