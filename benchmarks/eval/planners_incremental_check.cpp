// The Proposed back-end with the incremental iterate check (collision::IncrementalChecker, the
// default), with it seeded by a march of the front-end, and marching every iterate, paired on the
// same kRRT* front-ends: the results must be identical (status, iterations, every coefficient), and
// the times are compared.
//
//   eval_planners_incremental_check --trials 100 --scenes forest,cave,corridor,walls --repeats 5 --json inc.json
//
// Per trial: kRRT* (`--time` s, as `ompl_kino_ro plan` makes it) gives the front-end; each refiner
// runs `--repeats` times, interleaved, and its time is the median of those wall times.

#include <ompl/util/Console.h>

#include <cstdio>
#include <exception>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../../tests/optimization/eval_support.h"
#include "ompl_kino_ro/optimization/proposed_refiner.h"
#include "plan_front_end.h"

using namespace ompl_kino_ro;

namespace {

bool sameResult(const optimization::RefineResult& a, const optimization::RefineResult& b) {
  if (a.success != b.success || a.status != b.status || a.iterations != b.iterations ||
      a.enlargements != b.enlargements || a.trajectory.size() != b.trajectory.size())
    return false;
  for (std::size_t k = 0; k < a.trajectory.size(); ++k)
    if (a.trajectory.segments()[k].duration != b.trajectory.segments()[k].duration ||
        a.trajectory.segments()[k].coeffs != b.trajectory.segments()[k].coeffs)
      return false;
  return true;
}

double medianTimeMs(std::vector<double> v) { return 1e3 * okr_test::summarize(std::move(v)).median; }

}  // namespace

int main(int argc, char** argv) try {
  const okr_test::Args args(argc, argv,
                            {{"trials", "20"},
                             {"first-seed", "1"},
                             {"time", "1.0"},
                             {"repeats", "5"},
                             {"scenes", "forest,cave,corridor,walls"},
                             {"json", ""}});
  ::ompl::msg::setLogLevel(::ompl::msg::LOG_WARN);
  const int repeats = static_cast<int>(args.integer("repeats"));
  if (repeats < 1) throw std::invalid_argument("--repeats must be >= 1");
  nlohmann::json all = nlohmann::json::array();
  std::printf(
      "| scene | trials | identical | success | iterations | marched ms median / mean | incremental ms median / "
      "mean | seeded ms median / mean | march / incremental: ratio of medians, paired median |\n"
      "|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& scene_name : args.list("scenes")) {
    int trials = 0, identical = 0, successes = 0;
    std::vector<double> march_ms, inc_ms, seeded_ms, ratio, iterations;
    for (long i = 0; i < args.integer("trials"); ++i) {
      const unsigned long seed = static_cast<unsigned long>(args.integer("first-seed") + i);
      const okr_eval::PlannedFrontEnd planned = okr_eval::planFrontEnd(scene_name, seed, args.num("time"));
      const core::PiecewiseTrajectory& front = planned.front_end;
      if (front.size() < 2) continue;
      const adapters::KinoSetup* ss = planned.run.setup.get();
      const auto world = ss->world();
      optimization::ProposedRefinerOptions marching, seeded;
      marching.incremental_check = false;
      seeded.remember_front_end = true;
      const optimization::ProposedRefiner incremental(world, ss->limits(), ss->rho()),
          with_seed(world, ss->limits(), ss->rho(), seeded), without(world, ss->limits(), ss->rho(), marching);
      std::vector<double> a, b, c;
      optimization::RefineResult ra, rb, rc;
      for (int r = 0; r < repeats; ++r) {
        rb = without.refine(front);
        ra = incremental.refine(front);
        rc = with_seed.refine(front);
        a.push_back(ra.time_s);
        b.push_back(rb.time_s);
        c.push_back(rc.time_s);
      }
      ++trials;
      const bool same = sameResult(ra, rb) && sameResult(rc, rb);
      identical += same ? 1 : 0;
      successes += ra.success ? 1 : 0;
      iterations.push_back(ra.iterations);
      const double ta = medianTimeMs(a), tb = medianTimeMs(b), tc = medianTimeMs(c);
      inc_ms.push_back(ta);
      march_ms.push_back(tb);
      seeded_ms.push_back(tc);
      ratio.push_back(tb / ta);
      all.push_back({{"scene", scene_name},
                     {"seed", seed},
                     {"segments", front.size()},
                     {"identical", same},
                     {"success", ra.success},
                     {"iterations", ra.iterations},
                     {"incremental_ms", ta},
                     {"seeded_ms", tc},
                     {"marched_ms", tb}});
    }
    const auto m = okr_test::summarize(march_ms), t = okr_test::summarize(inc_ms), sd = okr_test::summarize(seeded_ms),
               q = okr_test::summarize(ratio), it = okr_test::summarize(iterations);
    std::printf("| %s | %d | %d | %d | %.2f | %.3f / %.3f | %.3f / %.3f | %.3f / %.3f | %.2f, %.2f |\n",
                scene_name.c_str(), trials, identical, successes, it.mean, m.median, m.mean, t.median, t.mean,
                sd.median, sd.mean, m.median / t.median, q.median);
    std::fflush(stdout);
  }
  if (!args.str("json").empty()) std::ofstream(args.str("json")) << all.dump(1) << "\n";
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "%s\n", e.what());
  return 2;
}
