// `ompl_kino_ro refine`: refines the trajectory of a result.json with the back-end refiner (paper
// §III-E) and writes DIR/result.json (docs/result-format.md). The output is independently
// validated; status "exact" if the refined trajectory passes, "failed" (input kept) otherwise.
// `--margin M` refines against obstacles inflated by M (as `plan --margin`).
#include <chrono>
#include <cstdio>

#include "command.h"
#include "fly_trajectory_io.h"
#include "ompl_kino_ro/adapters/kino_setup.h"
#include "ompl_kino_ro/evaluation/trajectory_metrics.h"
#include "ompl_kino_ro/evaluation/trajectory_validator.h"
#include "ompl_kino_ro/optimization/proposed_refiner.h"
#include "ompl_kino_ro/scenes/scene_io.h"
#include "result_json.h"

namespace ompl_kino_ro::cli {
namespace {

using nlohmann::json;

int runRefine(const Args& a) {
  a.rejectUnknown({"scene", "seed", "trajectory", "out", "rho", "margin"});
  const std::string out = a.require("out");
  const long seed = a.getInt("seed", 1);
  const double rho = a.getDouble("rho", dynamics::kDefaultRho);
  if (!(rho > 0)) throw UsageError("--rho must be > 0");
  const double margin = marginArg(a);
  scenes::Scene scene;
  core::PiecewiseTrajectory input;
  try {
    scene = scenes::loadOrGenerateScene(a.require("scene"), static_cast<unsigned long>(seed));
    input = readTrajectoryFile(a.require("trajectory"));
  } catch (const std::exception& e) {
    throw UsageError(e.what());
  }
  // Refines and validates in the world inflated by the margin (as `plan --margin` plans); the
  // metrics (min clearance) are for the true robot radius.
  const std::shared_ptr<const collision::World> world = adapters::buildPlanningWorld(scene, margin);
  const std::shared_ptr<const collision::World> true_world = margin > 0.0 ? scenes::buildWorld(scene) : world;
  const dynamics::DynamicLimits limits;
  const optimization::ProposedRefiner refiner(world, limits, rho);
  const auto t0 = std::chrono::steady_clock::now();
  const optimization::RefineResult r = refiner.refine(input);
  const double refine_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const evaluation::TrajectoryValidator validator(world, limits);
  const auto report = validator.validate(r.trajectory);
  const bool ok = r.success && report.valid;
  const core::PiecewiseTrajectory& t = ok ? r.trajectory : input;
  json metrics = metricsToJson(evaluation::computeMetrics(t, rho, true_world));
  metrics["refine_time_s"] = refine_s;
  metrics["iterations"] = r.iterations;
  metrics["validated"] = ok;
  json result = {{"status", ok ? "exact" : "failed"},
                 {"planner", "refiner"},
                 {"seed", seed},
                 {"scene", scene.name},
                 {"limits", limitsToJson(limits)},
                 {"rho", rho},
                 {"safety_margin_m", margin},
                 {"start", vec3(input.position(0.0))},
                 {"goal", vec3(input.position(input.duration()))},
                 {"refine_status", optimization::toString(r.status)},
                 {"trajectory", trajectoryToJson(t)},
                 {"input_trajectory", trajectoryToJson(input)},
                 {"metrics", metrics}};
  if (!report.valid) result["validation_message"] = report.message;
  writeResult(out, result);
  printMetrics(result);
  return 0;
}

const Registrar kRegistrar{
    {"refine", "refine a result.json trajectory with the back-end refiner; writes DIR/result.json", {}, runRefine}};

}  // namespace
}  // namespace ompl_kino_ro::cli
