// The independent final check (evaluation::TrajectoryValidator) on real planned trajectories: the
// certified sweep (default) against the FCL-every-1-mm sampled check, side by side on the same
// trajectories (Google Benchmark).
//
//   bench_planners_final_check --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Setup (not timed): for forest, corridor and walls, seeds 1-3, kRRT* (RO on, seed = scene seed)
// plans for 1 s from the scene's start to its goal, with and without the refiner (forest
// trajectories last 18-21 s). Each benchmark
// validates one trajectory (limits, continuity, collision) per iteration; counters give the
// trajectory's duration and segments, the FCL queries of the check and whether it passed.
// BM_SweepOnly times the certified collision sweep alone (without the exact limit maxima).
#include <benchmark/benchmark.h>

#include <map>
#include <stdexcept>

#include "ompl_kino_ro/adapters/kino_setup.h"
#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/evaluation/certified_sweep.h"
#include "ompl_kino_ro/evaluation/trajectory_validator.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"
#include "ompl_kino_ro/scenes/scene_generators.h"

using namespace ompl_kino_ro;

namespace {

constexpr double kPlanTimeS = 1.0;

struct Case {
  std::shared_ptr<const collision::World> world;
  dynamics::DynamicLimits limits;
  core::PiecewiseTrajectory trajectory;
};

core::PiecewiseTrajectory plan(const scenes::Scene& scene, const dynamics::KinoState& start,
                               const dynamics::KinoState& goal, unsigned long seed, bool refine) {
  auto ss = adapters::makeSetup(scene, start, goal);
  auto planner = std::make_shared<planners::KinoRRTstar>(ss->getSpaceInformation());
  planner->setSeed(seed);
  planner->setRefine(refine);
  ss->setPlanner(planner);
  if (ss->solve(kPlanTimeS) != ompl::base::PlannerStatus::EXACT_SOLUTION || !ss->trajectoryPath())
    throw std::runtime_error("bench_planners_final_check: no exact solution for " + scene.name);
  return ss->trajectoryPath()->trajectory();
}

const Case& trajectoryCase(const std::string& type, unsigned long seed, bool refine) {
  static std::map<std::tuple<std::string, unsigned long, bool>, Case> cache;
  const auto key = std::make_tuple(type, seed, refine);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  const scenes::Scene scene = scenes::makeScene(type, seed);
  Case c;
  c.world = scenes::buildWorld(scene);
  const auto start = dynamics::KinoState::atRest(scene.start), goal = dynamics::KinoState::atRest(scene.goal);
  c.trajectory = plan(scene, start, goal, seed, refine);
  return cache.emplace(key, std::move(c)).first->second;
}

void BM_FinalCheck(benchmark::State& state, const std::string& type, unsigned long seed, bool refine, bool sampled) {
  const Case& c = trajectoryCase(type, seed, refine);
  evaluation::ValidationOptions o;
  if (sampled) o.collision_check = evaluation::ValidationOptions::CollisionCheck::kSampled;
  const evaluation::TrajectoryValidator validator(c.world, c.limits, o);
  evaluation::ValidationReport report;
  for (auto _ : state) {
    report = validator.validate(c.trajectory);
    benchmark::DoNotOptimize(report.valid);
  }
  state.counters["duration_s"] = c.trajectory.duration();
  state.counters["segments"] = static_cast<double>(c.trajectory.size());
  state.counters["fcl_queries"] = static_cast<double>(report.samples);
  state.counters["valid"] = report.valid;
}

// The collision part of the certified check alone (evaluation::certifiedSweep).
void BM_SweepOnly(benchmark::State& state, const std::string& type, unsigned long seed, bool refine) {
  const Case& c = trajectoryCase(type, seed, refine);
  evaluation::SweepResult r;
  for (auto _ : state) {
    r = evaluation::certifiedSweep(*c.world, c.trajectory);
    benchmark::DoNotOptimize(r.verdict);
  }
  state.counters["fcl_queries"] = static_cast<double>(r.queries);
  state.counters["free"] = r.free();
}

void registerAll() {
  for (const char* type : {"forest", "corridor", "walls"})
    for (unsigned long seed = 1; seed <= 3; ++seed)
      for (const bool refine : {false, true})
        for (const bool sampled : {false, true}) {
          const std::string name = std::string("BM_FinalCheck/") + type + "/seed" + std::to_string(seed) +
                                   (refine ? "/refined" : "/front_end") + (sampled ? "/sampled" : "/certified");
          benchmark::RegisterBenchmark(name.c_str(), BM_FinalCheck, type, seed, refine, sampled)
              ->Unit(benchmark::kMicrosecond);
        }
  for (unsigned long seed = 1; seed <= 3; ++seed)
    for (const bool refine : {false, true}) {
      const std::string name = "BM_SweepOnly/forest/seed" + std::to_string(seed) + (refine ? "/refined" : "/front_end");
      benchmark::RegisterBenchmark(name.c_str(), BM_SweepOnly, "forest", seed, refine)->Unit(benchmark::kMicrosecond);
    }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  registerAll();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
