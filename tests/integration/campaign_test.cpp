// scripts/campaign with a tiny frontend suite (one scene, 0.1 s budgets): a two-shard GNU parallel campaign
// merges every trial exactly once; a rerun after a killed shard resumes it and leaves the finished shard
// alone; bench --resume keeps complete logs (docs/benchmark.md § Campaigns).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../support/test_budget.h"
#include "bench_support.h"
#include "cli_runner.h"

namespace {

namespace fs = std::filesystem;

using okr_test::CliRun;
using okr_test::query;
using okr_test::readFile;
using okr_test::run;
using okr_test::shell;
using okr_test::tempDir;

const std::string kCampaign = "/usr/bin/python3 '" + std::string(OKR_SOURCE_DIR) + "/scripts/campaign'";
/// The frontend suite's planners: kRRT* and kFMT* with and without RO, OMPL's control RRT, SST, KPIECE1,
/// EST, PDST, and the three geometric pipelines (RRT*, Informed RRT*, BIT*).
constexpr int kFrontendPlanners = 12;
const std::string kRuns =
    "FROM runs r JOIN experiments e ON r.experimentid = e.id JOIN plannerConfigs p ON r.plannerid = p.id";

/// The campaign command for `runs` seeds of the forest in two shards, bench at `bin`.
/// `options` go to the campaign (e.g. --no-figures).
std::string tinyCampaign(const fs::path& out, int runs, const std::string& bin = OKR_CLI,
                         const std::string& options = "") {
  return kCampaign + " --suite frontend --scenes forest --runs " + std::to_string(runs) +
         " --shards 2 --jobs 2 --progress-every 1 " + options + " --bin '" + bin + "' --out '" + out.string() +
         "' -- --time " + okr_test::budgetArg(0.1) +
         " --kastar-time 0";  // kinodynamic A* off: the campaign's mechanics, fast
}

/// How many (seed, planner) pairs of the merged database have `op` runs, e.g. "= 1" or "<> 1".
std::string pairsWithRuns(const fs::path& db, const std::string& op) {
  return query(db, "SELECT COUNT(*) FROM (SELECT e.scene_seed, p.name, COUNT(*) AS c " + kRuns +
                       " GROUP BY e.scene_seed, p.name) WHERE c " + op);
}

std::string seedsIn(const fs::path& db) {
  return query(db, "SELECT GROUP_CONCAT(scene_seed) FROM (SELECT scene_seed FROM experiments ORDER BY scene_seed)");
}

TEST(Campaign, TwoShardsMergeEveryTrialExactlyOnce) {
  const fs::path d = tempDir("campaign_two_shards");
  const CliRun r = shell(tinyCampaign(d, 2));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("2/2 trials (100.0 %)"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(d / "shards/1/frontend-forest-seed-1.log"));
  EXPECT_TRUE(fs::exists(d / "shards/2/frontend-forest-seed-2.log"));
  const fs::path db = d / "merged/benchmark.db";
  ASSERT_TRUE(fs::exists(db)) << r.output;
  EXPECT_EQ(seedsIn(db), "1,2");
  EXPECT_EQ(query(db, "SELECT COUNT(*) FROM runs"), std::to_string(2 * kFrontendPlanners));
  EXPECT_EQ(pairsWithRuns(db, "= 1"), std::to_string(2 * kFrontendPlanners));  // 2 seeds
  EXPECT_EQ(pairsWithRuns(db, "<> 1"), "0");
  EXPECT_TRUE(fs::exists(d / "merged/report.md"));

  // The merge check fails on a trial counted twice and on a missing one.
  fs::copy_file(d / "shards/1/frontend-forest-seed-1.log", d / "shards/2/frontend-forest-seed-1.log");
  const CliRun twice = shell(kCampaign + " --merge-only --out '" + d.string() + "'");
  EXPECT_EQ(twice.status, 1) << twice.output;
  EXPECT_NE(twice.output.find("frontend-forest-seed-1.log is in shards 1 and 2"), std::string::npos) << twice.output;
  fs::remove(d / "shards/2/frontend-forest-seed-1.log");
  fs::remove(d / "shards/2/frontend-forest-seed-2.log");
  const CliRun missing = shell(kCampaign + " --merge-only --out '" + d.string() + "'");
  EXPECT_EQ(missing.status, 1) << missing.output;
  EXPECT_NE(missing.output.find("frontend-forest-seed-2: missing in shard 2"), std::string::npos) << missing.output;
}

TEST(Campaign, RerunResumesTheKilledShardOnly) {
  const fs::path d = tempDir("campaign_resume");
  // A bench that is killed (SIGKILL) in shard 2 once that shard's first trial log is complete.
  const fs::path crashing = d.parent_path() / "campaign_resume_crashing_bench.sh";
  std::ofstream(crashing) << "#!/bin/bash\n"
                          << "case \" $* \" in *\" --shard 2/2 \"*)\n"
                          << "  '" << OKR_CLI << "' \"$@\" & pid=$!\n"
                          << "  while kill -0 $pid 2>/dev/null && [ ! -e '"
                          << (d / "shards/2/frontend-forest-seed-2.log").string() << "' ]; do sleep 0.02; done\n"
                          << "  kill -9 $pid; exit 137 ;;\n"
                          << "esac\n"
                          << "exec '" << OKR_CLI << "' \"$@\"\n";
  fs::permissions(crashing, fs::perms::owner_all);
  const CliRun first = shell(tinyCampaign(d, 4, crashing.string()));
  ASSERT_EQ(first.status, 1) << first.output;
  EXPECT_NE(first.output.find("shard 2/2 failed"), std::string::npos) << first.output;
  ASSERT_TRUE(fs::exists(d / "shards/1/DONE"));
  ASSERT_FALSE(fs::exists(d / "shards/2/DONE"));
  ASSERT_TRUE(fs::exists(d / "shards/2/frontend-forest-seed-2.log"));
  EXPECT_FALSE(fs::exists(d / "merged/benchmark.db"));
  const fs::path shard1_log = d / "shards/1/frontend-forest-seed-1.log",
                 kept_log = d / "shards/2/frontend-forest-seed-2.log";
  const auto shard1_time = fs::last_write_time(shard1_log), kept_time = fs::last_write_time(kept_log);
  const std::string shard1_out = readFile(d / "shards/1/bench.out");
  // A partial file of a trial interrupted while it was written is ignored and rewritten.
  std::ofstream(d / "shards/2/frontend-forest-seed-4.log.tmp") << "Experiment frontend-forest-seed-4\ntrunc";

  const CliRun second = shell(tinyCampaign(d, 4, OKR_CLI, "--no-figures"));
  ASSERT_EQ(second.status, 0) << second.output;
  EXPECT_NE(second.output.find("shard(s) 1 of 2 finished before: not rerun"), std::string::npos) << second.output;
  EXPECT_EQ(readFile(d / "shards/1/bench.out"), shard1_out);
  EXPECT_EQ(fs::last_write_time(shard1_log), shard1_time);
  EXPECT_EQ(fs::last_write_time(kept_log), kept_time);
  EXPECT_NE(readFile(d / "shards/2/bench.out").find("frontend-forest-seed-2: kept (--resume)"), std::string::npos);
  const fs::path db = d / "merged/benchmark.db";
  EXPECT_EQ(seedsIn(db), "1,2,3,4");
  EXPECT_EQ(pairsWithRuns(db, "= 1"), std::to_string(4 * kFrontendPlanners));  // 4 seeds
  EXPECT_EQ(pairsWithRuns(db, "<> 1"), "0");

  // Another configuration in the same folder is refused.
  const CliRun other = shell(tinyCampaign(d, 5));
  EXPECT_EQ(other.status, 2) << other.output;
  EXPECT_NE(other.output.find("another configuration"), std::string::npos) << other.output;
}

TEST(Campaign, BenchResumeKeepsCompleteLogsAndRunsTheRest) {
  const fs::path d = tempDir("campaign_bench_resume");
  const std::string cmd = "bench --suite frontend --scenes forest --runs 2 --time " + okr_test::budgetArg(0.1) +
                          " --no-report --out " + d.string();
  ASSERT_EQ(run(cmd).status, 0);
  const std::string seed1 = readFile(d / "frontend-forest-seed-1.log");
  fs::remove(d / "frontend-forest-seed-2.log");
  const CliRun r = run(cmd + " --resume");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("frontend-forest-seed-1: kept (--resume)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 experiment log(s) written, 0 skipped, 1 kept"), std::string::npos) << r.output;
  EXPECT_EQ(readFile(d / "frontend-forest-seed-1.log"), seed1);
  EXPECT_TRUE(fs::exists(d / "frontend-forest-seed-2.log"));
  EXPECT_FALSE(fs::exists(d / "frontend-forest-seed-2.log.tmp"));
}

TEST(Campaign, BadArgumentsAreUsageErrors) {
  const fs::path d = tempDir("campaign_bad");
  for (const char* bad :
       {"--suite frontend --runs 2 --shards 3", "--suite frontend --runs 2", "--suite nope --runs 2 --shards 1",
        "--suite frontend --runs 2 --shards 2 -- --shard 1/2", "--suite frontend --runs 0 --shards 1"}) {
    const CliRun r = shell(kCampaign + " " + bad + " --out '" + d.string() + "/x'");
    EXPECT_EQ(r.status, 2) << bad << ": " << r.output;
  }
  EXPECT_FALSE(fs::exists(d / "x/shards"));
}

}  // namespace
