// 06: plan, refine and fly, and write a result folder the viewer opens. Plans the forest with
// kRRT*, refines it with the Proposed back-end, flies it in the quadrotor simulator with the
// world's exact clearance as the contact monitor, and writes DIR (default demo_06_out):
//   scene.json (docs/scene-format.md), result.json (docs/result-format.md: status, trajectory,
//   metrics), flight_log.csv and a short summary.txt. Then: ompl_kino_ro view DIR
// Exits 1 if the plan fails or the flight touches an obstacle.
#include <ompl/util/Console.h>
#include <cstdio>
#include <filesystem>
#include <string>

#include "ompl_kino_ro/adapters/kino_setup.h"
#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/evaluation/trajectory_metrics.h"
#include "ompl_kino_ro/optimization/trajectory_refiner.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"
#include "ompl_kino_ro/scenes/scene_generators.h"
#include "ompl_kino_ro/scenes/scene_io.h"
#include "ompl_kino_ro/sim/simulator.h"

namespace {
using namespace ompl_kino_ro;

/// result.json with the keys the viewer reads; coefficients in ascending powers, 17 digits (exact).
bool writeResult(const std::string& path, const core::PiecewiseTrajectory& t, const evaluation::TrajectoryMetrics& m) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return false;
  std::fprintf(f, "{\"status\": \"exact\", \"planner\": \"krrtstar\", \"trajectory\": {\"segments\": [");
  for (std::size_t s = 0; s < t.segments().size(); ++s) {
    const core::PolySegment& seg = t.segments()[s];
    std::fprintf(f, "%s\n  {\"duration\": %.17g, \"coefficients\": [", s ? "," : "", seg.duration);
    for (int k = 0; k < 3; ++k) {
      std::fprintf(f, "%s[", k ? ", " : "");
      for (int i = 0; i < 6; ++i) std::fprintf(f, "%s%.17g", i ? ", " : "", seg.coeffs(k, i));
      std::fprintf(f, "]");
    }
    std::fprintf(f, "]}");
  }
  std::fprintf(f, "]},\n \"metrics\": {\"cost_over_rho\": %.17g, \"duration_s\": %.17g, \"length_m\": %.17g, ",
               m.cost_over_rho, m.duration_s, m.length_m);
  std::fprintf(f, "\"max_speed\": %.17g, \"max_acc\": %.17g, \"max_jerk\": %.17g, \"min_clearance_m\": %.17g}}\n",
               m.max_speed, m.max_acc, m.max_jerk, m.min_clearance_m);
  return std::fclose(f) == 0;
}
}  // namespace

int main(int argc, char** argv) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const std::string dir = argc > 1 ? argv[1] : "demo_06_out";
  const scenes::Scene scene = scenes::makeScene("forest", 1);
  auto ss = adapters::makeSetup(scene);
  auto planner = std::make_shared<planners::KinoRRTstar>(ss->getSpaceInformation());
  planner->setSeed(2);
  ss->setPlanner(planner);
  if (!ss->solve(1.0) || !ss->haveExactSolutionPath()) {
    std::printf("no solution: %s\n", ss->getLastPlannerStatus().asString().c_str());
    return 1;
  }
  core::PiecewiseTrajectory trajectory = ss->trajectoryPath()->trajectory();
  const auto refined = optimization::makeRefiner("proposed", ss->world(), ss->limits(), ss->rho())->refine(trajectory);
  if (refined.success) trajectory = refined.trajectory;  // collision-free and within the limits, or the input
  const evaluation::TrajectoryMetrics metrics = evaluation::computeMetrics(trajectory, ss->rho(), ss->world());

  sim::SimOptions options;
  options.clearance = [&ss](const Eigen::Vector3d& p) { return ss->world()->clearanceExact(p); };
  const sim::FlightResult flight = sim::fly(trajectory, options);
  const sim::FlightMetrics& f = flight.metrics;

  std::filesystem::create_directories(dir);
  scenes::saveSceneJson(scene, dir + "/scene.json");
  sim::writeFlightLogCsv(flight.log, dir + "/flight_log.csv");
  if (!writeResult(dir + "/result.json", trajectory, metrics)) return 1;
  std::FILE* summary = std::fopen((dir + "/summary.txt").c_str(), "w");
  for (std::FILE* out : {stdout, summary}) {
    if (!out) continue;
    std::fprintf(out, "planned %.2f s (%s refiner: %s), cost/rho %.3f, planned min clearance %.3f m\n",
                 metrics.duration_s, "proposed", optimization::toString(refined.status), metrics.cost_over_rho,
                 metrics.min_clearance_m);
    std::fprintf(out, "flown: RMS tracking error %.4f m, max %.4f m, min clearance %.4f m at t = %.2f s\n",
                 f.rms_tracking_error_m, f.max_tracking_error_m, f.min_clearance_m, f.closest_approach_t_s);
  }
  if (summary) std::fclose(summary);
  std::printf("wrote %s/: scene.json result.json flight_log.csv summary.txt; view it: ompl_kino_ro view %s\n",
              dir.c_str(), dir.c_str());
  return f.min_clearance_m > 0.0 ? 0 : 1;
}
