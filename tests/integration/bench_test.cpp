// `ompl_kino_ro bench` with tiny settings: logs, the ompl_benchmark_statistics database, report.md,
// shards, and usage errors (docs/cli.md § bench; docs/benchmark.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../support/test_budget.h"
#include "bench_support.h"
#include "cli_runner.h"

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

using okr_test::CliRun;
using okr_test::query;
using okr_test::readFile;
using okr_test::run;
using okr_test::shell;
using okr_test::tempDir;

/// query() of the `solved` column of the (first) run of the planner named `name` in plannerConfigs.
std::string solvedOf(const fs::path& db, const std::string& name) {
  return query(db,
               "SELECT solved FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id WHERE p.name = '" + name + "'");
}

std::vector<std::string> logsIn(const fs::path& d) {
  std::vector<std::string> logs;
  for (const auto& e : fs::directory_iterator(d))
    if (e.path().extension() == ".log") logs.push_back(e.path().filename().string());
  std::sort(logs.begin(), logs.end());
  return logs;
}

TEST(Bench, FrontendWritesLogsDatabaseAndReport) {
  const fs::path d = tempDir("bench_frontend");
  const CliRun r = run("bench --suite frontend --scenes forest --runs 2 --time " + okr_test::budgetArg(0.2) +
                       " --kastar-time " + okr_test::budgetArg(20) + " --out " + d.string());
  ASSERT_EQ(r.status, 0) << r.output;
  // The kinodynamic A* runs in a second Benchmark of the same experiment (its own budget).
  EXPECT_EQ(logsIn(d), (std::vector<std::string>{"frontend-forest-seed-1-kastar.log", "frontend-forest-seed-1.log",
                                                 "frontend-forest-seed-2-kastar.log", "frontend-forest-seed-2.log"}));
  const fs::path db = d / "benchmark.db";
  ASSERT_TRUE(fs::exists(db)) << r.output;
  EXPECT_EQ(query(db, "SELECT COUNT(*) FROM experiments"), "4");
  EXPECT_EQ(query(db, "SELECT COUNT(DISTINCT name) FROM experiments"), "2");
  EXPECT_EQ(query(db, "SELECT GROUP_CONCAT(name) FROM (SELECT DISTINCT name FROM plannerConfigs ORDER BY name)"),
            "control_EST,control_KPIECE1,control_PDST,control_RRT,control_SST,control_kAstar,control_kFMTstar_RO,"
            "control_kFMTstar_noRO,control_kRRTstar_RO,control_kRRTstar_noRO,control_pipeline_BITstar,"
            "control_pipeline_InformedRRTstar,control_pipeline_RRTstar");
  EXPECT_EQ(query(db, "SELECT COUNT(*) FROM runs"), "26");
  // Every row's logs are in the one database: each planner ran once per trial seed.
  EXPECT_EQ(query(db,
                  "SELECT COUNT(*) FROM (SELECT p.name, COUNT(*) AS n FROM runs r JOIN plannerConfigs p ON "
                  "r.plannerid = p.id GROUP BY p.name HAVING n = 2)"),
            "13");
  EXPECT_EQ(query(db, "SELECT MIN(version) FROM experiments"), "OMPL 1.5.2");
  // Every kRRT* run finds the forest's easy solution within 0.2 s and it is validated.
  EXPECT_EQ(query(db,
                  "SELECT SUM(validated) FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id "
                  "WHERE p.name LIKE '%kRRTstar%'"),
            "4");
  EXPECT_EQ(query(db,
                  "SELECT SUM(validated) FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id "
                  "WHERE p.name LIKE '%kAstar%'"),
            "2");
  const std::string report = readFile(d / "report.md");
  EXPECT_NE(report.find("46.5"), std::string::npos) << report;
  EXPECT_NE(report.find("ours kAstar"), std::string::npos) << report;
  // The paper's five front-end rows all have ours beside them now (kFMT* with and without RO).
  EXPECT_NE(report.find("ours kFMTstar_RO"), std::string::npos) << report;
  EXPECT_NE(report.find("ours kFMTstar_noRO"), std::string::npos) << report;
  EXPECT_NE(report.find("paper kFMT*-w/ (Row 3)"), std::string::npos) << report;
  EXPECT_EQ(report.find("not implemented"), std::string::npos) << report;
  EXPECT_NE(report.find("i7-6700"), std::string::npos);
  EXPECT_TRUE(fs::exists(d / "frontend_success.png"));
  EXPECT_TRUE(fs::exists(d / "frontend_time.png"));
  // The best-known costs: per trial, kA*'s validated cost/ρ, the database's figure.
  EXPECT_NE(report.find("Best-known cost per trial"), std::string::npos) << report;
  const nlohmann::json best = nlohmann::json::parse(readFile(d / "best_known_costs.json"));
  ASSERT_EQ(best["trials"].size(), 2u);
  for (const auto& t : best["trials"]) {
    EXPECT_EQ(t["scene"], "forest");
    ASSERT_EQ(t["kastar_status"], "validated") << t.dump();
    const std::string seed = std::to_string(t["seed"].get<int>());
    EXPECT_NEAR(t["kastar_cost_over_rho"].get<double>(),
                std::stod(query(db,
                                "SELECT cost_over_rho FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id JOIN "
                                "experiments e ON r.experimentid = e.id WHERE p.name LIKE '%kAstar%' AND "
                                "e.scene_seed = " +
                                    seed)),
                1e-9);
    EXPECT_LE(t["best_cost_over_rho"].get<double>(), t["kastar_cost_over_rho"].get<double>());
    EXPECT_GT(t["kastar_cpu_time_s"].get<double>(), 0.0);
  }
}

TEST(Bench, ShardsCoverEverySeedOnceAndMerge) {
  const fs::path d1 = tempDir("bench_shard1"), d2 = tempDir("bench_shard2"), merged = tempDir("bench_merged");
  const std::string common = "bench --suite frontend --scenes corridor --runs 3 --time " + okr_test::budgetArg(0.1) +
                             " --kastar-time 0 --no-report ";
  const CliRun r1 = run(common + "--shard 1/2 --out " + d1.string());
  const CliRun r2 = run(common + "--shard 2/2 --out " + d2.string());
  ASSERT_EQ(r1.status, 0) << r1.output;
  ASSERT_EQ(r2.status, 0) << r2.output;
  EXPECT_EQ(logsIn(d1), (std::vector<std::string>{"frontend-corridor-seed-1.log", "frontend-corridor-seed-3.log"}));
  EXPECT_EQ(logsIn(d2), (std::vector<std::string>{"frontend-corridor-seed-2.log"}));
  EXPECT_FALSE(fs::exists(d1 / "benchmark.db"));
  for (const auto& d : {d1, d2})
    for (const auto& l : logsIn(d)) fs::copy_file(d / l, merged / l);
  const CliRun m =
      shell("/usr/bin/python3 '" + std::string(OKR_SOURCE_DIR) + "/scripts/bench_report.py' '" + merged.string() + "'");
  ASSERT_EQ(m.status, 0) << m.output;
  const fs::path db = merged / "benchmark.db";
  EXPECT_EQ(query(db, "SELECT GROUP_CONCAT(scene_seed) FROM (SELECT scene_seed FROM experiments ORDER BY scene_seed)"),
            "1,2,3");
  EXPECT_EQ(query(db, "SELECT COUNT(*) FROM runs"), "36");
  EXPECT_TRUE(fs::exists(merged / "report.md"));
}

TEST(Bench, RowsSplitThePaperRowsFromTheExtraRowsIntoOneDatabase) {
  const fs::path d = tempDir("bench_rows");
  const std::string common = "bench --suite frontend --scenes forest --time " + okr_test::budgetArg(0.1) +
                             " --kastar-time 0 --no-report --out " + d.string() + " ";
  const CliRun paper = run(common + "--rows paper --runs 2");
  const CliRun extra = run(common + "--rows extra --runs 1");
  ASSERT_EQ(paper.status, 0) << paper.output;
  ASSERT_EQ(extra.status, 0) << extra.output;
  EXPECT_EQ(logsIn(d), (std::vector<std::string>{"frontend-forest-seed-1-extra.log", "frontend-forest-seed-1.log",
                                                 "frontend-forest-seed-2.log"}));
  const CliRun m =
      shell("/usr/bin/python3 '" + std::string(OKR_SOURCE_DIR) + "/scripts/bench_report.py' '" + d.string() + "'");
  ASSERT_EQ(m.status, 0) << m.output;
  const fs::path db = d / "benchmark.db";
  const auto plannersOf = [&db](const std::string& log_seed, const std::string& rows) {
    return query(db,
                 "SELECT GROUP_CONCAT(name) FROM (SELECT DISTINCT p.name FROM runs r JOIN plannerConfigs p ON "
                 "r.plannerid = p.id JOIN experiments e ON r.experimentid = e.id WHERE e.scene_seed = " +
                     log_seed + " AND " + rows + " ORDER BY p.name)");
  };
  const std::string paper_rows =
      "p.name IN ('control_kRRTstar_RO', 'control_kRRTstar_noRO', 'control_kFMTstar_RO', "
      "'control_kFMTstar_noRO')";
  EXPECT_EQ(plannersOf("2", "1"),
            "control_kFMTstar_RO,control_kFMTstar_noRO,control_kRRTstar_RO,control_kRRTstar_noRO");
  EXPECT_EQ(plannersOf("1", paper_rows),
            "control_kFMTstar_RO,control_kFMTstar_noRO,control_kRRTstar_RO,control_kRRTstar_noRO");
  EXPECT_EQ(plannersOf("1", "NOT " + paper_rows),
            "control_EST,control_KPIECE1,control_PDST,control_RRT,control_SST,control_pipeline_BITstar,"
            "control_pipeline_InformedRRTstar,control_pipeline_RRTstar");
  EXPECT_EQ(query(db, "SELECT COUNT(*) FROM runs"), "16");  // 2 x 4 paper rows + 8 extra rows
  EXPECT_TRUE(fs::exists(d / "report.md"));
}

TEST(Bench, BackendRefinesOneFrontEndPerTrial) {
  const fs::path d = tempDir("bench_backend");
  const CliRun r =
      run("bench --suite backend --scenes forest --runs 1 --time " + okr_test::budgetArg(1) + " --out " + d.string());
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_EQ(logsIn(d), (std::vector<std::string>{"backend-forest-seed-1.log"})) << r.output;
  const fs::path db = d / "benchmark.db";
  EXPECT_EQ(query(db, "SELECT GROUP_CONCAT(name) FROM (SELECT DISTINCT name FROM plannerConfigs ORDER BY name)"),
            "control_Base1,control_Base1_ref,control_Base2,control_Base3,control_Proposed");
  EXPECT_EQ(query(db, "SELECT COUNT(*) FROM runs"), "5");
  // Base 3's distance field is built before its run and reported on its own; the others need none.
  EXPECT_EQ(query(db,
                  "SELECT COUNT(*) FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id WHERE "
                  "p.name = 'control_Base3' AND r.distance_field_time > 0"),
            "1");
  EXPECT_EQ(query(db, "SELECT COUNT(*) FROM runs WHERE distance_field_time > 0"), "1");
  // The reference sweep (w up to 100) succeeds on every validated front-end.
  EXPECT_EQ(solvedOf(db, "control_Base1_ref"), "1");
  // Exact only when the independent check passed.
  EXPECT_EQ(query(db, "SELECT COUNT(*) FROM runs WHERE solved = 1 AND independent_check = 0"), "0");
  EXPECT_EQ(query(db, "SELECT COUNT(*) FROM runs WHERE refine_time IS NULL OR iterations IS NULL"), "0");
  EXPECT_EQ(solvedOf(db, "control_Proposed"), "1");
  const std::string report = readFile(d / "report.md");
  EXPECT_NE(report.find("Base 3"), std::string::npos);
  EXPECT_NE(report.find("| forest | ours Base 3 | 1 |"), std::string::npos) << report;
  EXPECT_NE(report.find("distance field ms"), std::string::npos);
  EXPECT_NE(report.find("0.27"), std::string::npos);  // the paper's Proposed forest time
  EXPECT_TRUE(fs::exists(d / "backend.png"));
}

TEST(Bench, ConvergenceRecordsBestCostProgress) {
  const fs::path d = tempDir("bench_convergence");
  const CliRun r = run("bench --suite convergence --runs 1 --time " + okr_test::budgetArg(0.5) +
                       " --progress-period 0.05 --out " + d.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(logsIn(d), (std::vector<std::string>{"convergence-walls-seed-1.log"}));
  const fs::path db = d / "benchmark.db";
  EXPECT_EQ(query(db, "SELECT COUNT(*) FROM runs"), "2");
  EXPECT_GE(std::stoi(query(db, "SELECT COUNT(*) FROM progress WHERE best_cost IS NOT NULL")), 2);
  EXPECT_NE(readFile(d / "report.md").find("Convergence"), std::string::npos);
  EXPECT_TRUE(fs::exists(d / "convergence.png"));
}

TEST(Bench, MissingPythonKeepsTheLogs) {
  const fs::path d = tempDir("bench_nopython");
  const CliRun r = run("bench --suite frontend --scenes forest --runs 1 --time " + okr_test::budgetArg(0.1) +
                       " --kastar-time 0 --python /nonexistent/python3 "
                       "--out " +
                       d.string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/python3 not found"), std::string::npos) << r.output;
  EXPECT_EQ(logsIn(d).size(), 1u);
  EXPECT_FALSE(fs::exists(d / "benchmark.db"));
}

TEST(Bench, BadArgumentsAreUsageErrors) {
  const fs::path d = tempDir("bench_bad");
  for (const char* bad :
       {"--suite nope", "--suite frontend --shard 0/2", "--suite frontend --shard 3/2", "--suite frontend --shard x/y",
        "--suite frontend --shard 1", "--suite frontend --runs 0", "--suite frontend --runs -3",
        "--suite frontend --scenes moon", "--suite frontend --time 0", "--runs 2", "--suite frontend --bogus 1",
        "--suite frontend --kastar-time -1", "--suite frontend --kastar-set heuristic_weight=0",
        "--suite frontend --kastar-set nope=1", "--suite frontend --rows some", "--suite backend --rows paper"}) {
    const CliRun r = run(std::string("bench ") + bad + " --out " + d.string());
    EXPECT_EQ(r.status, 2) << bad << ": " << r.output;
    EXPECT_EQ(r.output.rfind("ompl_kino_ro bench: ", 0), 0u) << bad << ": " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << bad << ": " << r.output;
  }
  EXPECT_TRUE(logsIn(d).empty());
}

}  // namespace
