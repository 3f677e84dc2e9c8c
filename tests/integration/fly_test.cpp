// `ompl_kino_ro fly` on a hand-made trajectory whose clearance is known in closed form: the summary's
// clearance figures (closest approach, time near obstacles, contact), the yaw modes (velocity, a yaw
// profile in the trajectory file, a fixed yaw), the controller variants, seeded disturbances, and
// clear errors for bad yaw input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_runner.h"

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

// A sphere of radius 0.67 m at (5, 1, 1) beside the line y = 0, z = 1; robot radius 0.3 m. Along the
// line the clearance is sqrt((x − 5)² + 1) − 0.97: least (0.03 m) at x = 5, below 0.05 m for
// |x − 5| < sqrt(1.02² − 1) = 0.201 m.
const char* kScene = R"({"bounds":{"min":[-2,-3,0],"max":[12,3,3]},"resolution":0.1,"robot_radius":0.3,
  "start":[0,0,1],"goal":[10,0,1],"seed":1,"generator":{"name":"manual","parameters":{}},
  "obstacles":[{"type":"sphere","center":[5,1,1],"radius":0.67}]})";

// 10 m along x in 4 s, rest to rest: x = 10 (10 s³ − 15 s⁴ + 6 s⁵), s = t/4; x = 5 m at t = 2 s, at
// 1.875 · 10 / 4 = 4.6875 m/s. Optionally with a yaw profile ψ = yaw0 + yaw_rate t.
json straightLine(bool with_yaw, double yaw0 = 0.0, double yaw_rate = 0.0) {
  json seg = {
      {"duration", 4.0},
      {"coefficients", {{0, 0, 0, 100.0 / 64, -150.0 / 256, 60.0 / 1024}, {0, 0, 0, 0, 0, 0}, {1, 0, 0, 0, 0, 0}}}};
  if (with_yaw) seg["yaw"] = {yaw0, yaw_rate};
  return {{"status", "exact"}, {"trajectory", {{"segments", json::array({seg})}}}};
}

struct Flight {
  CliRun run;
  json summary;
};

Flight fly(const fs::path& d, const json& trajectory, const std::string& extra) {
  std::ofstream(d / "scene.json") << kScene;
  std::ofstream(d / "traj.json") << trajectory.dump();
  const fs::path out = d / "out";
  fs::remove_all(out);
  Flight f{run("fly --scene " + (d / "scene.json").string() + " --trajectory " + (d / "traj.json").string() + " " +
               extra + " --out " + out.string()),
           json()};
  if (f.run.status == 0) f.summary = readJson(out / "summary.json");
  return f;
}

TEST(Fly, SummaryHasTheClosestApproachAndTheTimeNearObstacles) {
  const fs::path d = tempDir("fly_clearance");
  const Flight f = fly(d, straightLine(false), "");
  ASSERT_EQ(f.run.status, 0) << f.run.output;
  const json& s = f.summary;
  for (const char* key : {"rms_tracking_error_m", "max_tracking_error_m", "min_clearance_m", "max_tilt_deg",
                          "motor_saturation_s", "sim_time_s", "wall_time_s"})
    EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_NEAR(s["min_clearance_m"].get<double>(), 0.03, 0.003);
  EXPECT_FALSE(s["contact"].get<bool>());
  EXPECT_NEAR(s["closest_approach_t_s"].get<double>(), 2.0, 0.006);
  EXPECT_NEAR(s["closest_approach_position"][0].get<double>(), 5.0, 0.03);
  EXPECT_NEAR(s["closest_approach_position"][1].get<double>(), 0.0, 0.01);
  EXPECT_NEAR(s["closest_approach_position"][2].get<double>(), 1.0, 0.01);
  EXPECT_NEAR(s["time_near_obstacle_s"].get<double>(), 2.0 * std::sqrt(1.02 * 1.02 - 1.0) / 4.6875, 0.012);
  EXPECT_DOUBLE_EQ(s["near_obstacle_distance_m"].get<double>(), 0.05);
  EXPECT_LT(s["rms_tracking_error_m"].get<double>(), 0.005);
  EXPECT_EQ(s["yaw_mode"], "velocity");
  EXPECT_EQ(s["controller"], "full");
  EXPECT_NE(f.run.output.find("min clearance"), std::string::npos) << f.run.output;
  EXPECT_NE(f.run.output.find("within 0.05 m of an obstacle"), std::string::npos) << f.run.output;

  // The authors' controller on the same line: centimetres (drag, no feed-forward), and it says so.
  const Flight authors = fly(d, straightLine(false), "--controller authors");
  ASSERT_EQ(authors.run.status, 0) << authors.run.output;
  EXPECT_EQ(authors.summary["controller"], "authors");
  EXPECT_FALSE(authors.summary["rate_feedforward"].get<bool>());
  EXPECT_GT(authors.summary["rms_tracking_error_m"].get<double>(), 5.0 * s["rms_tracking_error_m"].get<double>());
}

TEST(Fly, FliesTheYawProfileOfTheTrajectoryFileOrAGivenYaw) {
  const fs::path d = tempDir("fly_yaw");
  const Flight f = fly(d, straightLine(true, 0.2, 0.25), "");
  ASSERT_EQ(f.run.status, 0) << f.run.output;
  EXPECT_EQ(f.summary["yaw_mode"], "trajectory");
  EXPECT_LT(f.summary["max_yaw_error_rad"].get<double>(), 0.01);
  // The log's desired yaw is the file's profile (held after the end, at 0.2 + 0.25 · 4).
  std::ifstream log(d / "out" / "flight_log.csv");
  std::string header, line;
  std::getline(log, header);
  EXPECT_NE(header.find("yaw_ref_rad"), std::string::npos);
  EXPECT_NE(header.find("heading_rad"), std::string::npos);
  int rows = 0;
  while (std::getline(log, line)) {
    std::stringstream ss(line);
    std::vector<double> v;
    for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
    ASSERT_GE(v.size(), 17u);
    const double t = v[0], yaw_ref = v[16];
    EXPECT_NEAR(yaw_ref, 0.2 + 0.25 * std::min(t, 4.0), 1e-5) << "t = " << t;
    ++rows;
  }
  EXPECT_EQ(rows, 1000);  // 5 s at 200 Hz

  const Flight velocity = fly(d, straightLine(true, 0.2, 0.25), "--yaw velocity");
  ASSERT_EQ(velocity.run.status, 0) << velocity.run.output;
  EXPECT_EQ(velocity.summary["yaw_mode"], "velocity");
  const Flight fixed = fly(d, straightLine(false), "--yaw -1.2");
  ASSERT_EQ(fixed.run.status, 0) << fixed.run.output;
  EXPECT_EQ(fixed.summary["yaw_mode"], "fixed");
  EXPECT_DOUBLE_EQ(fixed.summary["fixed_yaw_rad"].get<double>(), -1.2);
}

TEST(Fly, BadYawInputIsAClearError) {
  const fs::path d = tempDir("fly_bad_yaw");
  json partial = straightLine(true);
  partial["trajectory"]["segments"].push_back(
      {{"duration", 1.0}, {"coefficients", {{10, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 0}, {1, 0, 0, 0, 0, 0}}}});
  json jump = partial;
  jump["trajectory"]["segments"][1]["yaw"] = {1.0};
  json bad = straightLine(true);
  bad["trajectory"]["segments"][0]["yaw"] = {"x"};
  struct Case {
    json trajectory;
    std::string extra, message;
  };
  for (const Case& c :
       {Case{partial, "", "has no \"yaw\""}, Case{jump, "", "yaw starts 1 rad away"},
        Case{bad, "", "yaw coefficient is not a number"}, Case{straightLine(false), "--yaw trajectory", "no \"yaw\""},
        Case{straightLine(false), "--yaw sideways", "--yaw must be"},
        Case{straightLine(false), "--controller fast", "--controller must be"},
        Case{straightLine(false), "--gusts -1", "--gusts"}}) {
    const Flight f = fly(d, c.trajectory, c.extra);
    EXPECT_EQ(f.run.status, 2) << c.message << ": " << f.run.output;
    EXPECT_NE(f.run.output.find(c.message), std::string::npos) << f.run.output;
  }
}

TEST(Fly, WindGustsAndNoiseAreReproducibleForASeed) {
  const fs::path d = tempDir("fly_seeded");
  const std::string disturbed = "--wind 3,0,0 --gusts 1 --position-noise 0.01 --seed 4";
  const Flight a = fly(d, straightLine(false), disturbed), b = fly(d, straightLine(false), disturbed);
  ASSERT_EQ(a.run.status, 0) << a.run.output;
  ASSERT_EQ(b.run.status, 0) << b.run.output;
  EXPECT_EQ(a.summary["rms_tracking_error_m"], b.summary["rms_tracking_error_m"]);
  EXPECT_EQ(a.summary["min_clearance_m"], b.summary["min_clearance_m"]);
  EXPECT_DOUBLE_EQ(a.summary["gusts_std_mps"].get<double>(), 1.0);
  EXPECT_LT(a.summary["max_tracking_error_m"].get<double>(), 0.03);
  const Flight c = fly(d, straightLine(false), "--wind 3,0,0 --gusts 1 --position-noise 0.01 --seed 5");
  ASSERT_EQ(c.run.status, 0) << c.run.output;
  EXPECT_NE(a.summary["rms_tracking_error_m"], c.summary["rms_tracking_error_m"]);
}

}  // namespace
