// What plan, fly and bench write besides their results: the pictures (--plot FILE.png, the bench
// report's figures) are valid PNG files, a missing matplotlib is a clear message and not a failure,
// and the progress lines (--progress) go to stderr, only when asked for or on a terminal.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>

#include "../support/test_budget.h"
#include "cli_runner.h"
#include "png_reader.h"

namespace {

namespace fs = std::filesystem;
using okr_test::CliRun;
using okr_test::run;
using okr_test::shell;
using okr_test::tempDir;

constexpr const char* kDebianPython = "/usr/bin/python3";
constexpr int kMinPictureWidthPx = 500;  // plot_result.py: 1430 px; the bench figures: 700 px and more
constexpr std::size_t kMinColours = 50;  // a drawn picture, not a blank or single-colour image

bool matplotlibAvailable() { return shell(std::string(kDebianPython) + " -c 'import matplotlib'").status == 0; }

#define SKIP_WITHOUT_MATPLOTLIB()                                                                                  \
  if (!matplotlibAvailable())                                                                                      \
  GTEST_SKIP() << kDebianPython << " has no matplotlib (Debian: python3-matplotlib, installed by scripts/setup): " \
               << "no picture can be drawn"

/// The file is a PNG that decodes (signature, chunks, inflated rows) and shows a drawing.
void expectDrawnPng(const fs::path& file) {
  ASSERT_TRUE(fs::exists(file)) << file;
  okr_test::Image img;
  ASSERT_NO_THROW(img = okr_test::readPng(file.string())) << file;
  EXPECT_GE(img.width, kMinPictureWidthPx) << file;
  EXPECT_GT(img.height, 0) << file;
  std::set<std::uint32_t> colours;
  for (std::size_t i = 0; i + 2 < img.rgb.size() && colours.size() < kMinColours; i += 3)
    colours.insert(std::uint32_t{img.rgb[i]} << 16 | std::uint32_t{img.rgb[i + 1]} << 8 | img.rgb[i + 2]);
  EXPECT_GE(colours.size(), kMinColours) << file << " looks blank";
}

/// Runs the tool with stderr into `err_file`; returns stdout and the status.
CliRun runSplit(const std::string& args, const fs::path& err_file) {
  return shell("{ " + std::string(OKR_CLI) + " " + args + " 2>'" + err_file.string() + "'; }");
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A refined plan (front-end and refined trajectories) and its flight, each with its picture.
TEST(CliPlots, PlanAndFlyWriteTheirPictures) {
  SKIP_WITHOUT_MATPLOTLIB();
  const fs::path d = tempDir("cli_plots");
  const CliRun plan =
      run("plan --scene walls --refine --iterations 1000 --out " + d.string() + " --plot " + (d / "plan.png").string());
  ASSERT_EQ(plan.status, 0) << plan.output;
  EXPECT_NE(plan.output.find("wrote " + (d / "plan.png").string()), std::string::npos) << plan.output;
  expectDrawnPng(d / "plan.png");
  // The picture may go into a folder of its own, made if needed.
  const CliRun fly = run("fly --scene walls --trajectory " + (d / "result.json").string() + " --out " +
                         (d / "flight").string() + " --plot " + (d / "pictures" / "fly.png").string());
  ASSERT_EQ(fly.status, 0) << fly.output;
  expectDrawnPng(d / "pictures" / "fly.png");
  // A built-in scene given by name is drawn too (written to a scratch scene file, removed afterwards).
  EXPECT_FALSE(fs::exists(d / ".plot_scene.json"));
}

// A trajectory flown without --scene: the picture spans the trajectory, with no obstacles.
TEST(CliPlots, AFlightWithoutASceneIsDrawnToo) {
  SKIP_WITHOUT_MATPLOTLIB();
  const fs::path d = tempDir("cli_plots_noscene");
  ASSERT_EQ(run("plan --scene walls --iterations 300 --out " + d.string()).status, 0);
  const CliRun fly = run("fly --trajectory " + (d / "result.json").string() + " --out " + (d / "flight").string() +
                         " --plot " + (d / "fly.png").string());
  ASSERT_EQ(fly.status, 0) << fly.output;
  expectDrawnPng(d / "fly.png");
}

// The bench report's figures are valid pictures.
TEST(CliPlots, BenchWritesTheReportFigures) {
  SKIP_WITHOUT_MATPLOTLIB();
  const fs::path d = tempDir("cli_plots_bench");
  const CliRun r = run("bench --suite convergence --scenes walls --runs 1 --time " + okr_test::budgetArg(0.3) +
                       " --out " + d.string());
  ASSERT_EQ(r.status, 0) << r.output;
  expectDrawnPng(d / "convergence.png");
}

// A Python without matplotlib (Debian's, with its site packages switched off): the plan is written
// and the command succeeds; stderr says what is missing and that no picture was written.
TEST(CliPlots, MissingMatplotlibIsAClearMessageNotAFailure) {
  const fs::path d = tempDir("cli_plots_nompl");
  const fs::path python = d / "python-without-matplotlib";
  std::ofstream(python) << "#!/bin/sh\nexec " << kDebianPython << " -S \"$@\"\n";
  fs::permissions(python, fs::perms::owner_all);
  ASSERT_NE(shell(python.string() + " -c 'import matplotlib'").status, 0) << "the wrapper still finds matplotlib";
  const CliRun r =
      shell("OKR_PYTHON=" + python.string() + " " + OKR_CLI + " plan --scene walls --iterations 200 --out " +
            d.string() + " --plot " + (d / "plan.png").string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("No module named 'matplotlib'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("python3-matplotlib"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ompl_kino_ro plan: --plot: no picture written"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(d / "result.json"));
  EXPECT_FALSE(fs::exists(d / "plan.png"));
  const CliRun none =
      shell("OKR_PYTHON=/nonexistent/python3 " + std::string(OKR_CLI) + " plan --scene walls --iterations 200 --out " +
            d.string() + " --plot " + (d / "plan.png").string());
  EXPECT_EQ(none.status, 0) << none.output;
  EXPECT_NE(none.output.find("/nonexistent/python3 not found"), std::string::npos) << none.output;
}

// A bad --plot is a usage error before anything runs.
TEST(CliPlots, ABadPictureNameFailsBeforePlanning) {
  const fs::path d = tempDir("cli_plots_bad");
  std::ofstream(d / "a_file") << "x";
  const CliRun ext = run("plan --scene walls --iterations 50 --out " + (d / "o1").string() + " --plot x.jpg");
  EXPECT_EQ(ext.status, 2) << ext.output;
  EXPECT_NE(ext.output.find("--plot expects a FILE.png, got 'x.jpg'"), std::string::npos) << ext.output;
  const std::string blocked = (d / "a_file" / "p.png").string();
  const CliRun folder = run("plan --scene walls --iterations 50 --out " + (d / "o2").string() + " --plot " + blocked);
  EXPECT_EQ(folder.status, 2) << folder.output;
  EXPECT_NE(folder.output.find("--plot " + blocked + ": cannot create its folder"), std::string::npos) << folder.output;
  EXPECT_FALSE(fs::exists(d / "o1" / "result.json"));
  EXPECT_FALSE(fs::exists(d / "o2" / "result.json"));
}

// A 2.5 s plan prints progress lines (at 1 s and 2 s) on stderr with --progress always, none by
// default when stderr is not a terminal, and none with --progress never; stdout never has them.
TEST(CliProgress, PlanShowsElapsedAndRemainingOnStderrWhenAsked) {
  const fs::path d = tempDir("cli_progress_plan");
  const std::string plan = "plan --scene walls --time " + okr_test::budgetArg(2.5) + " --out " + d.string();
  const CliRun always = runSplit(plan + " --progress always", d / "always.err");
  ASSERT_EQ(always.status, 0) << always.output;
  const std::string err = readFile(d / "always.err");
  // One line a second (the exact seconds depend on the machine's load).
  const std::regex line("plan: planning, [0-9]+ s elapsed, [0-9]+ s remaining(; best cost/rho [0-9.]+)?\n");
  const auto lines = std::distance(std::sregex_iterator(err.begin(), err.end(), line), std::sregex_iterator());
  EXPECT_GE(lines, 2) << err;
  EXPECT_EQ(always.output.find("plan: planning"), std::string::npos) << always.output;
  for (const std::string& quiet : {std::string(""), std::string(" --progress never")}) {
    const CliRun r = runSplit(plan + quiet, d / "quiet.err");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(readFile(d / "quiet.err"), "") << quiet;
  }
  const CliRun bad = run(plan + " --progress sometimes");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.output.find("--progress must be auto, always or never (got 'sometimes')"), std::string::npos)
      << bad.output;
}

// On a terminal (a pseudo-terminal made by util-linux's `script`) the default shows the line,
// rewritten in place, and clears it before the command's own output.
TEST(CliProgress, OnATerminalTheLineIsRewrittenInPlaceAndCleared) {
  if (shell("command -v script").status != 0) GTEST_SKIP() << "util-linux's script (makes a pseudo-terminal) not found";
  const fs::path d = tempDir("cli_progress_tty");
  const CliRun r = shell("script -qec \"" + std::string(OKR_CLI) + " plan --scene walls --time " +
                         okr_test::budgetArg(2.5) + " --out " + d.string() + "\" /dev/null");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string rewrite = "\r\033[Kplan: planning, ";
  const std::size_t first = r.output.find(rewrite);
  ASSERT_NE(first, std::string::npos) << r.output;
  EXPECT_NE(r.output.find(rewrite, first + 1), std::string::npos) << "one line a second, in place";
  EXPECT_NE(r.output.find("\r\033[Kstatus: "), std::string::npos) << "the line is cleared before the summary";
}

// bench counts its experiments and estimates the time left from the rate so far.
TEST(CliProgress, BenchCountsExperimentsAndEstimatesTheRest) {
  const fs::path d = tempDir("cli_progress_bench");
  const CliRun r = runSplit("bench --suite convergence --scenes walls --runs 2 --time " + okr_test::budgetArg(1.2) +
                                " --no-report --progress always --out " + d.string(),
                            d / "bench.err");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string err = readFile(d / "bench.err");
  // No estimate before the first experiment ends, then one from its rate.
  EXPECT_TRUE(std::regex_search(err, std::regex("bench convergence: running the experiments, 0/2 experiments done, "
                                                "[0-9]+ s elapsed; walls seed 1 running\n")))
      << err;
  EXPECT_TRUE(std::regex_search(err, std::regex("bench convergence: running the experiments, 1/2 experiments done, "
                                                "[0-9]+ s elapsed, ~[0-9]+ s remaining; walls seed 2 running\n")))
      << err;
}

// Errors name what to fix: a position outside the scene says where the scene is.
TEST(CliErrorMessages, APositionOutsideTheSceneNamesItsBounds) {
  const fs::path d = tempDir("cli_errors_bounds");
  const CliRun r = run("plan --scene walls --start 1000,0,1 --out " + d.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("start position (1000, 0, 1) is outside the scene bounds ("), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(") m"), std::string::npos) << r.output;
}

}  // namespace
