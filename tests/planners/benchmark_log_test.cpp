// kRRT* runs in ompl::tools::Benchmark next to control::RRT and control::SST on one SimpleSetup,
// and the log (with the OMPL version fixed) loads with ompl_benchmark_statistics.
#include <gtest/gtest.h>

#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "../adapters/adapters_test_util.h"
#include "ompl_kino_ro/adapters/kino_benchmark.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"

namespace ob = ompl::base;
namespace oc = ompl::control;
using namespace ompl_kino_ro;

namespace {
std::string run(const std::string& cmd) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[512];
  while (fgets(buf, sizeof buf, p)) out += buf;
  pclose(p);
  return out;
}
}  // namespace

TEST(Benchmark, KinoRRTstarNextToNativePlannersAndTheLogLoads) {
  auto ss = adapters::makeSetup(okr_test::wallWithGap(), dynamics::KinoState::atRest({2, 0, 1.5}),
                                dynamics::KinoState::atRest({18, 0, 1.5}));
  adapters::KinoBenchmark b(*ss, "kino_ctest");
  const auto& si = ss->getSpaceInformation();
  auto k = std::make_shared<planners::KinoRRTstar>(si);
  k->setRegionalOptimization(true);
  b.addPlanner(k);
  auto k_off = std::make_shared<planners::KinoRRTstar>(si);
  k_off->setName("kRRTstar_noRO");
  k_off->setRegionalOptimization(false);
  b.addPlanner(k_off);
  b.addPlanner(std::make_shared<oc::RRT>(si));
  b.addPlanner(std::make_shared<oc::SST>(si));
  b.addExperimentParameter("scene", "INTEGER", "0");
  b.useScoringEvent();
  ss->setPlanner(k);  // no stray default planner
  ompl::tools::Benchmark::Request req(0.3, 4096.0, 2, 0.05, false, false, false);
  b.benchmark(req);

  const std::string dir = std::string(OKR_BINARY_DIR) + "/tests";
  const std::string log = dir + "/kino_ctest.log", db = dir + "/kino_ctest.db";
  std::remove(db.c_str());
  ASSERT_TRUE(b.saveResultsToFile(log.c_str()));
  {
    std::ifstream in(log);
    std::string first;
    std::getline(in, first);
    EXPECT_EQ(first, "OMPL version 1.5.2");
  }
  // The kRRT* runs found exact, validated solutions on this easy problem.
  const auto& exp = b.getRecordedExperimentData();
  ASSERT_EQ(exp.planners.size(), 4u);
  for (std::size_t i = 0; i < 2; ++i)
    for (const auto& runp : exp.planners[i].runs) {
      EXPECT_EQ(runp.at("solved BOOLEAN"), "1") << exp.planners[i].name;
      EXPECT_EQ(runp.at("validated BOOLEAN"), "1") << exp.planners[i].name;
      EXPECT_EQ(runp.at("correct solution BOOLEAN"), "1") << exp.planners[i].name;
    }

  const std::string cmd = "/usr/bin/python3 /usr/bin/ompl_benchmark_statistics '" + log + "' -d '" + db + "' 2>&1";
  const int rc = std::system((cmd + " > /dev/null").c_str());
  ASSERT_EQ(rc, 0) << run(cmd);
  EXPECT_EQ(run("sqlite3 '" + db + "' 'SELECT COUNT(*) FROM runs;'"), "8\n");
  EXPECT_EQ(run("sqlite3 '" + db + "' 'SELECT version FROM experiments;'"),
            "OMPL 1.5.2\n");  // the script keeps "OMPL <version>"
  EXPECT_EQ(run("sqlite3 '" + db + "' \"SELECT COUNT(*) FROM plannerConfigs WHERE name LIKE '%kRRTstar%';\""), "2\n");
  // Progress properties made it into the progress table.
  EXPECT_NE(run("sqlite3 '" + db + "' 'SELECT COUNT(*) FROM progress;'"), "0\n");
}
