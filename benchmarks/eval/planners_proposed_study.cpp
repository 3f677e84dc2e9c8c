// The Proposed back-end's variants on the same kRRT* front-ends (paired): success (the refiner's
// and the independent check's), QP solves, refine wall and thread-CPU time, ∫j², and Base 2 on the
// same front-ends for a side-by-side ratio.
//
//   eval_planners_proposed_study --trials 20 --scenes forest,cave,corridor --variants paper,split:0.5 --json p.json
//
// A variant is `paper` (one QP piece per front-end segment) or `split:S` (pieces of at most S s),
// optionally with `+march` (every iterate marched whole, no incremental check), `+halfspace` (the
// incremental check also tries the half-space certificate), `+papermirror` (the paper's reflection
// instead of the later one), `+clip` (attracting windows clipped to their piece), `+fineexit`
// (collision exits searched in 1 mm steps), `+certified` (no sampled collision search: every
// iterate checked by the certified checker), `+slow` (limits met by slowing a rest-to-rest iterate,
// not by enlarging and re-solving), `+certifyall` (iterates over the limits certified too), `+push:M` (attracting
// points pushed M m out of the obstacle) or `+window:S` (another window half-width). Per trial: kRRT* (`--time` s, as
// `ompl_kino_ro plan` makes it) gives the front-end; each refiner runs `--repeats` times, interleaved, and its times
// are the medians of those.

#include <ompl/util/Console.h>

#include <cstdio>
#include <exception>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../../tests/optimization/eval_support.h"
#include "ompl_kino_ro/evaluation/trajectory_validator.h"
#include "ompl_kino_ro/optimization/base2_fixed_waypoints.h"
#include "ompl_kino_ro/optimization/proposed_refiner.h"
#include "plan_front_end.h"

using namespace ompl_kino_ro;

namespace {

struct Variant {
  std::string name;
  optimization::ProposedRefinerOptions options;
};

Variant parseVariant(const std::string& text) {
  Variant v{text, {}};
  std::string rest = text;
  auto take = [&rest](const std::string& suffix) {
    const std::size_t at = rest.find(suffix);
    if (at == std::string::npos) return false;
    rest.erase(at, suffix.size());
    return true;
  };
  if (take("+march")) v.options.incremental_check = false;
  if (take("+certified")) v.options.sampled_collision_search = false;
  if (take("+slow")) v.options.time_scale_at_rest = true;
  if (take("+certifyall")) v.options.certify_only_within_limits = false;
  if (take("+halfspace")) v.options.half_space_certificate = true;
  if (take("+papermirror")) v.options.later_mirror_rule = false;
  if (take("+fineexit")) v.options.exit_step_m = 0.0;
  if (take("+clip")) v.options.carry_windows = false;
  for (std::size_t at = rest.find("+push:"); at != std::string::npos; at = rest.find("+push:")) {
    std::size_t end = rest.find('+', at + 1);
    if (end == std::string::npos) end = rest.size();
    v.options.normal_push_m = std::stod(rest.substr(at + 6, end - at - 6));
    rest.erase(at, end - at);
  }
  for (std::size_t at = rest.find("+window:"); at != std::string::npos; at = rest.find("+window:")) {
    std::size_t end = rest.find('+', at + 1);
    if (end == std::string::npos) end = rest.size();
    v.options.window_s = std::stod(rest.substr(at + 8, end - at - 8));
    rest.erase(at, end - at);
  }
  if (rest == "paper") return v;
  if (rest.rfind("split:", 0) == 0) {
    v.options.max_piece_s = std::stod(rest.substr(6));
    return v;
  }
  throw std::invalid_argument("unknown variant '" + text +
                              "' (paper or split:S with +march, +certified, +slow, +certifyall, +push:M, +halfspace, "
                              "+papermirror, +clip, +fineexit, +window:S)");
}

struct Tally {
  int trials = 0, successes = 0, invalid = 0;
  std::vector<double> wall_ms, cpu_ms, iterations, jerk;
  std::map<std::string, int> failures;
};

double median(std::vector<double> v) { return okr_test::summarize(std::move(v)).median; }

}  // namespace

int main(int argc, char** argv) try {
  const okr_test::Args args(argc, argv,
                            {{"trials", "20"},
                             {"first-seed", "1"},
                             {"time", "1.0"},
                             {"repeats", "3"},
                             {"scenes", "forest,cave,corridor"},
                             {"variants", "paper,split:0.5"},
                             {"json", ""}});
  ::ompl::msg::setLogLevel(::ompl::msg::LOG_WARN);
  const int repeats = static_cast<int>(args.integer("repeats"));
  if (repeats < 1) throw std::invalid_argument("--repeats must be >= 1");
  std::vector<Variant> variants;
  for (const std::string& v : args.list("variants")) variants.push_back(parseVariant(v));
  nlohmann::json all = nlohmann::json::array();
  std::printf(
      "| scene | method | trials | success | independent-check failures | iterations | wall ms median / mean | cpu ms "
      "median / mean | ∫j² (successes) | failures |\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& scene_name : args.list("scenes")) {
    std::vector<Tally> tallies(variants.size() + 1);  // the last one is Base 2
    for (long i = 0; i < args.integer("trials"); ++i) {
      const unsigned long seed = static_cast<unsigned long>(args.integer("first-seed") + i);
      const okr_eval::PlannedFrontEnd planned = okr_eval::planFrontEnd(scene_name, seed, args.num("time"));
      const core::PiecewiseTrajectory& front = planned.front_end;
      if (front.size() < 2) continue;
      const adapters::KinoSetup* ss = planned.run.setup.get();
      const auto world = ss->world();
      const evaluation::TrajectoryValidator validator(world, ss->limits());
      std::vector<std::unique_ptr<optimization::TrajectoryRefiner>> refiners;
      for (const Variant& v : variants)
        refiners.push_back(std::make_unique<optimization::ProposedRefiner>(world, ss->limits(), ss->rho(), v.options));
      refiners.push_back(std::make_unique<optimization::Base2Refiner>(world, ss->limits(), ss->rho()));
      std::vector<std::vector<double>> wall(refiners.size()), cpu(refiners.size());
      std::vector<optimization::RefineResult> last(refiners.size());
      for (int r = 0; r < repeats; ++r)
        for (std::size_t k = 0; k < refiners.size(); ++k) {
          last[k] = refiners[k]->refine(front);
          wall[k].push_back(1e3 * last[k].time_s);
          cpu[k].push_back(1e3 * last[k].cpu_time_s);
        }
      nlohmann::json row = {{"scene", scene_name}, {"seed", seed}, {"segments", front.size()}};
      for (std::size_t k = 0; k < refiners.size(); ++k) {
        const optimization::RefineResult& res = last[k];
        const bool valid = res.success && validator.validate(res.trajectory).valid;
        Tally& t = tallies[k];
        ++t.trials;
        t.successes += valid ? 1 : 0;
        t.invalid += res.success && !valid ? 1 : 0;
        if (!res.success) ++t.failures[optimization::toString(res.status)];
        t.wall_ms.push_back(median(wall[k]));
        t.cpu_ms.push_back(median(cpu[k]));
        t.iterations.push_back(res.iterations);
        if (valid) t.jerk.push_back(res.trajectory.jerkIntegral());
        const std::string name = k < variants.size() ? variants[k].name : "Base2";
        row[name] = {{"success", valid},
                     {"status", optimization::toString(res.status)},
                     {"iterations", res.iterations},
                     {"enlargements", res.enlargements},
                     {"attracting_points", res.attracting_points},
                     {"wall_ms", median(wall[k])},
                     {"cpu_ms", median(cpu[k])}};
      }
      all.push_back(row);
    }
    for (std::size_t k = 0; k < tallies.size(); ++k) {
      const Tally& t = tallies[k];
      const auto w = okr_test::summarize(t.wall_ms), c = okr_test::summarize(t.cpu_ms),
                 it = okr_test::summarize(t.iterations), j = okr_test::summarize(t.jerk);
      std::string failures;
      for (const auto& [status, count] : t.failures) failures += status + " " + std::to_string(count) + " ";
      std::printf("| %s | %s | %d | %.1f %% | %d | %.2f | %.3f / %.3f | %.3f / %.3f | %.1f | %s|\n", scene_name.c_str(),
                  k < variants.size() ? variants[k].name.c_str() : "Base2", t.trials,
                  t.trials ? 100.0 * t.successes / t.trials : 0.0, t.invalid, it.mean, w.median, w.mean, c.median,
                  c.mean, j.mean, failures.c_str());
    }
    std::fflush(stdout);
  }
  if (!args.str("json").empty()) std::ofstream(args.str("json")) << all.dump(1) << "\n";
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "%s\n", e.what());
  return 2;
}
