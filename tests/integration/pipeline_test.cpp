// The tool's main pipeline as a user runs it: scene -> plan -> refine -> fly -> view, and the
// clear errors for bad input (docs/cli.md). Every returned trajectory is re-checked here against
// the scene's primitives with our own analytic distances, sampled every 1 ms: a check that shares
// nothing with the library's collision code.
#include <gtest/gtest.h>

#include "../support/test_budget.h"
#include "cli_runner.h"

#include <nlohmann/json.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using okr_test::CliRun;
using okr_test::run;
using okr_test::tempDir;

json readJson(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

// A small hand-made scene: a yawed box in the middle, a cylinder and a sphere.
const char* kSmallScene = R"({"bounds":{"min":[-5,-5,0],"max":[5,5,3]},"resolution":0.1,"robot_radius":0.3,
  "start":[-4,0,1],"goal":[4,0,1],"seed":1,"generator":{"name":"manual","parameters":{}},
  "obstacles":[{"type":"box","center":[0,0,1.5],"size":[2,2,3],"yaw":0.2},
               {"type":"cylinder","center":[2.5,2.5,1.5],"radius":0.4,"height":3},
               {"type":"sphere","center":[-2.5,-2.5,1.5],"radius":0.5}]})";

fs::path writeSmallScene(const fs::path& dir) {
  std::ofstream(dir / "scene.json") << kSmallScene;
  return dir / "scene.json";
}

// Distance from p to an obstacle (0 inside), analytic.
double distanceTo(const json& ob, const Eigen::Vector3d& p) {
  const Eigen::Vector3d c(ob["center"][0], ob["center"][1], ob["center"][2]);
  const std::string type = ob["type"];
  if (type == "sphere") return std::max(0.0, (p - c).norm() - ob["radius"].get<double>());
  if (type == "cylinder") {
    const Eigen::Vector3d d = p - c;
    const double radial = std::max(0.0, std::hypot(d.x(), d.y()) - ob["radius"].get<double>());
    const double axial = std::max(0.0, std::abs(d.z()) - ob["height"].get<double>() / 2);
    return std::hypot(radial, axial);
  }
  const Eigen::Vector3d local = Eigen::AngleAxisd(-ob.value("yaw", 0.0), Eigen::Vector3d::UnitZ()) * (p - c);
  const Eigen::Vector3d half(ob["size"][0].get<double>() / 2, ob["size"][1].get<double>() / 2,
                             ob["size"][2].get<double>() / 2);
  return (local.cwiseAbs() - half).cwiseMax(0.0).norm();
}

// An obstacle with a bounding sphere (centre, radius): its distance from p is >= |p - centre| - bound.
struct Bounded {
  const json* spec;
  Eigen::Vector3d center;
  double bound;
};

std::vector<Bounded> boundedObstacles(const json& scene) {
  std::vector<Bounded> out;
  for (const auto& ob : scene["obstacles"]) {
    const Eigen::Vector3d c(ob["center"][0], ob["center"][1], ob["center"][2]);
    const std::string type = ob["type"];
    double bound = 0.0;
    if (type == "sphere") bound = ob["radius"];
    if (type == "cylinder") bound = std::hypot(ob["radius"].get<double>(), ob["height"].get<double>() / 2);
    if (type == "box") bound = Eigen::Vector3d(ob["size"][0], ob["size"][1], ob["size"][2]).norm() / 2;
    out.push_back({&ob, c, bound});
  }
  return out;
}

struct Eval {
  Eigen::Vector3d p, v, a, j;
};

Eval evaluate(const json& seg, double t) {
  Eval e{};
  for (int k = 0; k < 3; ++k) {
    double c[6];
    for (int i = 0; i < 6; ++i) c[i] = seg["coefficients"][k][i].get<double>();
    e.p[k] = c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * (c[4] + t * c[5]))));
    e.v[k] = c[1] + t * (2 * c[2] + t * (3 * c[3] + t * (4 * c[4] + t * 5 * c[5])));
    e.a[k] = 2 * c[2] + t * (6 * c[3] + t * (12 * c[4] + t * 20 * c[5]));
    e.j[k] = 6 * c[3] + t * (24 * c[4] + t * 60 * c[5]);
  }
  return e;
}

// Re-validates an exact result: continuity, start/goal, limits and collision every 1 ms.
// `ends` holds the "start" and "goal" of the problem (a plan result). If `min_clearance` is given,
// it receives the minimum sampled clearance for the scene's (true) robot radius.
void expectValidTrajectory(const json& result, const json& scene, const json& ends, double* min_clearance = nullptr) {
  if (min_clearance) *min_clearance = -1e9;  // if a fatal check below returns early
  const auto& segs = result["trajectory"]["segments"];
  ASSERT_FALSE(segs.empty());
  const double r = scene["robot_radius"], vmax = result["limits"]["v_max"], amax = result["limits"]["a_max"],
               jmax = result["limits"]["j_max"];
  const Eigen::Vector3d lo(scene["bounds"]["min"][0], scene["bounds"]["min"][1], scene["bounds"]["min"][2]);
  const Eigen::Vector3d hi(scene["bounds"]["max"][0], scene["bounds"]["max"][1], scene["bounds"]["max"][2]);
  const Eigen::Vector3d start(ends["start"][0], ends["start"][1], ends["start"][2]);
  const Eigen::Vector3d goal(ends["goal"][0], ends["goal"][1], ends["goal"][2]);
  EXPECT_LT((evaluate(segs.front(), 0.0).p - start).norm(), 1e-6);
  Eval prev = evaluate(segs.front(), 0.0);
  const std::vector<Bounded> obstacles = boundedObstacles(scene);
  double worst = 1e9;
  for (const auto& s : segs) {
    const double T = s["duration"];
    ASSERT_GT(T, 0.0);
    const Eval first = evaluate(s, 0.0);
    EXPECT_LT((first.p - prev.p).norm(), 1e-6);
    EXPECT_LT((first.v - prev.v).norm(), 1e-6);
    EXPECT_LT((first.a - prev.a).norm(), 1e-5);
    const int n = static_cast<int>(std::ceil(T / 1e-3));
    for (int k = 0; k <= n; ++k) {
      const Eval e = evaluate(s, T * k / n);
      EXPECT_LE(e.v.norm(), vmax + 1e-6);
      EXPECT_LE(e.a.norm(), amax + 1e-6);
      EXPECT_LE(e.j.norm(), jmax + 1e-6);
      EXPECT_TRUE((e.p.array() >= lo.array()).all() && (e.p.array() <= hi.array()).all());
      for (const Bounded& ob : obstacles)
        if ((e.p - ob.center).norm() - ob.bound - r < worst)  // else it cannot be the nearest
          worst = std::min(worst, distanceTo(*ob.spec, e.p) - r);
    }
    prev = evaluate(s, T);
  }
  EXPECT_GT(worst, -1e-6) << "trajectory penetrates an obstacle by " << -worst << " m";
  if (min_clearance) *min_clearance = worst;
  EXPECT_LT((prev.p - goal).norm(), 0.05);
}

TEST(Pipeline, SceneWritesContractKeys) {
  const fs::path d = tempDir("scene");
  for (const char* type : {"forest", "corridor", "walls"}) {
    const CliRun r = run(std::string("scene --type ") + type + " --seed 7 --out " + (d / type).string() + ".json");
    ASSERT_EQ(r.status, 0) << r.output;
    const json s = readJson(d / (std::string(type) + ".json"));
    for (const char* key : {"bounds", "resolution", "robot_radius", "start", "goal", "seed", "generator", "obstacles"})
      EXPECT_TRUE(s.contains(key)) << type << " lacks " << key;
    EXPECT_EQ(s["seed"], 7);
    EXPECT_FALSE(s["obstacles"].empty());
  }
  EXPECT_EQ(run("scene --type bogus --out " + (d / "x.json").string()).status, 2);
  EXPECT_EQ(run("scene --type forest").status, 2);  // no --out
}

TEST(Pipeline, PlanRefineFlyViewOnASmallScene) {
  const fs::path d = tempDir("pipeline");
  const fs::path scenePath = writeSmallScene(d);
  const json scene = readJson(scenePath);

  CliRun r = run("plan --scene " + scenePath.string() + " --seed 3 --time " + okr_test::budgetArg(0.5) + " --out " +
                 (d / "plan").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const json plan = readJson(d / "plan" / "result.json");
  for (const char* key : {"status", "planner", "seed", "limits", "rho", "trajectory", "metrics"})
    EXPECT_TRUE(plan.contains(key)) << key;
  for (const char* key :
       {"planning_time_s", "first_solution_time_s", "cost", "cost_over_rho", "duration_s", "length_m", "jerk_integral",
        "max_speed", "max_acc", "max_jerk", "min_clearance_m", "ro_calls", "ro_successes"})
    EXPECT_TRUE(plan["metrics"].contains(key)) << key;
  ASSERT_EQ(plan["status"], "exact") << r.output;
  expectValidTrajectory(plan, scene, plan);

  r = run("refine --scene " + scenePath.string() + " --trajectory " + (d / "plan" / "result.json").string() +
          " --out " + (d / "refined").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const json refined = readJson(d / "refined" / "result.json");
  ASSERT_EQ(refined["status"], "exact") << r.output;
  expectValidTrajectory(refined, scene, plan);
  expectValidTrajectory(refined, scene, refined);  // refine's own start/goal keys are the trajectory's ends

  r = run("fly --scene " + scenePath.string() + " --trajectory " + (d / "plan" / "result.json").string() + " --out " +
          (d / "flight").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const json fl = readJson(d / "flight" / "summary.json");
  for (const char* key : {"rms_tracking_error_m", "max_tracking_error_m", "min_clearance_m", "max_tilt_deg",
                          "motor_saturation_s", "sim_time_s", "wall_time_s"})
    EXPECT_TRUE(fl.contains(key)) << key;
  EXPECT_LT(fl["rms_tracking_error_m"].get<double>(), 0.3);
  EXPECT_TRUE(fs::exists(d / "flight" / "flight_log.csv"));

  fs::copy_file(scenePath, d / "plan" / "scene.json");
  EXPECT_EQ(run("view " + (d / "plan").string()).status, 0);
  EXPECT_TRUE(fs::exists(d / "plan" / "view.html"));
}

// plan --planner kastar: the kinodynamic A*'s trajectory passes the same independent check.
TEST(Pipeline, PlanWithKinodynamicAstarOnASmallScene) {
  const fs::path d = tempDir("kastar");
  const fs::path scenePath = writeSmallScene(d);
  const json scene = readJson(scenePath);
  const CliRun r = run("plan --scene " + scenePath.string() + " --planner kastar --time " + okr_test::budgetArg(20) +
                       " --set heuristic_weight=2,j_max=10 --out " + (d / "plan").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const json plan = readJson(d / "plan" / "result.json");
  EXPECT_EQ(plan["planner"], "kastar");
  EXPECT_EQ(plan["parameters"]["heuristic_weight"], "2");
  EXPECT_EQ(plan["parameters"]["j_max"], "10");
  EXPECT_LE(plan["metrics"]["max_jerk"].get<double>(), 10.0 * (1 + 1e-6));  // the set limit holds
  ASSERT_EQ(plan["status"], "exact") << r.output;
  for (const char* key : {"planning_time_s", "cost_over_rho", "expansions", "validated", "tree_size"})
    EXPECT_TRUE(plan["metrics"].contains(key)) << key;
  EXPECT_TRUE(plan["metrics"]["validated"].get<bool>());
  expectValidTrajectory(plan, scene, plan);
  EXPECT_EQ(run("plan --scene " + scenePath.string() + " --planner kastar --refine --out " + (d / "x").string()).status,
            2);
  // Bad --set items are usage errors: unknown name, out of range, malformed.
  for (const char* bad : {"no_such=1", "heuristic_weight=0.5", "jerk_levels=x", "heuristic_weight"})
    EXPECT_EQ(
        run("plan --scene " + scenePath.string() + " --planner kastar --set " + bad + " --out " + (d / "x").string())
            .status,
        2)
        << bad;
}

// plan --planner NAME: an unknown name is a usage error that lists every valid one.
TEST(Pipeline, PlanRejectsAnUnknownPlannerAndListsTheValidOnes) {
  const fs::path d = tempDir("plan_names");
  const fs::path scenePath = writeSmallScene(d);
  const CliRun r = run("plan --scene " + scenePath.string() + " --planner nope --out " + (d / "x").string());
  EXPECT_EQ(r.status, 2) << r.output;
  for (const char* name : {"krrtstar", "kfmtstar", "kastar", "rrt", "sst", "kpiece", "est", "pdst", "geometric-rrtstar",
                           "geometric-informed-rrtstar", "geometric-bitstar"})
    EXPECT_NE(r.output.find(name), std::string::npos) << name << ": " << r.output;
  EXPECT_FALSE(fs::exists(d / "x" / "result.json"));
  // Options that only some planners have are usage errors for the others.
  EXPECT_EQ(run("plan --scene " + scenePath.string() + " --planner rrt --no-ro --out " + (d / "x").string()).status, 2);
  EXPECT_EQ(
      run("plan --scene " + scenePath.string() + " --planner sst --iterations 10 --out " + (d / "x").string()).status,
      2);
}

// Every planner name plan accepts besides krrtstar and kastar writes a result file; an exact and
// validated answer passes the test's own trajectory check (limits, bounds, obstacles, end states).
TEST(Pipeline, PlanWithEveryOtherPlannerWritesAResult) {
  const fs::path d = tempDir("plan_planners");
  const fs::path scenePath = writeSmallScene(d);
  const json scene = readJson(scenePath);
  for (const std::string name : {"kfmtstar", "rrt", "sst", "kpiece", "est", "pdst", "geometric-rrtstar",
                                 "geometric-informed-rrtstar", "geometric-bitstar"}) {
    const fs::path out = d / name;
    const CliRun r = run("plan --scene " + scenePath.string() + " --planner " + name + " --time " +
                         okr_test::budgetArg(0.3) + " --out " + out.string());
    ASSERT_EQ(r.status, 0) << name << ": " << r.output;
    const json plan = readJson(out / "result.json");
    EXPECT_EQ(plan["planner"], name);
    const std::string status = plan["status"];
    EXPECT_TRUE(status == "exact" || status == "approximate" || status == "failed") << name << ": " << status;
    ASSERT_TRUE(plan["metrics"].contains("validated")) << name;
    if (plan["metrics"]["validated"].get<bool>()) {
      EXPECT_EQ(status, "exact") << name;
      expectValidTrajectory(plan, scene, plan);
    }
  }
  // kFMT* solves the small scene, with and without RO, and under a sample budget deterministically.
  for (const std::string flags : {"", " --no-ro"}) {
    const std::string suffix = flags.empty() ? "_ro" : "_noro";
    const fs::path a = d / ("kfmt_a" + suffix), b = d / ("kfmt_b" + suffix);
    for (const fs::path& out : {a, b})
      ASSERT_EQ(run("plan --scene " + scenePath.string() + " --planner kfmtstar --iterations 1000" + flags + " --out " +
                    out.string())
                    .status,
                0);
    const json pa = readJson(a / "result.json"), pb = readJson(b / "result.json");
    ASSERT_EQ(pa["status"], "exact") << flags;
    EXPECT_TRUE(pa["metrics"]["validated"].get<bool>());
    EXPECT_EQ(pa["regional_optimization"], flags.empty());
    EXPECT_EQ(pa["parameters"]["regional_optimization"], flags.empty() ? "1" : "0");
    EXPECT_EQ(pa["deterministic"], true);
    EXPECT_EQ(pa["trajectory"], pb["trajectory"]) << flags;
    expectValidTrajectory(pa, scene, pa);
  }
}

TEST(Pipeline, FlyWithoutTrajectoryPlansFirst) {
  const fs::path d = tempDir("fly_plans");
  const fs::path scenePath = writeSmallScene(d);
  const CliRun r = run("fly --scene " + scenePath.string() + " --time " + okr_test::budgetArg(0.5) + " --out " +
                       (d / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(d / "out" / "plan" / "result.json"));
  EXPECT_TRUE(fs::exists(d / "out" / "summary.json"));
}

// fly plans again with doubled budgets while the plan is not exact (1 ms is too short for the guide
// and the tree, so the first attempts are not exact; the small scene is solved within 0.1 s), and it
// records every attempt. The budgets follow the documented schedule: 1, 2, 4, ... ms.
TEST(Pipeline, FlyPlansAgainUntilThePlanIsExact) {
  const fs::path d = tempDir("fly_replans");
  const fs::path scenePath = writeSmallScene(d);
  const CliRun r = run("fly --scene " + scenePath.string() + " --time 0.001 --max-plan-time " + okr_test::budgetArg(4) +
                       " --out " + (d / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(readJson(d / "out" / "plan" / "result.json")["status"], "exact");
  const json attempts = readJson(d / "out" / "summary.json")["plan_attempts"];
  ASSERT_GE(attempts.size(), 1u);
  for (std::size_t k = 0; k < attempts.size(); ++k) {
    EXPECT_EQ(attempts[k]["status"] == "exact", k + 1 == attempts.size()) << attempts.dump();
    EXPECT_NEAR(attempts[k]["time_budget_s"].get<double>(), 0.001 * std::pow(2.0, static_cast<double>(k)), 1e-12)
        << attempts.dump();
  }
  if (attempts.size() > 1) {
    EXPECT_NE(r.output.find("planning again with"), std::string::npos) << r.output;
  }
}

// A goal behind a wall that spans the whole box has no exact plan: fly says so, exits 1 and flies
// nothing (an approximate plan ends short of the goal). Budgets 0.05 s, then the rest of the 0.2 s cap.
TEST(Pipeline, FlyWithoutAnExactPlanWithinTheCapIsAClearErrorAndNoFlight) {
  const fs::path d = tempDir("fly_no_exact");
  std::ofstream(d / "scene.json") << R"({"bounds":{"min":[-5,-5,0],"max":[5,5,3]},"resolution":0.1,
    "robot_radius":0.3,"start":[-4,0,1],"goal":[3.5,0,1.5],"seed":1,"generator":{"name":"manual","parameters":{}},
    "obstacles":[{"type":"box","center":[2,0,1.5],"size":[0.4,10,3],"yaw":0}]})";
  const CliRun r = run("fly --scene " + (d / "scene.json").string() + " --time " + okr_test::budgetArg(0.05) +
                       " --max-plan-time " + okr_test::budgetArg(0.2) + " --out " + (d / "out").string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("no exact plan in 2 attempts"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(d / "out" / "plan" / "result.json"));
  EXPECT_FALSE(fs::exists(d / "out" / "summary.json"));
  EXPECT_FALSE(fs::exists(d / "out" / "flight_log.csv"));
  for (const char* bad : {"--time 0", "--time nan", "--time 0.05 --max-plan-time 0.01", "--max-plan-time inf"}) {
    const CliRun u = run("fly --scene " + (d / "scene.json").string() + " " + bad + " --out " + (d / "x").string());
    EXPECT_EQ(u.status, 2) << bad << ": " << u.output;
  }
}

TEST(Pipeline, InvalidProblemsGetAClearErrorAndStatus) {
  const fs::path d = tempDir("invalid");
  const fs::path scenePath = writeSmallScene(d);
  struct Case {
    std::string args, status, message;
  };
  for (const Case& c :
       {Case{"--start 0,0,1", "invalid_start", "collision"}, Case{"--goal 9,0,1", "invalid_goal", "outside"},
        Case{"--start 20,0,1", "invalid_start", "outside"}}) {
    const fs::path out = d / c.status;
    const CliRun r = run("plan --scene " + scenePath.string() + " " + c.args + " --time " + okr_test::budgetArg(0.2) +
                         " --out " + out.string());
    EXPECT_NE(r.status, 0) << c.args;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one-line message: " << r.output;
    ASSERT_TRUE(fs::exists(out / "result.json")) << c.args;
    EXPECT_EQ(readJson(out / "result.json")["status"], c.status);
  }
  for (const char* bad : {"--start nan,0,1", "--time -1", "--seed x", "--planner nosuch"}) {
    const CliRun r = run("plan --scene " + scenePath.string() + " " + bad + " --out " + (d / "x").string());
    EXPECT_EQ(r.status, 2) << bad << ": " << r.output;
  }
}

// --param NAME=VALUE sets any planner parameter (recorded in result.json); a malformed pair, an
// unknown name or a bad value is a usage error listing the valid names with their ranges.
TEST(Pipeline, PlanParamSetsPlannerParametersAndRejectsBadOnes) {
  const fs::path d = tempDir("plan_param");
  const fs::path scenePath = writeSmallScene(d);
  const std::string plan = "plan --scene " + scenePath.string() + " --seed 2 --time " + okr_test::budgetArg(0.3) + " ";
  CliRun r = run(plan + "--param max_near_candidates=45 --param=regional_optimization=0 --param rewire=1 --out " +
                 (d / "ok").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const json result = readJson(d / "ok" / "result.json");
  ASSERT_TRUE(result.contains("parameters")) << result.dump();
  EXPECT_EQ(result["parameters"]["max_near_candidates"], "45");
  EXPECT_EQ(result["parameters"]["regional_optimization"], "0");
  EXPECT_EQ(result["regional_optimization"], false);  // --param wins over the default (RO on)
  EXPECT_EQ(result["metrics"]["ro_calls"], 0);

  for (const char* bad :
       {"--param no_such_parameter=1", "--param max_near_candidates=1000000", "--param max_near_candidates=abc",
        "--param rewire=2", "--param informed_fraction", "--param =3"}) {
    r = run(plan + bad + " --out " + (d / "bad").string());
    EXPECT_EQ(r.status, 2) << bad << ": " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one-line message: " << r.output;
    // The list of valid names with ranges, e.g. "max_near_candidates [5:5:200]".
    EXPECT_NE(r.output.find("max_near_candidates [5:5:200]"), std::string::npos) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("near_log_factor ["), std::string::npos) << bad << ": " << r.output;
  }
}

// --margin M: the planner keeps the robot sphere inflated by M clear, so the returned trajectory's
// clearance for the true radius (re-checked here every 1 ms against the scene's primitives) is >= M.
TEST(Pipeline, PlanWithSafetyMarginKeepsTheMarginInTheForest) {
  const fs::path d = tempDir("margin_forest");
  ASSERT_EQ(run("scene --type forest --seed 1 --out " + (d / "forest.json").string()).status, 0);
  const json scene = readJson(d / "forest.json");
  const CliRun r = run("plan --scene " + (d / "forest.json").string() + " --seed 1 --margin 0.1 --time " +
                       okr_test::budgetArg(0.5) + " --out " + (d / "plan").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const json plan = readJson(d / "plan" / "result.json");
  ASSERT_EQ(plan["status"], "exact") << r.output;
  EXPECT_DOUBLE_EQ(plan["safety_margin_m"].get<double>(), 0.1);
  double clearance = 0.0;
  expectValidTrajectory(plan, scene, plan, &clearance);
  EXPECT_GE(clearance, 0.1 - 1e-6);
  // The reported metric is for the true radius too (it is the exact minimum, <= the sampled one).
  const double reported = plan["metrics"]["min_clearance_m"];
  EXPECT_GE(reported, 0.1 - 1e-6);
  EXPECT_LE(reported, clearance + 1e-6);
  // refine --margin keeps the margin as well (the refiner works in the same inflated world).
  const CliRun rr = run("refine --scene " + (d / "forest.json").string() + " --trajectory " +
                        (d / "plan" / "result.json").string() + " --margin 0.1 --out " + (d / "refined").string());
  ASSERT_EQ(rr.status, 0) << rr.output;
  const json refined = readJson(d / "refined" / "result.json");
  EXPECT_DOUBLE_EQ(refined["safety_margin_m"].get<double>(), 0.1);
  double refined_clearance = 0.0;
  expectValidTrajectory(refined, scene, plan, &refined_clearance);
  EXPECT_GE(refined_clearance, 0.1 - 1e-6);
}

TEST(Pipeline, BadMarginsAreUsageErrors) {
  const fs::path d = tempDir("margin_bad");
  const fs::path scenePath = writeSmallScene(d);
  for (const char* bad : {"-0.1", "nan", "inf", "abc", "0.1x", "1e6"}) {
    for (const char* cmd : {"plan", "fly", "refine --trajectory x.json"}) {
      const CliRun r = run(std::string(cmd) + " --scene " + scenePath.string() + " --margin " + bad + " --out " +
                           (d / "out").string());
      EXPECT_EQ(r.status, 2) << cmd << " --margin " << bad << ": " << r.output;
      EXPECT_NE(r.output.find("--margin"), std::string::npos) << r.output;
    }
  }
  const CliRun r = run("plan --scene " + scenePath.string() + " --margin --out " + (d / "out").string());
  EXPECT_EQ(r.status, 2) << r.output;
}

TEST(Pipeline, MarginThatInvalidatesTheStartIsAClearError) {
  const fs::path d = tempDir("margin_start");
  const fs::path scenePath = writeSmallScene(d);
  // 0.05 m from the sphere (centre (-2.5,-2.5,1.5), radius 0.5) for the robot radius 0.3: free,
  // but within a 0.1 m margin.
  const std::string start = " --start -1.65,-2.5,1.5";
  const CliRun r = run("plan --scene " + scenePath.string() + start + " --margin 0.1 --time " +
                       okr_test::budgetArg(0.2) + " --out " + (d / "margin").string());
  EXPECT_NE(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("start"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("safety margin 0.1 m"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one-line message: " << r.output;
  ASSERT_TRUE(fs::exists(d / "margin" / "result.json"));
  const json res = readJson(d / "margin" / "result.json");
  EXPECT_EQ(res["status"], "invalid_start");
  EXPECT_DOUBLE_EQ(res["safety_margin_m"].get<double>(), 0.1);
  // Without the margin the same start is a valid problem.
  const CliRun ok = run("plan --scene " + scenePath.string() + start + " --time " + okr_test::budgetArg(0.2) +
                        " --out " + (d / "none").string());
  EXPECT_EQ(ok.status, 0) << ok.output;
}

TEST(Pipeline, FlyPassesTheMarginToItsPlan) {
  const fs::path d = tempDir("margin_fly");
  const fs::path scenePath = writeSmallScene(d);
  const CliRun r = run("fly --scene " + scenePath.string() + " --margin 0.1 --time " + okr_test::budgetArg(0.3) +
                       " --out " + (d / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const json plan = readJson(d / "out" / "plan" / "result.json");
  EXPECT_DOUBLE_EQ(plan["safety_margin_m"].get<double>(), 0.1);
  ASSERT_EQ(plan["status"], "exact");
  EXPECT_GE(plan["metrics"]["min_clearance_m"].get<double>(), 0.1 - 1e-6);
  // --margin is a planning option: with a given trajectory it is a usage error.
  const CliRun both = run("fly --scene " + scenePath.string() + " --trajectory " +
                          (d / "out" / "plan" / "result.json").string() + " --margin 0.1 --out " + (d / "x").string());
  EXPECT_EQ(both.status, 2) << both.output;
}

// fly without --margin plans with --margin auto: no hard margin, the refiner's clearance step at 0.15 m.
TEST(Pipeline, FlyDefaultsToTheAutoMargin) {
  const fs::path d = tempDir("margin_auto");
  const fs::path scenePath = writeSmallScene(d);
  const CliRun r = run("fly --scene " + scenePath.string() + " --time " + okr_test::budgetArg(0.3) + " --out " +
                       (d / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const json plan = readJson(d / "out" / "plan" / "result.json");
  ASSERT_EQ(plan["status"], "exact") << r.output;
  EXPECT_DOUBLE_EQ(plan["safety_margin_m"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(plan["clearance_target_m"].get<double>(), 0.15);
  ASSERT_TRUE(plan.contains("clearance_step")) << plan.dump();
  EXPECT_TRUE(plan["clearance_step"]["attempted"].get<bool>());
  // Never closer than before the step (it keeps its start when no iterate is better).
  EXPECT_GE(plan["clearance_step"]["min_clearance_after_m"].get<double>(),
            plan["clearance_step"]["min_clearance_before_m"].get<double>() - 1e-3);
  const json summary = readJson(d / "out" / "summary.json");
  EXPECT_DOUBLE_EQ(summary["clearance_target_m"].get<double>(), 0.15);
  EXPECT_FALSE(summary["contact"].get<bool>()) << summary.dump();
  // auto is the refiner's: plan --margin auto without --refine is a usage error naming --refine.
  const CliRun bad = run("plan --scene " + scenePath.string() + " --margin auto --out " + (d / "x").string());
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("--refine"), std::string::npos) << bad.output;
}

TEST(Pipeline, MalformedSceneFilesNameTheFileAndTheProblem) {
  const fs::path d = tempDir("malformed");
  std::string small = kSmallScene;
  struct Case {
    std::string name, text, message;
  };
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = small;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  for (const Case& c : {Case{"truncated.json", small.substr(0, small.size() / 2), "JSON"},
                        Case{"negative.json", replaced("\"radius\":0.4", "\"radius\":-0.4"), "radius"},
                        Case{"nan.json", replaced("\"radius\":0.4", "\"radius\":NaN"), "JSON"},
                        Case{"inverted.json", replaced("\"max\":[5,5,3]", "\"max\":[-6,5,3]"), "bounds"},
                        Case{"empty.json", "", "JSON"}}) {
    std::ofstream(d / c.name) << c.text;
    const CliRun r = run("plan --scene " + (d / c.name).string() + " --out " + (d / "out").string());
    EXPECT_EQ(r.status, 2) << c.name;
    EXPECT_NE(r.output.find(c.name), std::string::npos) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.name << ": " << r.output;
  }
  const CliRun r = run("plan --scene " + (d / "missing.json").string() + " --out " + (d / "out").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("missing.json"), std::string::npos);
}

}  // namespace

// floor_ceiling slabs lie outside the bounds' heights: the top view skips them (they would cover
// the whole map), every other box is drawn.
TEST(Pipeline, ViewSkipsFloorAndCeilingSlabsInTheTopView) {
  const fs::path d = tempDir("view_slabs");
  ASSERT_EQ(run("scene --type walls --seed 1 --set floor_ceiling=1 --out " + (d / "scene.json").string()).status, 0);
  const CliRun r = run("plan --scene " + (d / "scene.json").string() + " --time " + okr_test::budgetArg(0.2) +
                       " --out " + d.string());
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_EQ(run("view " + d.string()).status, 0);
  const json scene = readJson(d / "scene.json");
  int boxes = 0;
  for (const auto& o : scene["obstacles"]) boxes += o["type"] == "box" ? 1 : 0;
  std::ifstream in(d / "view.html");
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t a = html.find("<svg"), b = html.find("</svg>", a);
  ASSERT_NE(a, std::string::npos);
  const std::string top = html.substr(a, b - a);
  int polygons = 0;
  for (std::size_t p = top.find("<polygon"); p != std::string::npos; p = top.find("<polygon", p + 1)) ++polygons;
  EXPECT_EQ(polygons, boxes - 2);
}
