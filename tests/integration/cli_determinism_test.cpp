// Determinism across processes (docs/planner.md § Budgets and determinism): `plan --iterations N`
// with the same seed in two processes writes the same trajectory, bit for bit (JSON numbers are
// written with full precision), RO on and off. Timing metrics differ between runs and are not
// compared.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.h"

using nlohmann::json;

namespace {

json planResult(const std::filesystem::path& dir, const std::string& extra) {
  const okr_test::CliRun r =
      okr_test::run("plan --scene forest --seed 31 --iterations 800 " + extra + " --out " + dir.string());
  EXPECT_EQ(r.status, 0) << r.output;
  std::ifstream f(dir / "result.json");
  return json::parse(f);
}

// Every field that does not measure time: the problem, the status, the trajectory and the
// counts.
json withoutTimes(json result) {
  for (auto it = result["metrics"].begin(); it != result["metrics"].end();) {
    const std::string key = it.key();
    it = key.size() > 2 && key.compare(key.size() - 2, 2, "_s") == 0 && key.find("time") != std::string::npos
             ? result["metrics"].erase(it)
             : std::next(it);
  }
  return result;
}

void expectSameInTwoProcesses(const std::string& name, const std::string& extra) {
  const json a = planResult(okr_test::tempDir(name + "_a"), extra);
  const json b = planResult(okr_test::tempDir(name + "_b"), extra);
  ASSERT_EQ(a["status"], "exact");
  EXPECT_EQ(a["deterministic"], true);
  EXPECT_EQ(a["iteration_budget"], 800);
  EXPECT_EQ(a["trajectory"], b["trajectory"]);
  EXPECT_EQ(withoutTimes(a), withoutTimes(b));
}

}  // namespace

TEST(CliDeterminism, SameSeedSameTrajectoryAcrossProcessesWithRo) { expectSameInTwoProcesses("det_ro", ""); }

TEST(CliDeterminism, SameSeedSameTrajectoryAcrossProcessesWithoutRo) {
  expectSameInTwoProcesses("det_noro", "--no-ro");
}

TEST(CliDeterminism, SameSeedSameTrajectoryAcrossProcessesRefined) {
  expectSameInTwoProcesses("det_refined", "--refine");
}

TEST(CliDeterminism, TimeAndIterationBudgetsAreExclusive) {
  const okr_test::CliRun r = okr_test::run("plan --scene forest --time 1 --iterations 10 --out " +
                                           okr_test::tempDir("det_exclusive").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("exclusive"), std::string::npos) << r.output;
}
