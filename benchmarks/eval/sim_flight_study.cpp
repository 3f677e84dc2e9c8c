// The flight study (issue 13): seeded trials per scene of plan -> refine -> fly, as
// `ompl_kino_ro fly --scene S --seed N` does with its defaults (--margin auto; --margin 0 plans as
// before the clearance step), and the same planned trajectory flown
// again with the feed-forward off, with the authors' controller, in a 3 m/s wind with 1 cm position
// noise, and in that wind without the disturbance observer (with --ablation also with each piece of
// the controller off in turn; with --slalom the variants fly the tests' 20 s slalom at the paper's
// limits instead of planned trajectories). Prints per scene and variant: flights,
// min and median flown clearance, contacts (flown min clearance <= 0), median and worst RMS and max
// tracking error, median time within 5 cm of an obstacle; and the planned trajectories' min clearance
// and maxima of |v|, |a|, |j|, and how many needed more than one planning attempt. A program, not a
// unit test; ctest runs a one-trial version with --check (exit status 1 if a trial has no exact plan,
// the default flights miss RMS <= 0.02 m or max <= 0.05 m or touch an obstacle, or the flights
// without feed-forward do not track at least twice as badly).
//
//   eval_sim_flight_study [--trials 20] [--first-seed 1] [--time 1.0] [--max-plan-time 8]
//                         [--scenes forest,cave,corridor,walls] [--margin auto|0] [--json FILE] [--check]
//                         [--ablation] [--slalom] [--per-plan]
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "../../ompl_kino_ro/plan_budget_schedule.h"
#include "../../tests/sim/reference_trajectories.h"
#include "ompl_kino_ro/adapters/planner_study.h"
#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/collision/trajectory_checker.h"
#include "ompl_kino_ro/evaluation/trajectory_metrics.h"
#include "ompl_kino_ro/optimization/clearance_options.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"
#include "ompl_kino_ro/scenes/scene_io.h"
#include "ompl_kino_ro/sim/simulator.h"

using namespace ompl_kino_ro;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kWindMps = 3.0, kNoiseM = 0.01;
constexpr double kMaxRmsM = 0.02, kMaxErrorM = 0.05;  // the tracking targets
constexpr double kNoFeedForwardWorseBy = 2.0;         // --check: "measurably worse"

struct Variant {
  std::string name;
  std::function<void(sim::SimOptions&, unsigned long seed)> apply;
};

/// The wind blows horizontally from a seeded direction; the noise uses the flight's seed.
void windAndNoise(sim::SimOptions& o, unsigned long seed) {
  std::mt19937_64 rng(seed);
  const double heading = std::uniform_real_distribution<double>(-kPi, kPi)(rng);
  o.environment.wind_velocity_mps = kWindMps * Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0);
  o.position_noise_std_m = kNoiseM;
}

/// Roll and pitch attitude gains (yaw unchanged).
void attitudeGains(sim::SimOptions& o, double k_rotation, double k_omega) {
  o.gains.k_rotation.head<2>().setConstant(k_rotation);
  o.gains.k_omega.head<2>().setConstant(k_omega);
}

/// --ablation: each piece of the controller off (the rest on), on the same trajectories, and a sweep
/// of the attitude gains and of the motor response time.
const std::vector<Variant>& ablationVariants() {
  static const std::vector<Variant> v = {
      {"- drag feed-forward", [](sim::SimOptions& o, unsigned long) { o.gains.drag_feedforward = 0.0; }},
      {"- body-rate ff", [](sim::SimOptions& o, unsigned long) { o.gains.body_rate_feedforward = false; }},
      {"- angular-acc ff", [](sim::SimOptions& o, unsigned long) { o.gains.angular_acceleration_feedforward = false; }},
      {"- motor-lag comp.", [](sim::SimOptions& o, unsigned long) { o.gains.motor_lag_compensation = false; }},
      {"- 1 kHz ff refresh", [](sim::SimOptions& o, unsigned long) { o.gains.feedforward_at_attitude_rate = false; }},
      {"- tuned attitude gains",
       [](sim::SimOptions& o, unsigned long) {
         o.gains.k_rotation = sim::Se3Gains::authors().k_rotation;
         o.gains.k_omega = sim::Se3Gains::authors().k_omega;
       }},
      {"- observer", [](sim::SimOptions& o, unsigned long) { o.gains.disturbance_observer = false; }},
      // The attitude gains at ζ ≈ 0.8 for other k_R, and other motor response times.
      {"k_R 1.5, k_Omega 0.10", [](sim::SimOptions& o, unsigned long) { attitudeGains(o, 1.5, 0.10); }},
      {"k_R 4, k_Omega 0.165", [](sim::SimOptions& o, unsigned long) { attitudeGains(o, 4.0, 0.165); }},
      {"k_R 6, k_Omega 0.20", [](sim::SimOptions& o, unsigned long) { attitudeGains(o, 6.0, 0.20); }},
      {"motor tau_c 0", [](sim::SimOptions& o, unsigned long) { o.gains.motor_response_time_constant_s = 0.0; }},
      {"motor tau_c 5 ms", [](sim::SimOptions& o, unsigned long) { o.gains.motor_response_time_constant_s = 0.005; }},
      {"motor tau_c 20 ms", [](sim::SimOptions& o, unsigned long) { o.gains.motor_response_time_constant_s = 0.02; }},
      {"- drag ff - observer",
       [](sim::SimOptions& o, unsigned long) {
         o.gains.drag_feedforward = 0.0;
         o.gains.disturbance_observer = false;
       }},
  };
  return v;
}

const std::vector<Variant>& mainVariants() {
  static const std::vector<Variant> v = {
      {"default", [](sim::SimOptions&, unsigned long) {}},
      {"no feed-forward", [](sim::SimOptions& o, unsigned long) { o.gains = o.gains.withoutFeedForward(); }},
      {"authors' controller", [](sim::SimOptions& o, unsigned long) { o.gains = sim::Se3Gains::authors(); }},
      {"wind 3 m/s + 1 cm noise", windAndNoise},
      {"wind, no observer",
       [](sim::SimOptions& o, unsigned long seed) {
         windAndNoise(o, seed);
         o.gains.disturbance_observer = false;
       }},
  };
  return v;
}

struct Flight {
  std::string scene, variant;
  unsigned long seed = 0;
  double rms_m = 0, max_m = 0, min_clearance_m = 0, near_s = 0, closest_t_s = 0, saturation_s = 0;
};

struct Plan {
  std::string scene;
  unsigned long seed = 0;
  bool exact = false;
  int attempts = 0;          ///< planning attempts (fly's schedule)
  double plan_time_s = 0.0;  ///< their budgets together (s)
  double min_clearance_m = 0, max_speed = 0, max_acc = 0, max_jerk = 0, duration_s = 0, cost_over_rho = 0;
  bool refined = false;
  optimization::ClearanceReport clearance;  ///< the refiner's clearance step
  double front_end_min_clearance_m = 0.0;   ///< the front-end (tree) trajectory's, before the refiner
  double front_end_cost_over_rho = 0.0;
  core::PiecewiseTrajectory front_end;  ///< for --json (replay: `ompl_kino_ro refine --trajectory`)
};

/// The result.json trajectory layout (docs/result-format.md), which `ompl_kino_ro refine` reads.
nlohmann::json segmentsJson(const core::PiecewiseTrajectory& t) {
  nlohmann::json segs = nlohmann::json::array();
  for (const core::PolySegment& s : t.segments()) {
    nlohmann::json c = nlohmann::json::array();
    for (int k = 0; k < 3; ++k) {
      nlohmann::json row = nlohmann::json::array();
      for (int i = 0; i < 6; ++i) row.push_back(s.coeffs(k, i));
      c.push_back(row);
    }
    segs.push_back({{"duration", s.duration}, {"coefficients", c}});
  }
  return {{"segments", segs}};
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
double worst(const std::vector<double>& v) { return v.empty() ? NAN : *std::max_element(v.begin(), v.end()); }
double least(const std::vector<double>& v) { return v.empty() ? NAN : *std::min_element(v.begin(), v.end()); }

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(item);
  return out;
}

/// Plans as `ompl_kino_ro fly --scene S --seed N --time T --margin auto|0` does (scene seed N,
/// planner seed N + 1, no hard margin, the refiner's clearance step at `clearance_target_m`; while a
/// plan is not exact, again with the budgets of planTimeBudgets(T, max_plan_time_s)), then flies
/// every variant on the returned trajectory.
Plan runTrial(const std::string& scene_name, unsigned long seed, double time_s, double max_plan_time_s,
              double clearance_target_m, const std::vector<Variant>& variants, std::vector<Flight>& flights) {
  const adapters::StudyProblem problem =
      adapters::makeStudyProblem(scenes::loadOrGenerateScene(scene_name, seed), seed);
  const adapters::PlannerConfig fly_krrt{
      "kRRTstar_RO", [clearance_target_m](const ompl::control::SpaceInformationPtr& si, unsigned long trial_seed) {
        auto p = std::make_shared<planners::KinoRRTstar>(si);
        p->setRegionalOptimization(true);
        p->setRefine(true);
        p->setRefineClearance(clearance_target_m);
        p->setSeed(trial_seed + 1);
        return p;
      }};
  Plan plan;
  plan.scene = scene_name;
  plan.seed = seed;
  adapters::TrialRun run;
  for (double budget_s : cli::planTimeBudgets(time_s, max_plan_time_s)) {
    ++plan.attempts;
    plan.plan_time_s += budget_s;
    run = adapters::runTrial(problem, fly_krrt, {budget_s});
    plan.exact = run.record.exact;
    if (plan.exact) break;
  }
  if (!plan.exact || !run.setup->trajectoryPath()) return plan;
  const core::PiecewiseTrajectory& traj = run.score.trajectory;
  const std::shared_ptr<const collision::World> world = run.setup->world();
  const evaluation::TrajectoryMetrics& tm = run.score.metrics;
  plan.min_clearance_m = tm.min_clearance_m;
  plan.max_speed = tm.max_speed;
  plan.max_acc = tm.max_acc;
  plan.max_jerk = tm.max_jerk;
  plan.duration_s = tm.duration_s;
  plan.cost_over_rho = tm.cost_over_rho;
  const auto& stats = std::static_pointer_cast<planners::KinoRRTstar>(run.planner)->statistics();
  plan.refined = stats.refined;
  plan.clearance = stats.clearance;
  const core::PiecewiseTrajectory& front_end =
      std::static_pointer_cast<planners::KinoRRTstar>(run.planner)->frontEndTrajectory();
  plan.front_end_min_clearance_m = collision::TrajectoryChecker(world).minClearance(front_end);
  plan.front_end = front_end;
  plan.front_end_cost_over_rho = stats.front_end_cost / run.setup->rho();
  for (const Variant& v : variants) {
    sim::SimOptions o;  // the `fly` defaults
    o.seed = seed;
    o.log_rate_hz = 0.0;
    o.clearance = [&world](const Eigen::Vector3d& p) { return world->clearanceExact(p); };
    v.apply(o, seed);
    const sim::FlightMetrics m = sim::fly(traj, o).metrics;
    flights.push_back({scene_name, v.name, seed, m.rms_tracking_error_m, m.max_tracking_error_m, m.min_clearance_m,
                       m.time_near_obstacle_s, m.closest_approach_t_s, m.motor_saturation_s});
  }
  return plan;
}

/// --slalom: every variant on the tests' 20 s slalom at the paper's limits (no obstacles).
void flySlalom(const std::vector<Variant>& variants) {
  const core::PiecewiseTrajectory ref = sim::test::slalom(14.0);
  std::printf("slalom at 7 / 5 / 15 (tests/sim/reference_trajectories.h), %.1f s, seed 1\n\n", ref.duration());
  std::printf("%-24s %9s %9s %9s %9s %8s\n", "variant", "rms (m)", "max (m)", "yaw_rms", "tilt_deg", "sat (s)");
  for (const Variant& v : variants) {
    sim::SimOptions o;
    o.log_rate_hz = 0.0;
    v.apply(o, 1);
    const sim::FlightMetrics m = sim::fly(ref, o).metrics;
    std::printf("%-24s %9.4f %9.4f %9.4f %9.1f %8.3f\n", v.name.c_str(), m.rms_tracking_error_m, m.max_tracking_error_m,
                m.rms_yaw_error_rad, m.max_tilt_deg, m.motor_saturation_s);
  }
}

/// --per-plan: where each plan's clearance goes, in mm: the front-end's, the refined trajectory's
/// (the clearance step's start), the step's result, the returned plan's, and the default and the
/// wind + noise flights' min clearance with their max tracking error.
void printMarginChain(const std::vector<Plan>& plans, const std::vector<Flight>& flights) {
  const auto flight = [&](const Plan& p, const char* variant) -> const Flight* {
    for (const Flight& f : flights)
      if (f.scene == p.scene && f.seed == p.seed && f.variant == variant) return &f;
    return nullptr;
  };
  constexpr double kMm = 1e3;
  std::printf("\nmargin chain per plan (mm; J/rho of the front-end and of the plan)\n");
  std::printf("%-9s %4s %9s %9s %9s %9s %9s %8s %9s %8s %8s %8s %6s\n", "scene", "seed", "front_end", "refined",
              "stepped", "planned", "flown", "max_err", "wind_flown", "wind_err", "J_front", "J_plan", "rounds");
  for (const Plan& p : plans) {
    if (!p.exact) continue;
    const Flight* d = flight(p, "default");
    const Flight* w = flight(p, "wind 3 m/s + 1 cm noise");
    std::printf("%-9s %4lu %9.2f %9.2f %9.2f %9.2f %9.2f %8.2f %9.2f %8.2f %8.3f %8.3f %6d\n", p.scene.c_str(), p.seed,
                kMm * p.front_end_min_clearance_m, kMm * p.clearance.min_clearance_before_m,
                kMm * p.clearance.min_clearance_after_m, kMm * p.min_clearance_m, d ? kMm * d->min_clearance_m : NAN,
                d ? kMm * d->max_m : NAN, w ? kMm * w->min_clearance_m : NAN, w ? kMm * w->max_m : NAN,
                p.front_end_cost_over_rho, p.cost_over_rho, p.clearance.rounds);
  }
}

}  // namespace

int main(int argc, char** argv) try {
  int trials = 20;
  double time_s = 1.0, max_plan_time_s = 8.0;  // fly's defaults (--time, --max-plan-time)
  unsigned long first_seed = 1;
  bool check = false, ablation = false, slalom = false, per_plan = false;
  std::string json_path, scenes_arg = "forest,cave,corridor,walls", margin = "auto";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument("missing value after " + a);
      return argv[++i];
    };
    if (a == "--trials")
      trials = std::stoi(next());
    else if (a == "--time")
      time_s = std::stod(next());
    else if (a == "--max-plan-time")
      max_plan_time_s = std::stod(next());
    else if (a == "--first-seed")
      first_seed = std::stoul(next());
    else if (a == "--scenes")
      scenes_arg = next();
    else if (a == "--json")
      json_path = next();
    else if (a == "--margin")
      margin = next();
    else if (a == "--check")
      check = true;
    else if (a == "--ablation")
      ablation = true;
    else if (a == "--slalom")
      slalom = true;
    else if (a == "--per-plan")
      per_plan = true;
    else
      throw std::invalid_argument(
          "usage: " + std::string(argv[0]) +
          " [--trials N] [--first-seed K] [--time S] [--max-plan-time S] [--scenes a,b] [--margin auto|0] "
          "[--json FILE] [--check] [--ablation] [--slalom] [--per-plan]");
  }
  if (margin != "auto" && margin != "0") throw std::invalid_argument("--margin must be auto or 0");
  const double clearance_target_m = margin == "auto" ? optimization::ClearanceOptions::kAutoMarginCapM : 0.0;
  if (trials < 1 || !(time_s > 0.0) || !(max_plan_time_s >= time_s))
    throw std::invalid_argument("--trials must be >= 1, --time > 0 and --max-plan-time >= --time");
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);

  std::vector<Variant> variants = mainVariants();
  if (ablation) variants.insert(variants.end(), ablationVariants().begin(), ablationVariants().end());
  if (slalom) {
    flySlalom(variants);
    return 0;
  }
  std::vector<Plan> plans;
  std::vector<Flight> flights;
  const std::vector<std::string> scenes = split(scenes_arg);
  for (const std::string& scene : scenes)
    for (int k = 0; k < trials; ++k)
      plans.push_back(runTrial(scene, first_seed + k, time_s, max_plan_time_s, clearance_target_m, variants, flights));

  std::printf(
      "flight study: %d trials per scene (seeds %lu..%lu), fly --time %.2f --max-plan-time %.2f --margin %s, fly "
      "defaults\n\n",
      trials, first_seed, first_seed + trials - 1, time_s, max_plan_time_s, margin.c_str());
  std::printf("%-9s %6s %7s %10s %10s %7s %7s %7s %8s\n", "scene", "exact", "retried", "plan_clr", "plan_clr", "max_v",
              "max_a", "max_j", "J/rho");
  std::printf("%-9s %6s %7s %10s %10s %7s %7s %7s %8s\n", "", "", "", "min (m)", "median", "(m/s)", "(m/s2)", "(m/s3)",
              "median");
  bool ok = true;
  for (const std::string& scene : scenes) {
    std::vector<double> clr, v, acc, j, cost;
    int exact = 0, retried = 0;
    for (const Plan& p : plans) {
      if (p.scene != scene) continue;
      retried += p.attempts > 1 ? 1 : 0;
      if (!p.exact) continue;
      ++exact;
      clr.push_back(p.min_clearance_m);
      v.push_back(p.max_speed);
      acc.push_back(p.max_acc);
      j.push_back(p.max_jerk);
      cost.push_back(p.cost_over_rho);
    }
    std::printf("%-9s %3d/%-2d %7d %10.4f %10.4f %7.2f %7.2f %7.2f %8.3f\n", scene.c_str(), exact, trials, retried,
                least(clr), median(clr), worst(v), worst(acc), worst(j), median(cost));
    if (check && exact < trials) {
      std::printf("CHECK FAILED: %s: %d of %d trials have no exact plan within --max-plan-time\n", scene.c_str(),
                  trials - exact, trials);
      ok = false;
    }
  }

  std::printf("\n%-9s %-24s %4s %9s %9s %8s %9s %9s %9s %9s %8s\n", "scene", "variant", "n", "clr_min", "clr_med",
              "contacts", "rms_med", "rms_max", "max_med", "max_max", "near_med");
  std::printf("%-9s %-24s %4s %9s %9s %8s %9s %9s %9s %9s %8s\n", "", "", "", "(m)", "(m)", "", "(m)", "(m)", "(m)",
              "(m)", "(s)");
  std::map<std::string, double> default_rms;
  for (const std::string& scene : scenes) {
    for (const Variant& var : variants) {
      std::vector<double> clr, rms, mx, near;
      int contacts = 0;
      for (const Flight& f : flights) {
        if (f.scene != scene || f.variant != var.name) continue;
        clr.push_back(f.min_clearance_m);
        rms.push_back(f.rms_m);
        mx.push_back(f.max_m);
        near.push_back(f.near_s);
        contacts += f.min_clearance_m <= 0.0 ? 1 : 0;
      }
      std::printf("%-9s %-24s %4zu %9.4f %9.4f %8d %9.4f %9.4f %9.4f %9.4f %8.2f\n", scene.c_str(), var.name.c_str(),
                  rms.size(), least(clr), median(clr), contacts, median(rms), worst(rms), median(mx), worst(mx),
                  median(near));
      if (!check || rms.empty()) continue;
      if (var.name == "default") {
        default_rms[scene] = median(rms);
        if (worst(rms) > kMaxRmsM || worst(mx) > kMaxErrorM) {
          std::printf("CHECK FAILED: %s default flights: worst rms %.4f m (<= %.2f), worst max %.4f m (<= %.2f)\n",
                      scene.c_str(), worst(rms), kMaxRmsM, worst(mx), kMaxErrorM);
          ok = false;
        }
        if (contacts > 0) {
          std::printf("CHECK FAILED: %s default flights: %d contacts (flown min clearance %.4f m)\n", scene.c_str(),
                      contacts, least(clr));
          ok = false;
        }
      } else if (var.name == "no feed-forward" && !(median(rms) >= kNoFeedForwardWorseBy * default_rms[scene])) {
        std::printf("CHECK FAILED: %s without feed-forward: median rms %.4f m, not %.0fx the default's %.4f m\n",
                    scene.c_str(), median(rms), kNoFeedForwardWorseBy, default_rms[scene]);
        ok = false;
      }
    }
  }
  if (per_plan) printMarginChain(plans, flights);
  if (check && flights.empty()) {
    std::printf("CHECK FAILED: no planned trajectory to fly\n");
    ok = false;
  }

  if (!json_path.empty()) {
    nlohmann::json out = {{"command", "eval_sim_flight_study"}, {"trials", trials},         {"time_s", time_s},
                          {"max_plan_time_s", max_plan_time_s}, {"first_seed", first_seed}, {"margin", margin}};
    for (const Plan& p : plans)
      out["plans"].push_back({{"scene", p.scene},
                              {"seed", p.seed},
                              {"exact", p.exact},
                              {"plan_attempts", p.attempts},
                              {"plan_time_s", p.plan_time_s},
                              {"min_clearance_m", p.min_clearance_m},
                              {"max_speed", p.max_speed},
                              {"max_acc", p.max_acc},
                              {"max_jerk", p.max_jerk},
                              {"duration_s", p.duration_s},
                              {"cost_over_rho", p.cost_over_rho},
                              {"refined", p.refined},
                              {"front_end_min_clearance_m", p.front_end_min_clearance_m},
                              {"front_end_cost_over_rho", p.front_end_cost_over_rho},
                              {"front_end_trajectory", segmentsJson(p.front_end)},
                              {"clearance_step",
                               {{"attempted", p.clearance.attempted},
                                {"improved", p.clearance.improved},
                                {"rounds", p.clearance.rounds},
                                {"solves", p.clearance.solves},
                                {"min_clearance_before_m", p.clearance.min_clearance_before_m},
                                {"min_clearance_after_m", p.clearance.min_clearance_after_m},
                                {"cost_before", p.clearance.cost_before},
                                {"cost_after", p.clearance.cost_after}}}});
    for (const Flight& f : flights)
      out["flights"].push_back({{"scene", f.scene},
                                {"variant", f.variant},
                                {"seed", f.seed},
                                {"rms_tracking_error_m", f.rms_m},
                                {"max_tracking_error_m", f.max_m},
                                {"min_clearance_m", f.min_clearance_m},
                                {"time_near_obstacle_s", f.near_s},
                                {"closest_approach_t_s", f.closest_t_s},
                                {"motor_saturation_s", f.saturation_s}});
    std::ofstream(json_path) << out.dump(1) << "\n";
  }
  return ok ? 0 : 1;
} catch (const std::exception& e) {
  std::fprintf(stderr, "eval_sim_flight_study: %s\n", e.what());
  return 2;
}
