// Bad problems through the CLI (docs/bad-problems.md; the C++ half is
// tests/planners/bad_problems_test.cpp): each case exits 2 with a one-line message naming the
// cause, or runs (exit 0) with an honest status; none crashes and none reports an exact
// trajectory it should not.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.h"

using nlohmann::json;

namespace {

// 20 x 10 x 4 m, start (2, 5, 2), goal (18, 5, 2); `obstacles` and `extra` are spliced in.
std::string sceneJson(const std::string& obstacles,
                      const std::string& bounds = R"({"min": [0, 0, 0], "max": [20, 10, 4]})",
                      const std::string& radius = "0.3") {
  return R"({"format": "ompl_kino_ro.scene", "version": 1, "bounds": )" + bounds + R"(, "robot_radius": )" + radius +
         R"(, "start": [2, 5, 2], "goal": [18, 5, 2], "obstacles": [)" + obstacles + "]}";
}

// An ASCII PCD whose points fill a 2 m cube at 0.1 m: every voxel occupied.
std::string fullPcd() {
  std::string points;
  int n = 0;
  for (int x = 0; x < 20; ++x)
    for (int y = 0; y < 20; ++y)
      for (int z = 0; z < 20; ++z, ++n)
        points += std::to_string(0.1 * x) + " " + std::to_string(0.1 * y) + " " + std::to_string(0.1 * z) + "\n";
  return "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " + std::to_string(n) +
         "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(n) + "\nDATA ascii\n" + points;
}

struct Case {
  const char* name;
  std::string scene;  ///< scene file contents (JSON, or PCD if the name ends in "_pcd")
  const char* args;   ///< besides --scene, --iterations and --out
  int exit_status;
  const char* status;   ///< result.json status ("" = no result.json expected)
  const char* message;  ///< a substring of the output ("" = none required)
};

std::vector<Case> cases() {
  const std::string box = R"({"type": "box", "center": [10, 5, 2], )";
  return {
      {"empty_scene", sceneJson(""), "", 0, "exact", ""},
      {"point_robot", sceneJson("", R"({"min": [0, 0, 0], "max": [20, 10, 4]})", "0"), "", 0, "exact", ""},
      {"start_in_collision", sceneJson(R"({"type": "sphere", "center": [2, 5, 2], "radius": 0.5})"), "", 2,
       "invalid_start", "start position (2, 5, 2) is in collision"},
      {"goal_in_collision", sceneJson(R"({"type": "sphere", "center": [18, 5, 2], "radius": 0.5})"), "", 2,
       "invalid_goal", "goal position (18, 5, 2) is in collision"},
      {"start_outside_bounds", sceneJson(""), "--start -5,5,2", 2, "invalid_start", "outside the scene bounds"},
      {"goal_outside_bounds", sceneJson(""), "--goal 18,5,1e308", 2, "invalid_goal", "outside the scene bounds"},
      {"start_nan", sceneJson(""), "--start nan,5,2", 2, "", "finite"},
      {"goal_inf", sceneJson(""), "--goal inf,5,2", 2, "", "finite"},
      {"scene_nan", R"({"bounds": {"min": [0, 0, 0], "max": [NaN, 10, 4]}, "obstacles": []})", "", 2, "",
       "invalid JSON"},
      {"scene_inf", sceneJson(R"({"type": "sphere", "center": [1e999, 5, 2], "radius": 0.5})"), "", 2, "",
       "invalid JSON"},
      {"negative_radius", sceneJson("", R"({"min": [0, 0, 0], "max": [20, 10, 4]})", "-0.3"), "", 2, "",
       "robot_radius"},
      {"zero_size_bounds", sceneJson("", R"({"min": [0, 0, 0], "max": [0, 0, 0]})"), "", 2, "", "bounds"},
      {"flat_bounds", sceneJson("", R"({"min": [0, 0, 2], "max": [20, 10, 2]})"), "", 2, "", "bounds"},
      {"no_free_space", sceneJson(box + R"("size": [30, 30, 30]})"), "", 2, "invalid_start", "in collision"},
      {"no_free_space_pcd", fullPcd(), "--start 0.5,0.5,0.5 --goal 1.5,1.5,1.5", 2, "invalid_start", "in collision"},
      {"sealed_wall", sceneJson(box + R"("size": [0.5, 12, 6]})"), "", 0, "approximate", ""},
      {"rho_negative", sceneJson(""), "--param rho=-1", 2, "", "rho = -1 is outside its range"},
      {"v_max_zero_is_the_problems", sceneJson(""), "--param v_max=0", 0, "exact", ""},
      {"v_max_negative", sceneJson(""), "--param v_max=-2", 2, "", "v_max = -2 is outside its range"},
      {"j_max_nan", sceneJson(""), "--param j_max=nan", 2, "", "cannot read"},
      {"v_max_above_the_problems", sceneJson(""), "--param v_max=20", 0, "exact", "planning with the problem's"},
      {"unknown_parameter", sceneJson(""), "--param speed=3", 2, "", "unknown parameter"},
      {"time_nan", sceneJson(""), "--time nan", 2, "", "finite"},
      {"time_zero", sceneJson(""), "--time 0", 2, "", "--time must be in (0, 3600]"},
      {"iterations_zero", sceneJson(""), "--iterations 0", 2, "", "--iterations must be in"},
      {"margin_negative", sceneJson(""), "--margin -1", 2, "", "--margin"},
  };
}

std::string caseName(const ::testing::TestParamInfo<Case>& info) { return info.param.name; }

}  // namespace

class CliBadProblem : public ::testing::TestWithParam<Case> {};

TEST_P(CliBadProblem, ClearOutcome) {
  const Case c = GetParam();
  const auto dir = okr_test::tempDir(std::string("bad_") + c.name);
  const std::string name = c.name;
  const bool pcd = name.size() > 4 && name.compare(name.size() - 4, 4, "_pcd") == 0;
  const auto scene = dir / (pcd ? "map.pcd" : "scene.json");
  std::ofstream(scene) << c.scene;
  // A budget option given by the case replaces the default iteration budget.
  const std::string args = c.args;
  const bool own_budget = args.find("--time") != std::string::npos || args.find("--iterations") != std::string::npos;
  const okr_test::CliRun r = okr_test::run("plan --scene " + scene.string() + (own_budget ? "" : " --iterations 1500") +
                                           " " + args + " --out " + (dir / "out").string());
  EXPECT_EQ(r.status, c.exit_status) << r.output;
  EXPECT_NE(r.output.find(c.message), std::string::npos) << r.output;
  const auto result_file = dir / "out" / "result.json";
  if (std::string(c.status).empty()) {
    EXPECT_FALSE(std::filesystem::exists(result_file));
    return;
  }
  std::ifstream f(result_file);
  ASSERT_TRUE(f) << "no result.json";
  const json result = json::parse(f);
  EXPECT_EQ(result["status"], c.status);
  if (result["status"] == "exact") {
    EXPECT_EQ(result["metrics"]["validated"], true);
  }
  if (c.exit_status == 2) {
    EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << "more than one line: " << r.output;
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, CliBadProblem, ::testing::ValuesIn(cases()), caseName);
