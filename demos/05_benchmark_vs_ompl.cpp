// 05: compare kRRT* with OMPL's own kinodynamic planners through ompl::tools::Benchmark. One forest
// problem, three runs of 0.5 s per planner; every run is scored with the same numbers (KinoBenchmark:
// duration, J/ρ, exact limit maxima, clearance, independent validation). Writes demo_05.log; turn it
// into a database with OMPL's script:  ompl_benchmark_statistics demo_05.log -d demo_05.db
// Exits 1 if kRRT* solved none of its runs.
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/util/Console.h>
#include <cstdio>
#include <fstream>

#include "ompl_kino_ro/adapters/kino_benchmark.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"
#include "ompl_kino_ro/scenes/scene_generators.h"

int main() {
  using namespace ompl_kino_ro;
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  auto ss = adapters::makeSetup(scenes::makeScene("forest", 1));
  const auto& si = ss->getSpaceInformation();

  adapters::KinoBenchmark benchmark(*ss, "demo_05_forest");
  auto krrt = std::make_shared<planners::KinoRRTstar>(si);
  krrt->setName("kRRTstar");
  benchmark.addPlanner(krrt);
  benchmark.addPlanner(std::make_shared<ompl::control::RRT>(si));
  benchmark.addPlanner(std::make_shared<ompl::control::SST>(si));
  benchmark.useScoringEvent();
  ss->setPlanner(krrt);
  benchmark.benchmark(ompl::tools::Benchmark::Request(0.5, 4096.0, 3, 0.05, false, false, false));

  std::ofstream log("demo_05.log");
  if (!log || !benchmark.saveResultsToStream(log)) return 1;
  int krrt_solved = 0;
  for (const auto& planner : benchmark.getRecordedExperimentData().planners) {
    int solved = 0, validated = 0;
    for (const auto& run : planner.runs) {
      solved += run.count("solved BOOLEAN") && run.at("solved BOOLEAN") == "1";
      validated += run.count("validated BOOLEAN") && run.at("validated BOOLEAN") == "1";
    }
    std::printf("%-22s solved %d/%zu, exact and independently validated %d\n", planner.name.c_str(), solved,
                planner.runs.size(), validated);
    if (planner.name.find("kRRTstar") != std::string::npos) krrt_solved = validated;
  }
  std::printf("wrote demo_05.log\n");
  return krrt_solved > 0 ? 0 : 1;
}
