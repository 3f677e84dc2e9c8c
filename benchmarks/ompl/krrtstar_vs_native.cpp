// kRRT* (RO on and off) next to control::RRT and control::SST in one ompl::tools::Benchmark on a
// built-in scene; writes an OMPL log (version line fixed) for ompl_benchmark_statistics.
//
//   ompl_krrtstar_vs_native [--scene forest] [--seed 1] [--time 1] [--runs 10] [--out run.log]
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <cstdio>
#include <string>

#include "ompl_kino_ro/adapters/kino_benchmark.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"
#include "ompl_kino_ro/scenes/scene_generators.h"

using namespace ompl_kino_ro;

int main(int argc, char** argv) {
  std::string scene_name = "forest", out = "krrtstar_vs_native.log";
  unsigned long seed = 1;
  double time_s = 1.0;
  unsigned runs = 10;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--scene")
      scene_name = v;
    else if (k == "--seed")
      seed = std::stoul(v);
    else if (k == "--time")
      time_s = std::stod(v);
    else if (k == "--runs")
      runs = static_cast<unsigned>(std::stoul(v));
    else if (k == "--out")
      out = v;
    else {
      std::fprintf(stderr, "usage: %s [--scene NAME] [--seed N] [--time S] [--runs N] [--out LOG]\n", argv[0]);
      return 2;
    }
  }
  const scenes::Scene scene = scenes::makeScene(scene_name, seed);
  auto ss = adapters::makeSetup(scene);
  adapters::KinoBenchmark b(*ss, "krrtstar_vs_native_" + scene_name);
  const auto& si = ss->getSpaceInformation();
  auto ro = std::make_shared<planners::KinoRRTstar>(si);
  b.addPlanner(ro);
  auto no_ro = std::make_shared<planners::KinoRRTstar>(si);
  no_ro->setName("kRRTstar_noRO");
  no_ro->setRegionalOptimization(false);
  b.addPlanner(no_ro);
  b.addPlanner(std::make_shared<ompl::control::RRT>(si));
  b.addPlanner(std::make_shared<ompl::control::SST>(si));
  b.addExperimentParameter("scene_seed", "INTEGER", std::to_string(seed));
  b.addExperimentParameter("rho", "REAL", std::to_string(ss->rho()));
  b.useScoringEvent();
  ss->setPlanner(ro);
  b.benchmark(ompl::tools::Benchmark::Request(time_s, 4096.0, runs, 0.05, true, false, false));
  if (!b.saveResultsToFile(out.c_str())) return 1;
  std::printf("wrote %s\n", out.c_str());
  return 0;
}
