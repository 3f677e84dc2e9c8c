// The command-line tool as a user runs it: exit statuses, messages, output files (docs/cli.md).
#include <gtest/gtest.h>

#include "cli_runner.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

namespace {

namespace fs = std::filesystem;

using okr_test::CliRun;
using okr_test::run;
using okr_test::tempDir;

TEST(Cli, NoArgumentsIsAUsageError) {
  const CliRun r = run("");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("usage"), std::string::npos);
}

TEST(Cli, UnknownCommandIsAUsageError) {
  const CliRun r = run("frobnicate");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("unknown command"), std::string::npos);
}

TEST(Cli, SteerPrintsOptimalDuration) {
  const CliRun r = run("steer --from 0,0,1 --to 10,0,1");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("tau* ="), std::string::npos) << r.output;
}

TEST(Cli, SteerRejectsNonFiniteAndMalformedNumbers) {
  for (const char* bad : {"--from nan,0,0", "--to 1,2", "--to 1,x,3", "--rho -1", "--bogus 3"}) {
    const CliRun r = run(std::string("steer ") + bad);
    EXPECT_EQ(r.status, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("ompl_kino_ro steer:"), std::string::npos) << r.output;
  }
}

TEST(Cli, ParamsListsEachPlannersTableAndRejectsUnknownPlanners) {
  for (const auto& [planner, parameter] :
       {std::pair{"krrtstar", "near_cost_bound"}, std::pair{"kastar", "jerk_levels"}}) {
    const CliRun r = run(std::string("params --planner ") + planner);
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find(parameter), std::string::npos) << r.output;
  }
  const CliRun r = run("params --planner nope");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("kastar"), std::string::npos) << r.output;
}

TEST(Cli, ViewWritesSelfContainedPage) {
  const fs::path d = tempDir("view");
  std::ofstream(d / "result.json") << R"({"status":"exact","planner":"x","trajectory":{"segments":[
      {"duration":1.0,"coefficients":[[0,1,0,0,0,0],[0,0,0,0,0,0],[1,0,0,0,0,0]]}]},"metrics":{"cost":1}})";
  std::ofstream(d / "scene.json") << R"({"name":"t","seed":1,"bounds":{"min":[-1,-1,0],"max":[2,2,2]},
      "obstacles":[{"type":"sphere","center":[0.5,0.5,1],"radius":0.2}]})";
  const CliRun r = run("view " + d.string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(d / "view.html");
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("<svg"), std::string::npos);
  // No external resources. The browser enforces it: the page forbids every request (its
  // Content-Security-Policy; the browser test checks that nothing was blocked).
  EXPECT_NE(html.find("<meta http-equiv='Content-Security-Policy' content=\"default-src 'none'; script-src "
                      "'unsafe-inline'; style-src 'unsafe-inline'; img-src data: blob:\">"),
            std::string::npos);
  for (const char* loader : {"<script src", "<link", "@import", "url(http", "<iframe", "<img src=\"http"})
    EXPECT_EQ(html.find(loader), std::string::npos) << loader;
  // Outside the inlined three.js (whose comments and XML namespace names hold URLs), every URL (of
  // any scheme) in the page is the SVG namespace name.
  std::string own = html;
  const std::size_t vendor = own.find("<script data-vendor='three.js'>");
  ASSERT_NE(vendor, std::string::npos) << "no 3-D view: is libjs-three installed (scripts/setup)?";
  own.erase(vendor, own.find("</script>", vendor) - vendor);
  std::size_t urls = 0, namespaces = 0;
  for (std::size_t i = own.find("://"); i != std::string::npos; i = own.find("://", i + 1)) ++urls;
  for (std::size_t i = own.find("http://www.w3.org/2000/svg"); i != std::string::npos;
       i = own.find("http://www.w3.org/2000/svg", i + 1))
    ++namespaces;
  EXPECT_EQ(urls, namespaces);
}

TEST(Cli, ViewOfMissingOrMalformedResultFails) {
  const fs::path d = tempDir("view_bad");
  EXPECT_EQ(run("view " + d.string()).status, 2);
  std::ofstream(d / "result.json") << "{ not json";
  const CliRun r = run("view " + d.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("not valid JSON"), std::string::npos) << r.output;
}

}  // namespace
