// `ompl_kino_ro view` without a browser: which files it finds, what data the 3-D tab gets (parsed
// from the page), and its errors. The page in a real browser: viewer_browser_test.cpp.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_runner.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using okr_test::CliRun;
using okr_test::run;
using okr_test::tempDir;

std::string readText(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// The JSON of <script type='application/json' id='okr-data'> in a view.html.
json pageData(const fs::path& page) {
  const std::string html = readText(page);
  const std::string tag = "<script type='application/json' id='okr-data'>";
  const std::size_t a = html.find(tag);
  if (a == std::string::npos) return json();
  const std::size_t b = html.find("</script>", a);
  return json::parse(html.substr(a + tag.size(), b - a - tag.size()));
}

/// Base64 length of n bytes.
std::size_t base64Length(std::size_t bytes) { return (bytes + 2) / 3 * 4; }

// A straight 1 s segment from (0, 0, 1) to (1, 0, 1) at 1 m/s, in a small scene with a sphere.
void writeSmallResult(const fs::path& d, const std::string& extra = "") {
  std::ofstream(d / "result.json") << R"({"status":"exact","planner":"x","seed":4,)" << extra
                                   << R"("trajectory":{"segments":[
      {"duration":1.0,"coefficients":[[0,1,0,0,0,0],[0,0,0,0,0,0],[1,0,0,0,0,0]]}]},"metrics":{"cost":1}})";
}

void writeSmallScene(const fs::path& d) {
  std::ofstream(d / "scene.json") << R"({"name":"t","seed":1,"bounds":{"min":[-1,-1,0],"max":[2,2,2]},
      "obstacles":[{"type":"sphere","center":[0.5,0.5,1],"radius":0.2},
                   {"type":"cylinder","center":[1.5,1.5,1],"radius":0.1,"height":2},
                   {"type":"box","center":[0,1.5,1],"size":[0.2,0.2,2],"yaw":0.3},
                   {"type":"box","center":[0,0,5],"size":[4,4,0.2]}]})";
}

TEST(ViewPage, TheThreeDTabGetsTheSceneTrajectoryAndStartGoal) {
  const fs::path d = tempDir("view_data");
  writeSmallResult(d);
  writeSmallScene(d);
  ASSERT_EQ(run("view " + d.string()).status, 0);
  const json data = pageData(d / "view.html");
  ASSERT_TRUE(data.is_object()) << "no 3-D data in the page (libjs-three installed?)";
  const json& ob = data["obstacles"];
  EXPECT_EQ(ob["spheres"]["count"], 1);
  EXPECT_EQ(ob["cylinders"]["count"], 1);
  EXPECT_EQ(ob["boxes"]["count"], 1);  // the yawed box
  EXPECT_EQ(ob["hidden_above"], 1);    // the slab above the bounds would hide the scene
  EXPECT_EQ(ob["spheres"]["f32"].get<std::string>().size(), base64Length(4 * 4));
  EXPECT_EQ(ob["boxes"]["f32"].get<std::string>().size(), base64Length(7 * 4));
  // 1 s sampled every 0.02 s: 51 samples of (t, x, y, z, speed) and their colours.
  EXPECT_EQ(data["trajectory"]["count"], 51);
  EXPECT_EQ(data["trajectory"]["f32"].get<std::string>().size(), base64Length(51 * 5 * 4));
  EXPECT_EQ(data["trajectory"]["rgb"].get<std::string>().size(), base64Length(51 * 3));
  EXPECT_DOUBLE_EQ(data["max_speed"].get<double>(), 1.0);
  // No start/goal in result or scene: the trajectory's ends.
  EXPECT_EQ(data["start"], json::array({0.0, 0.0, 1.0}));
  EXPECT_EQ(data["goal"], json::array({1.0, 0.0, 1.0}));
  EXPECT_FALSE(data.contains("flight"));
  EXPECT_FALSE(data.contains("tree"));
}

// A voxel map's boxes travel as 16-bit lattice indices (12 bytes a box), not as floats.
TEST(ViewPage, VoxelMapsAreEncodedAsLatticeBoxes) {
  const fs::path d = tempDir("view_voxels");
  std::string pts;
  long n = 0;
  for (int i = 0; i < 30; ++i)
    for (int k = 0; k < 10; ++k) {
      pts += std::to_string(0.05 + 0.1 * i) + " 0.05 " + std::to_string(0.05 + 0.1 * k * (i % 3 == 0 ? 1 : 0.5)) + "\n";
      ++n;
    }
  std::ofstream(d / "map.pcd") << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " << n
                               << "\nHEIGHT 1\nPOINTS " << n << "\nDATA ascii\n"
                               << pts;
  writeSmallResult(d);
  const CliRun r = run("view " + d.string() + " --scene " + (d / "map.pcd").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const json data = pageData(d / "view.html");
  const json& vb = data["obstacles"]["voxel_boxes"];
  ASSERT_TRUE(vb.is_object());
  const std::size_t boxes = vb["count"];
  EXPECT_GT(boxes, 0u);
  EXPECT_EQ(data["obstacles"]["boxes"]["count"], 0);  // none as floats
  EXPECT_EQ(vb["u16"].get<std::string>().size(), base64Length(boxes * 6 * 2));
  EXPECT_DOUBLE_EQ(vb["resolution"].get<double>(), 0.1);
  const std::string html = readText(d / "view.html");
  EXPECT_NE(html.find(std::to_string(boxes) + " obstacles"), std::string::npos);
}

TEST(ViewPage, FindsTheFlightOfAFlyFolderAndTheTree) {
  // The layout of `fly --out D` that planned first: D/plan/result.json, D/flight_log.csv.
  const fs::path d = tempDir("view_fly_folder");
  fs::create_directories(d / "plan");
  writeSmallResult(d / "plan", R"("tree":{"vertices":[[0,0,1],[1,0,1],[0,1,1]],"edges":[[0,1],[0,2]]},)");
  std::ofstream(d / "flight_log.csv") << "t_s,x_m,y_m,z_m,roll_rad,pitch_rad,yaw_rad,tracking_error_m\n"
                                      << "0,0,0,1,0,0,0,0\n0.5,0.5,0,1,0.01,0.02,0.5,0.001\n1,1,0,1,0,0,1,0\n";
  std::ofstream(d / "summary.json") << R"({"rms_tracking_error_m":0.001})";
  const CliRun r = run("view " + d.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(d / "view.html"));
  const json data = pageData(d / "view.html");
  EXPECT_EQ(data["flight"]["count"], 3);
  EXPECT_EQ(data["flight"]["f32"].get<std::string>().size(), base64Length(3 * 7 * 4));
  EXPECT_EQ(data["tree"]["count"], 2);
  EXPECT_NE(readText(d / "view.html").find("rms_tracking_error_m"), std::string::npos);
}

TEST(ViewPage, ABuiltInSceneIsGeneratedWithTheResultsSeed) {
  const fs::path d = tempDir("view_builtin");
  writeSmallResult(d);  // seed 4
  ASSERT_EQ(run("view " + d.string() + " --scene walls").status, 0);
  EXPECT_NE(readText(d / "view.html").find("scene walls (seed 4,"), std::string::npos);
  ASSERT_EQ(run("view " + d.string() + " --scene walls --seed 7").status, 0);
  EXPECT_NE(readText(d / "view.html").find("scene walls (seed 7,"), std::string::npos);
}

// Behind the 3-D tab, the 2-D views wait as inert text (a script element the browser does not run
// or parse as markup); the 2-D section itself is empty until shown.
TEST(ViewPage, TheTwoDViewsBehindTheThreeDTabAreInertText) {
  const fs::path d = tempDir("view_deferred_2d");
  writeSmallResult(d);
  writeSmallScene(d);
  ASSERT_EQ(run("view " + d.string()).status, 0);
  const std::string html = readText(d / "view.html");
  ASSERT_NE(html.find("okr-data"), std::string::npos) << "no 3-D tab (libjs-three installed?)";
  EXPECT_NE(html.find("<section class='okr-tab' id='okr-2d' hidden></section>"), std::string::npos);
  const std::string tag = "<script type='text/html' id='okr-2d-markup'>";
  const std::size_t a = html.find(tag);
  ASSERT_NE(a, std::string::npos);
  const std::size_t b = html.find("</script>", a);
  const std::string markup = html.substr(a + tag.size(), b - a - tag.size());
  std::size_t svgs = 0;
  for (std::size_t i = markup.find("<svg"); i != std::string::npos; i = markup.find("<svg", i + 1)) ++svgs;
  EXPECT_EQ(svgs, 2u);  // top and side views, whole
  EXPECT_NE(markup.rfind("</svg></div>"), std::string::npos);
  // No SVG markup outside it: the browser builds no SVG element before the 3-D view.
  EXPECT_EQ(html.find("<svg"), a + tag.size() + markup.find("<svg"));
}

TEST(ViewPage, WithoutThreeJsThePageKeepsTheTwoDViewsAndSaysWhy) {
  const fs::path d = tempDir("view_no_three");
  writeSmallResult(d);
  writeSmallScene(d);
  const CliRun r = run("view " + d.string() + " --three-js " + (d / "nowhere").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("three.min.js not found: the page has only the 2-D views"), std::string::npos) << r.output;
  const std::string html = readText(d / "view.html");
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_EQ(html.find("okr-data"), std::string::npos);
  EXPECT_NE(html.find("install Debian's libjs-three"), std::string::npos);
}

TEST(ViewPage, BadInputsNameTheFileAndTheProblem) {
  const fs::path d = tempDir("view_errors");
  CliRun r = run("view " + (d / "missing").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("missing: no such folder"), std::string::npos) << r.output;
  r = run("view " + d.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("result.json: no such file (give the --out DIR of plan, refine or fly"), std::string::npos)
      << r.output;
  writeSmallResult(d);
  r = run("view " + d.string() + " --scene forrest");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("unknown scene 'forrest': neither a built-in scene (forest, cave, corridor, walls)"),
            std::string::npos)
      << r.output;
  fs::create_directories(d / "flight");
  std::ofstream(d / "flight" / "flight_log.csv")
      << "t_s,x_m,y_m,z_m,roll_rad,pitch_rad,yaw_rad\n0,0,0,1,0,0,0\n1,x,0,1,0,0,0\n";
  r = run("view " + d.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("flight_log.csv:3: 'x_m' is not a finite number ('x')"), std::string::npos) << r.output;
  std::ofstream(d / "flight" / "flight_log.csv") << "t_s,x_m\n0,0\n";
  r = run("view " + d.string());
  EXPECT_NE(r.output.find("flight_log.csv: no column 'y_m'"), std::string::npos) << r.output;
  r = run("view " + d.string() + " --flight " + (d / "elsewhere").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("elsewhere/flight_log.csv: no such file"), std::string::npos) << r.output;
  fs::remove_all(d / "flight");
  writeSmallResult(d, R"("tree":{"vertices":[[0,0,1]],"edges":[[0,3]]},)");
  r = run("view " + d.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("\"tree\": edge 0 is not a pair of vertex indices below 1"), std::string::npos) << r.output;
  r = run("view " + d.string() + " " + d.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("expects one RESULT_DIR"), std::string::npos) << r.output;
}

}  // namespace
