// Back-end study (issue 4, paper Table II): Proposed (Refiner) vs Base 1 (homotopy cost) vs
// Base 2 (fixed waypoints), in one run, on the same seeded front-end-like trajectories per scene
// (the steer chained through the scene's free space: tests/optimization/front_end_generator.h).
// Every success is re-validated independently (FCL every 1 ms, exact derivative maxima, end
// states, continuity); a failure must return its input unchanged.
//
//   eval_optimization_refiner --scenes forest,corridor --trajectories 300 --seed 1 --json backend.json
//
// Columns: time (ms, wall time of refine()), iterations (QP solves), length (m), ∫|j|² (m²/s⁵),
// success (%). Length and ∫j² are means over each method's successes and, in the "paired"
// block, over the trials where all three succeeded.

#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>

#include "../../tests/optimization/eval_support.h"
#include "../../tests/optimization/front_end_generator.h"
#include "../../tests/optimization/independent_check.h"
#include "ompl_kino_ro/optimization/base1_homotopy.h"
#include "ompl_kino_ro/optimization/base2_fixed_waypoints.h"
#include "ompl_kino_ro/optimization/proposed_refiner.h"
#include "ompl_kino_ro/scenes/scene_generators.h"

namespace {

using namespace ompl_kino_ro;

// Paper Table II ("Back-end comparison results"), F. / C. / W.: time ms, iterations, length m, ∫j², success %.
struct PaperRow {
  const char* method;
  double f[5], c[5], w[5];
};
const PaperRow kPaper[] = {
    {"Proposed", {0.27, 2.0, 64.1, 132.1, 97.33}, {0.84, 5.1, 71.7, 187.9, 94.00}, {0.79, 7.9, 66.8, 171.5, 89.33}},
    {"Base 1", {0.47, 8.1, 64.3, 215.3, 94.67}, {1.16, 10.9, 72.9, 584.8, 76.67}, {0.69, 10.9, 67.4, 437.2, 55.33}},
    {"Base 2", {0.58, 2.9, 64.9, 171.5, 97.00}, {1.71, 3.2, 72.9, 331.8, 88.33}, {1.04, 3.5, 67.8, 237.4, 95.67}},
};

struct Trial {
  bool success = false, independent_ok = true, unchanged_on_failure = true;
  double time_ms = 0, iterations = 0, length = 0, jerk = 0;
  std::string status;
};

Trial evaluate(const optimization::TrajectoryRefiner& refiner, const collision::World& w,
               const core::PiecewiseTrajectory& in, const dynamics::DynamicLimits& limits) {
  const optimization::RefineResult r = refiner.refine(in);
  Trial t;
  t.success = r.success;
  t.time_ms = 1e3 * r.time_s;
  t.iterations = r.iterations;
  t.status = optimization::toString(r.status);
  if (!r.success) {
    t.unchanged_on_failure = r.trajectory.size() == in.size();
    for (std::size_t k = 0; t.unchanged_on_failure && k < in.size(); ++k)
      t.unchanged_on_failure = r.trajectory.segments()[k].coeffs == in.segments()[k].coeffs &&
                               r.trajectory.segments()[k].duration == in.segments()[k].duration;
    return t;
  }
  t.length = r.trajectory.length();
  t.jerk = r.trajectory.jerkIntegral();
  const auto& a = r.trajectory.segments();
  const auto& b = in.segments();
  t.independent_ok =
      okr_test::independentCheck(w, r.trajectory, limits).ok() &&
      okr_test::stateDistance(dynamics::stateAt(a.front(), 0.0), dynamics::stateAt(b.front(), 0.0)) < 1e-9 &&
      okr_test::stateDistance(dynamics::stateAt(a.back(), a.back().duration),
                              dynamics::stateAt(b.back(), b.back().duration)) < 1e-9 &&
      okr_test::maxJunctionJump(r.trajectory) < 1e-9;
  return t;
}

double paramOr(const scenes::Scene& s, const std::string& key, double fallback) {
  const auto it = s.parameters.find(key);
  return it == s.parameters.end() ? fallback : it->second;
}

}  // namespace

int main(int argc, char** argv) try {
  const okr_test::Args args(argc, argv,
                            {{"scenes", "forest,corridor"},
                             {"trajectories", "300"},
                             {"seed", "1"},
                             {"segment-min", "2"},
                             {"segment-max", "5"},
                             {"json", ""}});
  okr_test::FrontEndOptions fo;
  fo.min_segment_m = args.num("segment-min");
  fo.max_segment_m = args.num("segment-max");
  const unsigned long seed = static_cast<unsigned long>(args.integer("seed"));
  const int count = static_cast<int>(args.integer("trajectories"));
  const dynamics::DynamicLimits limits;
  const double rho = 50.0;
  nlohmann::json out;
  out["command"] = "eval_optimization_refiner";
  out["seed"] = seed;
  out["front_end_segment_m"] = {fo.min_segment_m, fo.max_segment_m};
  const char* names[3] = {"Proposed", "Base 1", "Base 2"};
  for (const std::string& type : args.list("scenes")) {
    const scenes::Scene scene = scenes::makeScene(type, seed);
    const std::shared_ptr<const collision::World> w = scenes::buildWorld(scene);
    const optimization::ProposedRefiner proposed(w, limits, rho);
    const optimization::Base1Refiner base1(w, limits, rho);
    const optimization::Base2Refiner base2(w, limits, rho);
    const optimization::TrajectoryRefiner* refiners[3] = {&proposed, &base1, &base2};
    // Starts and goals as in the front-end benchmark (docs/reference.md §10.2): b ~ U(-range, range) shifts both in x.
    const double range = paramOr(scene, "start_goal.offset_range", 1.0);
    const Eigen::Vector3d s0(paramOr(scene, "start_goal.start_x", scene.start.x()),
                             paramOr(scene, "start_goal.start_y", scene.start.y()),
                             paramOr(scene, "start_goal.z", scene.start.z()));
    const Eigen::Vector3d g0(paramOr(scene, "start_goal.goal_x", scene.goal.x()),
                             paramOr(scene, "start_goal.goal_y", scene.goal.y()),
                             paramOr(scene, "start_goal.z", scene.goal.z()));
    std::mt19937_64 rng(seed * 104729u + 7u);
    std::uniform_real_distribution<double> offset(-range, range);
    std::vector<core::PiecewiseTrajectory> inputs;
    std::vector<double> input_jerk, input_length, input_segments;
    int attempts = 0;
    while (static_cast<int>(inputs.size()) < count && attempts < 4 * count) {
      ++attempts;
      const double b = offset(rng);
      const auto t = okr_test::makeFrontEnd(w, s0 + Eigen::Vector3d(b, 0, 0), g0 + Eigen::Vector3d(b, 0, 0), rng, fo);
      if (!t || t->size() < 2) continue;
      inputs.push_back(*t);
      input_jerk.push_back(t->jerkIntegral());
      input_length.push_back(t->length());
      input_segments.push_back(double(t->size()));
    }
    std::vector<Trial> trials[3];
    for (const auto& in : inputs)
      for (int m = 0; m < 3; ++m) trials[m].push_back(evaluate(*refiners[m], *w, in, limits));

    std::printf("\n== %s (seed %lu): %zu front-ends (of %d attempts), mean %.1f segments, length %.1f m, ∫j² %.1f\n",
                type.c_str(), seed, inputs.size(), attempts, okr_test::summarize(input_segments).mean,
                okr_test::summarize(input_length).mean, okr_test::summarize(input_jerk).mean);
    std::printf("%-9s %9s %9s %9s %7s %9s %10s %9s %7s %7s | paired: %9s %10s\n", "method", "t_mean ms", "t_med ms",
                "t_p90 ms", "iter", "length m", "∫j²", "success%", "indep.x", "input≠", "length m", "∫j²");
    const std::size_t n = inputs.size();
    for (int m = 0; m < 3; ++m) {
      std::vector<double> t, it, len, jerk, plen, pjerk;
      int ok = 0, bad = 0, changed = 0;
      std::map<std::string, int> statuses;
      for (std::size_t i = 0; i < n; ++i) {
        const Trial& tr = trials[m][i];
        t.push_back(tr.time_ms);
        it.push_back(tr.iterations);
        statuses[tr.status]++;
        if (!tr.unchanged_on_failure) ++changed;
        if (!tr.success) continue;
        ++ok;
        if (!tr.independent_ok) ++bad;
        len.push_back(tr.length);
        jerk.push_back(tr.jerk);
        if (trials[0][i].success && trials[1][i].success && trials[2][i].success) {
          plen.push_back(tr.length);
          pjerk.push_back(tr.jerk);
        }
      }
      const auto ts = okr_test::summarize(t);
      const double rate = n ? 100.0 * ok / double(n) : 0.0;
      std::printf("%-9s %9.3f %9.3f %9.3f %7.2f %9.1f %10.1f %9.2f %7d %7d | %17.1f %10.1f\n", names[m], ts.mean,
                  ts.median, ts.p90, okr_test::summarize(it).mean, okr_test::summarize(len).mean,
                  okr_test::summarize(jerk).mean, rate, bad, changed, okr_test::summarize(plen).mean,
                  okr_test::summarize(pjerk).mean);
      out["scenes"][type][names[m]] = {{"time_ms", {{"mean", ts.mean}, {"median", ts.median}, {"p90", ts.p90}}},
                                       {"iterations_mean", okr_test::summarize(it).mean},
                                       {"length_m_mean", okr_test::summarize(len).mean},
                                       {"jerk_integral_mean", okr_test::summarize(jerk).mean},
                                       {"paired_length_m_mean", okr_test::summarize(plen).mean},
                                       {"paired_jerk_integral_mean", okr_test::summarize(pjerk).mean},
                                       {"paired_trials", plen.size()},
                                       {"success_rate", rate / 100.0},
                                       {"independent_check_failures", bad},
                                       {"failures_not_returning_input", changed},
                                       {"statuses", statuses}};
    }
    const char* col = type == "forest" ? "F" : type == "cave" ? "C" : "W";
    std::printf("paper (%s.):\n", col);
    for (const PaperRow& p : kPaper) {
      const double* v = type == "forest" ? p.f : type == "cave" ? p.c : p.w;
      std::printf("%-9s %9.2f %9s %9s %7.1f %9.1f %10.1f %9.2f\n", p.method, v[0], "", "", v[1], v[2], v[3], v[4]);
    }
    out["scenes"][type]["inputs"] = {{"count", n},
                                     {"attempts", attempts},
                                     {"segments_mean", okr_test::summarize(input_segments).mean},
                                     {"length_m_mean", okr_test::summarize(input_length).mean},
                                     {"jerk_integral_mean", okr_test::summarize(input_jerk).mean}};
  }
  if (!args.str("json").empty()) {
    std::ofstream(args.str("json")) << out.dump(2) << "\n";
    std::printf("wrote %s\n", args.str("json").c_str());
  }
  return 0;
} catch (const std::exception& e) {
  std::cerr << e.what() << "\n";
  return 2;
}
