// The viewer page in a real browser: `ompl_kino_ro view` of a flown forest result and of a map
// result is opened in headless Chromium (software WebGL), which takes a screenshot and logs the
// page's console. The test checks that the page logged no error (JavaScript errors, console.error,
// requests the page's no-network policy blocked), and, from the screenshot, that the obstacles and
// the trajectory are drawn: the page reports where trajectory samples and obstacle centres land on
// screen and which colour each sample has, and the test looks for those colours at those pixels.
//
// Chromium is Debian's `chromium` (scripts/setup installs it; OKR_CHROMIUM overrides the path).
// Without it the test fails, unless OKR_SKIP_BROWSER_TESTS=1 is set (then it is skipped, saying so).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_runner.h"
#include "png_reader.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using okr_test::CliRun;
using okr_test::Image;
using okr_test::run;
using okr_test::shell;
using okr_test::tempDir;

constexpr int kWindowWidth = 1200, kWindowHeight = 900;
constexpr int kBrowserTimeoutS = 180;  // a loaded CI machine renders in software
constexpr int kColourTolerance = 40;   // per channel, for antialiased line edges
constexpr int kSearchRadiusPx = 2;     // the trajectory is drawn 4 px wide
constexpr int kBackgroundTolerance = 12;
constexpr std::size_t kMinProbes = 20;
// Parts of the trajectory may hide behind obstacles, and the vehicle covers its start.
constexpr double kMinTrajectoryShare = 0.5;
constexpr double kMinObstacleShare = 0.8;
// The vehicle's front arms are magenta (viewer.js), a hue neither the speed colours nor the grey
// obstacles take: red and blue this far above green.
constexpr int kMagentaMargin = 50;
constexpr int kDroneSearchRadiusPx = 6;

std::string quote(const std::string& s) { return "'" + s + "'"; }

/// Chromium's path, or "" (with the reason in `why`).
std::string findChromium(std::string& why) {
  if (const char* env = std::getenv("OKR_CHROMIUM")) return env;
  for (const char* p : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
    if (fs::exists(p)) return p;
  why = "Chromium not found (/usr/bin/chromium; scripts/setup installs Debian's chromium, or set OKR_CHROMIUM)";
  return "";
}

bool skipAllowed() {
  const char* env = std::getenv("OKR_SKIP_BROWSER_TESTS");
  return env && std::string(env) == "1";
}

struct BrowserRun {
  Image screenshot;
  json probe;            ///< what the page reported (viewer.js, "okr-probe")
  std::string log;       ///< Chromium's stderr, with the page's console lines
  std::string problems;  ///< console errors found in the log
};

/// Opens `page` (with the URL fragment `fragment`) in headless Chromium with a fresh profile:
/// screenshot + console log.
BrowserRun openInBrowser(const std::string& chromium, const fs::path& page, const std::string& fragment,
                         const fs::path& work) {
  const fs::path profile = work / "chromium-profile", png = work / "screenshot.png", log = work / "chromium.log";
  fs::remove_all(profile);
  fs::create_directories(profile);
  const std::string cmd = "timeout " + std::to_string(kBrowserTimeoutS) + " " + quote(chromium) +
                          " --headless --no-sandbox --disable-gpu --enable-unsafe-swiftshader --disable-quic"
                          " --no-first-run --disable-background-networking --disable-component-update --disable-sync"
                          " --hide-scrollbars --force-device-scale-factor=1 --enable-logging=stderr --v=0"
                          " --user-data-dir=" +
                          quote(profile.string()) + " --window-size=" + std::to_string(kWindowWidth) + "," +
                          std::to_string(kWindowHeight) + " --screenshot=" + quote(png.string()) + " " +
                          quote("file://" + fs::absolute(page).string() + fragment) + " > " + quote(log.string()) +
                          " 2>&1";
  const CliRun r = shell(cmd);
  BrowserRun b;
  std::ifstream in(log);
  b.log.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (r.status != 0 || !fs::exists(png)) {
    ADD_FAILURE() << "Chromium failed (exit " << r.status << "):\n" << b.log;
    return b;
  }
  b.screenshot = okr_test::readPng(png.string());
  // Console lines look like: [..:INFO:CONSOLE:12] "message", source: file:///.../view.html (12)
  std::istringstream lines(b.log);
  json pending = json::object();
  for (std::string line; std::getline(lines, line);) {
    if (line.find(":CONSOLE") == std::string::npos) continue;
    const std::size_t tag = line.find("\"okr-probe ");
    if (tag != std::string::npos) {
      // "okr-probe KEY JSON" lines, then "okr-probe end"; the last complete set counts.
      const std::size_t key = tag + 11, space = line.find(' ', key), end = line.rfind("\", source:");
      if (line.compare(key, 3, "end") == 0) {
        b.probe = pending;
        pending = json::object();
      } else if (space != std::string::npos && end != std::string::npos && space < end) {
        const json value = json::parse(line.substr(space + 1, end - space - 1), nullptr, false);
        if (value.is_discarded()) b.problems += "unreadable (cut?) probe line: " + line + "\n";
        pending[line.substr(key, space - key)] = value;
      }
    } else if (line.find("GL Driver Message") == std::string::npos) {
      // Any other console line is an error or a warning the page should not have (the page logs
      // nothing else; Chromium's GL performance notes about readPixels are not the page's).
      b.problems += line + "\n";
    }
  }
  return b;
}

bool near(const std::uint8_t* px, int r, int g, int b, int tolerance) {
  return std::abs(px[0] - r) <= tolerance && std::abs(px[1] - g) <= tolerance && std::abs(px[2] - b) <= tolerance;
}

struct DrawnCounts {
  std::size_t trajectory_probes = 0, trajectory_hits = 0, obstacle_probes = 0, obstacle_hits = 0;
  bool drone_drawn = false;
};

/// Which reported screen points show what the page says is there.
DrawnCounts countDrawn(const Image& img, const json& probe) {
  DrawnCounts c;
  const auto& bg = probe.at("background");
  const int bgr = bg[0], bgg = bg[1], bgb = bg[2];
  auto inside = [&](double x, double y) { return x >= 0 && y >= 0 && x < img.width && y < img.height; };
  for (const auto& s : probe.at("trajectory")) {
    const double x = s[0], y = s[1];
    if (!inside(x, y)) continue;
    ++c.trajectory_probes;
    bool hit = false;
    for (int dy = -kSearchRadiusPx; dy <= kSearchRadiusPx && !hit; ++dy)
      for (int dx = -kSearchRadiusPx; dx <= kSearchRadiusPx && !hit; ++dx) {
        const int px = static_cast<int>(x) + dx, py = static_cast<int>(y) + dy;
        hit = inside(px, py) && near(img.at(px, py), s[2], s[3], s[4], kColourTolerance);
      }
    c.trajectory_hits += hit;
  }
  for (const auto& o : probe.at("obstacles")) {
    const double x = o[0], y = o[1];
    if (!inside(x, y)) continue;
    ++c.obstacle_probes;
    c.obstacle_hits += !near(img.at(static_cast<int>(x), static_cast<int>(y)), bgr, bgg, bgb, kBackgroundTolerance);
  }
  if (probe.contains("drone") && probe["drone"].is_array()) {
    const int x = static_cast<int>(probe["drone"][0].get<double>()),
              y = static_cast<int>(probe["drone"][1].get<double>());
    for (int dy = -kDroneSearchRadiusPx; dy <= kDroneSearchRadiusPx; ++dy)
      for (int dx = -kDroneSearchRadiusPx; dx <= kDroneSearchRadiusPx; ++dx) {
        if (!inside(x + dx, y + dy)) continue;
        const std::uint8_t* p = img.at(x + dx, y + dy);
        c.drone_drawn = c.drone_drawn || (p[0] > p[1] + kMagentaMargin && p[2] > p[1] + kMagentaMargin);
      }
  }
  return c;
}

/// Renders RESULT_DIR/view.html and checks it. `at_time_s` >= 0 opens the page at that time of the
/// flight (view.html#t=...) and expects the vehicle to be drawn there.
void expectPageDrawn(const fs::path& result_dir, double at_time_s) {
  std::string why;
  const std::string chromium = findChromium(why);
  if (chromium.empty()) {
    if (skipAllowed()) GTEST_SKIP() << why << "; skipped because OKR_SKIP_BROWSER_TESTS=1";
    FAIL() << why << " (set OKR_SKIP_BROWSER_TESTS=1 to skip locally)";
  }
  const CliRun v = run("view " + result_dir.string());
  ASSERT_EQ(v.status, 0) << v.output;
  ASSERT_EQ(v.output.find("only the 2-D views"), std::string::npos)
      << "three.js is missing (scripts/setup installs libjs-three): " << v.output;

  const std::string fragment = at_time_s >= 0 ? "#t=" + std::to_string(at_time_s) : "";
  const BrowserRun b = openInBrowser(chromium, result_dir / "view.html", fragment, result_dir);
  ASSERT_FALSE(b.probe.is_null()) << "the page did not finish drawing (no okr-probe line); browser log:\n" << b.log;
  EXPECT_EQ(b.problems, "") << "the page logged errors or warnings";
  ASSERT_EQ(b.screenshot.width, kWindowWidth);

  const DrawnCounts c = countDrawn(b.screenshot, b.probe);
  const std::string counts = "trajectory " + std::to_string(c.trajectory_hits) + "/" +
                             std::to_string(c.trajectory_probes) + ", obstacles " + std::to_string(c.obstacle_hits) +
                             "/" + std::to_string(c.obstacle_probes) + "; page stats " + b.probe["stats"].dump();
  std::printf("%s: %s\n", result_dir.filename().c_str(), counts.c_str());
  EXPECT_GE(c.trajectory_probes, kMinProbes) << counts;
  EXPECT_GE(c.trajectory_hits, kMinTrajectoryShare * c.trajectory_probes) << counts;
  EXPECT_GE(c.obstacle_probes, kMinProbes) << counts;
  EXPECT_GE(c.obstacle_hits, kMinObstacleShare * c.obstacle_probes) << counts;
  if (at_time_s >= 0) {
    EXPECT_NEAR(b.probe.value("time_s", -1.0), at_time_s, 1e-6) << "the page did not open at #t=";
    EXPECT_TRUE(c.drone_drawn) << "no vehicle at its projected position; " << counts;
  }

  // The same checks reject a blank canvas: they can fail.
  Image blank = b.screenshot;
  const auto& bg = b.probe["background"];
  for (std::size_t i = 0; i < blank.rgb.size(); i += 3)
    for (int ch = 0; ch < 3; ++ch) blank.rgb[i + ch] = static_cast<std::uint8_t>(bg[ch].get<int>());
  const DrawnCounts none = countDrawn(blank, b.probe);
  EXPECT_EQ(none.trajectory_hits, 0u);
  EXPECT_EQ(none.obstacle_hits, 0u);
  EXPECT_FALSE(none.drone_drawn);
}

TEST(ViewerBrowser, FlownForestResultIsDrawn) {
  constexpr double kMidFlightS = 8.0;       // the forest flight lasts about 20 s
  constexpr long kForestIterations = 2000;  // enough for an exact, refined plan of forest seed 2
  const fs::path d = tempDir("viewer_browser_forest");
  ASSERT_EQ(run("scene --type forest --seed 2 --out " + (d / "scene.json").string()).status, 0);
  // A fixed iteration budget, not a time budget: the same plan and flight in every run, so the
  // vehicle is where it was checked to be visible at kMidFlightS (a time budget gave a different
  // trajectory on each run, at times with the vehicle behind a tree or the plan not refined).
  const CliRun plan = run("plan --scene " + (d / "scene.json").string() + " --seed 2 --refine --iterations " +
                          std::to_string(kForestIterations) + " --out " + d.string());
  ASSERT_EQ(plan.status, 0) << plan.output;
  ASSERT_NE(plan.output.find("status: exact"), std::string::npos) << plan.output;
  const CliRun fly = run("fly --scene " + (d / "scene.json").string() + " --trajectory " +
                         (d / "result.json").string() + " --out " + (d / "flight").string());
  ASSERT_EQ(fly.status, 0) << fly.output;
  expectPageDrawn(d, kMidFlightS);
}

// A voxel map (a point cloud: ground, two walls with a gap, a column), drawn as instanced boxes.
TEST(ViewerBrowser, MapResultIsDrawn) {
  const fs::path d = tempDir("viewer_browser_map");
  constexpr double kStep = 0.1;  // m, the cloud's spacing = the voxel size
  std::string points;
  long count = 0;
  auto add = [&](double x, double y, double z) {
    points += std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + "\n";
    ++count;
  };
  for (double x = -5; x < 5; x += kStep)
    for (double y = -10; y < 10; y += kStep) add(x + 0.05, y + 0.05, 0.05);  // ground
  for (double z = 0.1; z < 3; z += kStep)
    for (double x = -5; x < 5; x += kStep)
      if (std::abs(x) > 1.0) add(x + 0.05, 0.05, z + 0.05);  // a wall across y = 0 with a 2 m gap
  for (double z = 0.1; z < 3; z += kStep)
    for (double a = 0; a < 6.283; a += 0.1) add(3 + 0.5 * std::cos(a), -5 + 0.5 * std::sin(a), z);  // a column
  std::ofstream(d / "map.pcd") << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " << count
                               << "\nHEIGHT 1\nPOINTS " << count << "\nDATA ascii\n"
                               << points;
  ASSERT_EQ(run("scene --from " + (d / "map.pcd").string() + " --out " + (d / "scene.json").string()).status, 0);
  const CliRun plan = run("plan --scene " + (d / "scene.json").string() +
                          " --start 0,-8,1.5 --goal 0,8,1.5 --iterations 2000 --out " + d.string());
  ASSERT_EQ(plan.status, 0) << plan.output;
  expectPageDrawn(d, -1.0);
}

// The log check can fail: a page that throws and requests a URL (blocked by the page's policy) is
// caught. The page is a real view.html with both injected before its end.
TEST(ViewerBrowser, ErrorsAndBlockedRequestsInThePageAreCaught) {
  std::string why;
  const std::string chromium = findChromium(why);
  if (chromium.empty()) {
    if (skipAllowed()) GTEST_SKIP() << why << "; skipped because OKR_SKIP_BROWSER_TESTS=1";
    FAIL() << why << " (set OKR_SKIP_BROWSER_TESTS=1 to skip locally)";
  }
  const fs::path d = tempDir("viewer_browser_errors");
  std::ofstream(d / "result.json") << R"({"status":"exact","planner":"x","trajectory":{"segments":[
      {"duration":1.0,"coefficients":[[0,1,0,0,0,0],[0,0,0,0,0,0],[1,0,0,0,0,0]]}]}})";
  ASSERT_EQ(run("view " + d.string()).status, 0);
  std::ifstream in(d / "view.html");
  std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t end = html.rfind("</body>");
  ASSERT_NE(end, std::string::npos);
  // 192.0.2.1 is a documentation address (RFC 5737): never a real host.
  html.insert(end, "<img src='http://192.0.2.1/x.png'><script>noSuchFunction();</script>");
  std::ofstream(d / "broken.html") << html;
  const BrowserRun b = openInBrowser(chromium, d / "broken.html", "", d);
  EXPECT_NE(b.problems.find("noSuchFunction is not defined"), std::string::npos) << b.log;
  EXPECT_NE(b.problems.find("192.0.2.1"), std::string::npos) << b.log;
  EXPECT_FALSE(b.probe.is_null()) << "the viewer itself should still have drawn";
}

}  // namespace
