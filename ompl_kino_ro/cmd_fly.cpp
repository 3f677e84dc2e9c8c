// `ompl_kino_ro fly`: flies a planned trajectory in the quadrotor simulator (docs/simulator.md) and
// writes DIR/summary.json (docs/cli.md lists the keys) and the flight log DIR/flight_log.csv.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "command.h"
#include "fly_trajectory_io.h"
#include "ompl_kino_ro/scenes/scene_io.h"
#include "ompl_kino_ro/sim/simulator.h"
#include "plan_budget_schedule.h"
#include "plot_output.h"

namespace ompl_kino_ro::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

Eigen::Vector3d triple(const Args& a, const std::string& key) {
  if (!a.has(key)) return Eigen::Vector3d::Zero();
  const auto t = a.getTriple(key);
  return {t[0], t[1], t[2]};
}

// Planning when no --trajectory is given: the first budget and the cap on all attempts together (s).
// 1 s is the paper's budget; 8 s (attempts of 1, 2 and 5 s) covers the hardest of the 80 seeded
// default scenes measured (docs/simulator.md) many times over.
constexpr double kDefaultPlanTimeS = 1.0;
constexpr double kDefaultMaxPlanTimeS = 8.0;

json toJson(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

/// JSON cannot hold inf/NaN: such a value is written as null.
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

/// --controller full|no-feedforward|authors, then the single-piece switches.
sim::Se3Gains controllerGains(const Args& a) {
  const std::string name = a.get("controller", "full");
  sim::Se3Gains g;
  if (name == "no-feedforward") {
    g = g.withoutFeedForward();
  } else if (name == "authors") {
    g = sim::Se3Gains::authors();
  } else if (name != "full") {
    throw UsageError("--controller must be full, no-feedforward or authors (got '" + name + "')");
  }
  if (a.has("drag-compensation")) g.drag_feedforward = sim::QuadrotorParams{}.drag_coefficient;
  if (a.has("no-rate-feedforward")) g.body_rate_feedforward = false;
  return g;
}

/// --yaw velocity|trajectory|RAD; without it, the file's yaw profile if it has one, else velocity.
sim::YawOptions yawOptions(const Args& a, const sim::YawProfile& file_yaw) {
  sim::YawOptions y;
  const std::string mode = a.get("yaw", file_yaw.empty() ? "velocity" : "trajectory");
  if (mode == "velocity") return y;
  if (mode == "trajectory") {
    if (file_yaw.empty()) throw UsageError("--yaw trajectory: the trajectory file has no \"yaw\" in its segments");
    y.mode = sim::YawMode::kProfile;
    y.profile = file_yaw;
    return y;
  }
  y.mode = sim::YawMode::kFixed;
  try {
    y.fixed_yaw_rad = a.getDouble("yaw", 0.0);
  } catch (const UsageError&) {
    throw UsageError("--yaw must be velocity, trajectory or a fixed yaw in rad (got '" + mode + "')");
  }
  return y;
}

const char* yawModeName(sim::YawMode m) {
  switch (m) {
    case sim::YawMode::kFixed:
      return "fixed";
    case sim::YawMode::kProfile:
      return "trajectory";
    case sim::YawMode::kLookAhead:
      break;
  }
  return "velocity";
}

sim::SimOptions simOptions(const Args& a) {
  sim::SimOptions o;
  o.gains = controllerGains(a);
  o.environment.wind_velocity_mps = triple(a, "wind");
  o.environment.external_force_N = triple(a, "wind-force");
  o.gusts.std_mps = a.getDouble("gusts", 0.0);
  if (!(o.gusts.std_mps >= 0.0)) throw UsageError("--gusts must be >= 0 m/s");
  const long seed = a.getInt("seed", 1);
  if (seed < 0) throw UsageError("--seed must be >= 0");
  o.seed = static_cast<std::uint64_t>(seed);
  o.position_noise_std_m = a.getDouble("position-noise", 0.0);
  o.velocity_noise_std_mps = a.getDouble("velocity-noise", 0.0);
  if (o.position_noise_std_m < 0 || o.velocity_noise_std_mps < 0) throw UsageError("noise levels must be >= 0");
  o.log_rate_hz = a.getDouble("log-rate", o.log_rate_hz);
  if (!(o.log_rate_hz > 0.0) || o.log_rate_hz > o.control_rate_hz)
    throw UsageError("--log-rate must be in (0, 200] Hz");
  o.settle_time_s = a.getDouble("settle", o.settle_time_s);
  if (!(o.settle_time_s >= 0.0) || o.settle_time_s > 60.0) throw UsageError("--settle must be in [0, 60] s");
  return o;
}

/// Formats a number so that the receiving command parses the same double back.
std::string exactNumber(double v) {
  std::ostringstream os;
  os << std::setprecision(17) << v;
  return os.str();
}

struct PlanOutcome {
  int exit_status = 0;            ///< non-zero: stop (the plan's own status, or 1: no exact plan)
  json attempts = json::array();  ///< [{"time_budget_s", "status"}] in order
};

/// Runs `plan --refine` into `plan_dir` with the budgets of planTimeBudgets(--time, --max-plan-time)
/// until one is exact: a flight of an approximate plan (which ends short of the goal, often against
/// an obstacle) is no answer to "fly from start to goal". No exact plan within the cap: a message and
/// exit status 1; the last attempt's result.json stays for inspection.
PlanOutcome planUntilExact(const Args& a, std::uint64_t seed, const fs::path& plan_dir) {
  const double first_s = a.getDouble("time", kDefaultPlanTimeS);
  const double cap_s = a.getDouble("max-plan-time", kDefaultMaxPlanTimeS);
  if (!std::isfinite(first_s) || !(first_s > 0.0)) throw UsageError("--time must be a finite number > 0 s");
  if (!std::isfinite(cap_s) || !(cap_s >= first_s))
    throw UsageError("--max-plan-time must be a finite number >= --time (s)");
  PlanOutcome outcome;
  const std::vector<double> budgets = planTimeBudgets(first_s, cap_s);
  for (std::size_t k = 0; k < budgets.size(); ++k) {
    std::vector<std::string> words = {"--scene",
                                      a.get("scene", ""),
                                      "--seed",
                                      std::to_string(seed),
                                      "--refine",
                                      "--time",
                                      exactNumber(budgets[k]),
                                      "--out",
                                      plan_dir.string(),
                                      "--margin",
                                      a.get("margin", "auto")};
    std::vector<char*> argv;
    for (auto& w : words) argv.push_back(w.data());
    const Command& plan = registry().at("plan");
    outcome.exit_status = plan.run(Args(static_cast<int>(argv.size()), argv.data(), plan.options));
    if (outcome.exit_status != 0) return outcome;
    std::ifstream in(plan_dir / "result.json");
    const std::string status = json::parse(in).value("status", "");
    outcome.attempts.push_back({{"time_budget_s", budgets[k]}, {"status", status}});
    if (status == "exact") return outcome;
    if (k + 1 < budgets.size())
      std::printf("fly: the plan with %.3g s is %s, not exact; planning again with %.3g s\n", budgets[k],
                  status.c_str(), budgets[k + 1]);
  }
  double total_s = 0.0;
  for (double b : budgets) total_s += b;
  std::fprintf(stderr,
               "ompl_kino_ro fly: no exact plan in %zu attempts (%.3g s in all, --max-plan-time %.3g s); not flying. "
               "The last plan is %s (fly it with --trajectory, or allow more time)\n",
               budgets.size(), total_s, cap_s, (plan_dir / "result.json").string().c_str());
  outcome.exit_status = 1;
  return outcome;
}

int runFly(const Args& a) {
  const fs::path out = a.require("out");
  sim::SimOptions options = simOptions(a);
  const Margin margin = marginArg(a, a.has("trajectory") ? "0" : "auto");
  if (a.has("margin") && a.has("trajectory"))
    throw UsageError("--margin is a planning option: it applies only without --trajectory");

  // Without --trajectory, plan first exactly as `ompl_kino_ro plan --scene S --seed N --refine
  // --margin M --out DIR/plan` does (same command; M defaults to auto), then fly its result.
  std::string traj_path = a.get("trajectory", "");
  json plan_attempts = json::array();
  if (traj_path.empty()) {
    if (!a.has("scene")) throw UsageError("give --scene (to plan first) or --trajectory RESULT.json");
    const PlanOutcome planned = planUntilExact(a, options.seed, out / "plan");
    if (planned.exit_status != 0) return planned.exit_status;
    plan_attempts = planned.attempts;
    traj_path = (out / "plan" / "result.json").string();
  }
  const TrajectoryWithYaw ref = readTrajectoryAndYaw(traj_path);
  options.yaw = yawOptions(a, ref.yaw);

  // Clearance: the exact clearance (World::clearanceExact, FCL ground truth) of the flown position at
  // every position-loop update, in the scene given by --scene (NAME generated with --seed, or FILE).
  std::shared_ptr<const collision::World> world;
  if (a.has("scene")) {
    world = scenes::buildWorld(scenes::loadOrGenerateScene(a.get("scene", ""), options.seed));
    options.clearance = [&world](const Eigen::Vector3d& p) { return world->clearanceExact(p); };
  }

  const sim::FlightResult flight = sim::fly(ref.trajectory, options);
  const sim::FlightMetrics& m = flight.metrics;

  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw UsageError("cannot create " + out.string() + ": " + ec.message());
  const fs::path log_path = out / "flight_log.csv";
  sim::writeFlightLogCsv(flight.log, log_path.string());

  json summary;
  summary["rms_tracking_error_m"] = number(m.rms_tracking_error_m);
  summary["max_tracking_error_m"] = number(m.max_tracking_error_m);
  summary["min_clearance_m"] = m.clearance_measured ? number(m.min_clearance_m) : json(nullptr);
  summary["min_clearance_note"] = m.clearance_measured
                                      ? "exact clearance of the flown position at every position-loop update (200 Hz)"
                                      : "not computed: no --scene given";
  if (m.clearance_measured) {
    summary["contact"] = m.min_clearance_m <= 0.0;
    summary["closest_approach_t_s"] = number(m.closest_approach_t_s);
    summary["closest_approach_position"] = toJson(m.closest_approach_position);
    summary["time_near_obstacle_s"] = number(m.time_near_obstacle_s);
    summary["near_obstacle_distance_m"] = options.near_obstacle_distance_m;
  }
  summary["max_tilt_deg"] = number(m.max_tilt_deg);
  summary["motor_saturation_s"] = number(m.motor_saturation_s);
  summary["sim_time_s"] = number(m.sim_time_s);
  summary["wall_time_s"] = number(m.wall_time_s);
  summary["final_position_error_m"] = number(m.final_position_error_m);
  summary["max_speed_mps"] = number(m.max_speed_mps);
  summary["reference_duration_s"] = number(m.reference_duration_s);
  summary["yaw_mode"] = yawModeName(options.yaw.mode);
  if (options.yaw.mode == sim::YawMode::kFixed) summary["fixed_yaw_rad"] = options.yaw.fixed_yaw_rad;
  summary["rms_yaw_error_rad"] = number(m.rms_yaw_error_rad);
  summary["max_yaw_error_rad"] = number(m.max_yaw_error_rad);
  summary["trajectory"] = traj_path;
  summary["scene"] = a.get("scene", "");
  summary["seed"] = options.seed;
  if (a.get("trajectory", "").empty()) {
    summary["plan_attempts"] = plan_attempts;
    summary["safety_margin_m"] = margin.hard_m;
    summary["clearance_target_m"] = margin.soft_target_m;
  }
  summary["wind_mps"] = toJson(options.environment.wind_velocity_mps);
  summary["wind_force_N"] = toJson(options.environment.external_force_N);
  summary["gusts_std_mps"] = options.gusts.std_mps;
  summary["position_noise_std_m"] = options.position_noise_std_m;
  summary["velocity_noise_std_mps"] = options.velocity_noise_std_mps;
  const sim::Se3Gains& g = options.gains;
  summary["controller"] = a.get("controller", "full");
  summary["drag_compensation"] = g.drag_feedforward > 0.0;
  summary["rate_feedforward"] = g.body_rate_feedforward;
  summary["angular_acceleration_feedforward"] = g.angular_acceleration_feedforward;
  summary["motor_lag_compensation"] = g.motor_lag_compensation;
  summary["disturbance_observer"] = g.disturbance_observer;
  summary["settle_time_s"] = options.settle_time_s;
  summary["flight_log"] = log_path.filename().string();
  summary["log_rate_hz"] = options.log_rate_hz;
  summary["log_samples"] = flight.log.size();

  const fs::path summary_path = out / "summary.json";
  std::ofstream f(summary_path);
  if (!f) throw UsageError("cannot write " + summary_path.string());
  f << summary.dump(2) << "\n";
  if (!f) throw UsageError("error while writing " + summary_path.string());

  std::printf("fly: %.2f s reference, %.2f s simulated in %.3f s\n", m.reference_duration_s, m.sim_time_s,
              m.wall_time_s);
  std::printf("  tracking error rms %.4f m, max %.4f m; final %.4f m; yaw (%s) rms %.4f rad, max %.4f rad\n",
              m.rms_tracking_error_m, m.max_tracking_error_m, m.final_position_error_m, yawModeName(options.yaw.mode),
              m.rms_yaw_error_rad, m.max_yaw_error_rad);
  std::printf("  max tilt %.1f deg, max speed %.2f m/s, motor saturation %.3f s\n", m.max_tilt_deg, m.max_speed_mps,
              m.motor_saturation_s);
  if (m.clearance_measured) {
    const Eigen::Vector3d& c = m.closest_approach_position;
    std::printf("  min clearance %.4f m%s at t = %.2f s, (%.2f, %.2f, %.2f); %.2f s within %.2f m of an obstacle\n",
                m.min_clearance_m, m.min_clearance_m <= 0.0 ? " (CONTACT)" : "", m.closest_approach_t_s, c.x(), c.y(),
                c.z(), m.time_near_obstacle_s, options.near_obstacle_distance_m);
  }
  std::printf("  wrote %s and %s\n", summary_path.string().c_str(), log_path.string().c_str());
  return 0;
}

const Registrar kRegistrar{
    {"fly",
     "fly a planned trajectory in the quadrotor simulator: summary.json + flight_log.csv",
     "--scene NAME|FILE [--trajectory RESULT.json] [options] --out DIR",
     {sceneOption(" (for the clearance; without --trajectory, planned first)"),
      {"seed", "N", "seed of a built-in scene, of the plan and of the sensor noise (default 1)"},
      {"trajectory", "RESULT.json", "fly this result's trajectory (default: plan first, as plan --refine does)"},
      {"time", "S", "planning time budget when planning first, s (default 1)"},
      {"max-plan-time", "S",
       "when planning first: plan again with doubled budgets until a plan is exact, within S s in all "
       "(default 8); no exact plan: exit status 1, nothing flown"},
      marginOption("planning safety margin when planning first"),
      {"controller", "full|no-feedforward|authors",
       "full: flatness feed-forward, motor-lag compensation, disturbance observer; no-feedforward: the same "
       "without feed-forward; authors: the authors' controller (default full)"},
      {"yaw", "velocity|trajectory|RAD",
       "heading along the velocity, the file's yaw polynomials, or fixed at RAD rad (default: trajectory if the "
       "file has yaw, else velocity)"},
      {"wind", "x,y,z", "wind velocity acting through drag, m/s (default 0,0,0)"},
      {"gusts", "STD", "turbulence on top of the wind, m/s per axis, correlated over 2 s, >= 0 (default 0)"},
      {"wind-force", "x,y,z", "constant external force, N (default 0,0,0)"},
      {"position-noise", "M", "standard deviation of the position measurement noise, m (default 0)"},
      {"velocity-noise", "M", "standard deviation of the velocity measurement noise, m/s (default 0)"},
      {"log-rate", "HZ", "flight-log rate, in (0, 200] Hz (default 200)"},
      {"settle", "S", "hover time after the trajectory ends, in [0, 60] s (default 1)"},
      {"drag-compensation", "", "feed the drag model forward (on by default; kept for old command lines)"},
      {"no-rate-feedforward", "", "turn the body-rate feedforward off"},
      {"out", "DIR", "output folder; writes DIR/summary.json and DIR/flight_log.csv (required)"},
      plotOption(PlotKind::kFlight)},
     withPlot(runFly, PlotKind::kFlight),
     "Without --trajectory, plans first exactly as `plan --scene S --seed N --refine --time S [--margin M] --out "
     "DIR/plan` does (again with doubled budgets, up to --max-plan-time, while the plan is not exact), then flies "
     "that result. docs/simulator.md describes the model and the controller."}};

}  // namespace
}  // namespace ompl_kino_ro::cli
