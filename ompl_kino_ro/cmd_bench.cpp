// `ompl_kino_ro bench`: the paper's studies as ompl::tools::Benchmark experiments (docs/benchmark.md).
//
//   ompl_kino_ro bench --suite frontend|backend|convergence [--runs N] [--shard i/n] --out DIR
//                      [--time S] [--scenes a,b] [--first-seed K] [--progress-period S]
//                      [--no-report] [--resume] [--python PATH] [--report-script FILE] [--statistics FILE]
//                      [--rows all|paper|extra] [--kastar-time S] [--kastar-set name=value[,name=value...]]
//
// Every trial seed k in [K, K + N) whose (k - K) % n == i - 1 is one experiment ("<suite>-<scene>-seed-<k>",
// one run per planner) on the scene generated with seed k, written to DIR/<experiment>.log (the
// frontend suite's kinodynamic A* runs in a second Benchmark of the same name with its own budget,
// --kastar-time, default 30 s, 0 = skip it, and its parameters from --kastar-set:
// DIR/<experiment>-kastar.log; --rows picks the other rows: with --rows extra the log is
// DIR/<experiment>-extra.log, so runs of the two row sets with different --runs share a folder). Then the
// report step (scripts/bench_report.py) builds DIR/benchmark.db with ompl_benchmark_statistics from
// every DIR/*.log and writes DIR/report.md and its figures. Logs and .skipped files are written to a
// temporary name and renamed, so one that exists is complete: --resume keeps them and runs only the rest.
#include <ompl/util/Console.h>
#include <ompl/util/String.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "command.h"
#include "ompl_kino_ro/adapters/kino_benchmark.h"
#include "ompl_kino_ro/adapters/planner_study.h"
#include "ompl_kino_ro/adapters/refiner_planner.h"
#include "ompl_kino_ro/adapters/trajectory_path.h"
#include "ompl_kino_ro/optimization/trajectory_refiner.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"
#include "ompl_kino_ro/planners/kinodynamic_astar.h"
#include "planner_factory.h"
#include "progress.h"
#include "script_locator.h"

namespace ompl_kino_ro::cli {
namespace {

namespace fs = std::filesystem;
namespace ot = ::ompl::tools;

struct BenchOptions {
  std::string suite;
  long runs = 10;
  long shard_index = 1, shard_count = 1;  // 1-based index
  long first_seed = 1;
  double time_s = 1.0;
  double progress_period_s = 0.05;
  std::string rows = "all";     ///< frontend: all, paper (Rows 1-4) or extra (OMPL's planners, geometric)
  double kastar_time_s = 30.0;  ///< frontend: kinodynamic A*'s budget (it runs until it finishes); 0 = not run
  std::vector<std::pair<std::string, std::string>> kastar_parameters;  ///< frontend: --kastar-set
  std::vector<std::string> scenes;
  fs::path out;
};

long strictPositive(const std::string& what, const std::string& s) {
  std::size_t pos = 0;
  long v = 0;
  try {
    v = std::stol(s, &pos);
  } catch (const std::exception&) {
    pos = 0;
  }
  if (s.empty() || pos != s.size() || v < 1) throw UsageError(what + " expects a positive integer, got '" + s + "'");
  return v;
}

/// "i/n" with 1 <= i <= n.
void parseShard(const std::string& s, BenchOptions& o) {
  const std::size_t slash = s.find('/');
  if (slash == std::string::npos) throw UsageError("--shard expects i/n (1 <= i <= n), got '" + s + "'");
  try {
    o.shard_index = strictPositive("--shard", s.substr(0, slash));
    o.shard_count = strictPositive("--shard", s.substr(slash + 1));
  } catch (const UsageError&) {
    throw UsageError("--shard expects i/n with integers 1 <= i <= n, got '" + s + "'");
  }
  if (o.shard_index > o.shard_count) throw UsageError("--shard expects i/n with 1 <= i <= n, got '" + s + "' (i > n)");
}

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

/// The problems this shard runs (the planner-study harness's grid).
adapters::StudyGrid studyGrid(const BenchOptions& o) {
  adapters::StudyGrid grid;
  grid.scenes = o.scenes;
  grid.first_seed = static_cast<unsigned long>(o.first_seed);
  grid.runs = o.runs;
  grid.shard_index = o.shard_index;
  grid.shard_count = o.shard_count;
  return grid;
}

void addCommonParameters(adapters::KinoBenchmark& b, const BenchOptions& o, const adapters::StudyProblem& problem,
                         const adapters::KinoSetup& ss) {
  b.addExperimentParameter("suite", "TEXT", o.suite);
  b.addExperimentParameter("scene", "TEXT", problem.scene_name);
  b.addExperimentParameter("scene_seed", "INTEGER", std::to_string(problem.seed));
  b.addExperimentParameter("rho", "REAL", ::ompl::toString(ss.rho()));
}

/// A row of the CLI's planner factory (planner_factory.h) as a study configuration.
adapters::PlannerConfig plannerConfig(const std::string& name, bool ro = true) {
  return {name, [name, ro](const ::ompl::control::SpaceInformationPtr& si, unsigned long seed) {
            return makePlanner({name, ro, seed}, si);
          }};
}

/// Writes `file` through `write` into file.tmp, then renames it: a killed run never leaves a partial file.
bool writeAtomically(const fs::path& file, const std::function<bool(std::ostream&)>& write) {
  const fs::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out || !write(out) || !out.flush()) return false;
  }
  std::error_code ec;
  fs::rename(tmp, file, ec);
  return !ec;
}

bool save(const adapters::KinoBenchmark& b, const fs::path& file) {
  return writeAtomically(file, [&b](std::ostream& out) { return b.saveResultsToStream(out); });
}

void writeSkipped(const fs::path& file, const std::string& why) {
  if (!writeAtomically(file, [&why](std::ostream& out) { return static_cast<bool>(out << why << "\n"); }))
    throw std::runtime_error("cannot write " + file.string());
}

/// The planner rows of the frontend or convergence suite, in the log's order (the first is the
/// setup's planner).
std::vector<adapters::PlannerConfig> plannerRows(const BenchOptions& o) {
  std::vector<adapters::PlannerConfig> rows;
  if (o.suite != "frontend" || o.rows != "extra") {
    rows = {plannerConfig("krrtstar", true), plannerConfig("krrtstar", false)};
    if (o.suite != "frontend") return rows;
    // kFMT* with and without RO (the paper's Rows 3-4), same seed as kRRT*.
    rows.push_back(plannerConfig("kfmtstar", true));
    rows.push_back(plannerConfig("kfmtstar", false));
    if (o.rows == "paper") return rows;
  }
  // OMPL's own control planners (with our propagator and jerk-ball control sampler), then the
  // geometric pipelines (RRT*, Informed RRT*, BIT* on positions -> spline -> refiner -> check):
  // 80 % of the budget for the geometric planner, the rest for the spline, refiner and check.
  const double geometric_time_s = 0.8 * o.time_s;
  for (const std::string& name : plannerNames()) {
    if (name == "krrtstar" || name == "kfmtstar" || name == "kastar") continue;
    rows.push_back({name, [name, geometric_time_s](const ::ompl::control::SpaceInformationPtr& si, unsigned long) {
                      auto planner = makePlanner({name}, si);
                      if (planner->params().hasParam("geometric_time"))
                        planner->params().setParam("geometric_time", ::ompl::toString(geometric_time_s));
                      return planner;
                    }});
  }
  return rows;
}

/// Runs `planners` on the problem as one ompl::tools::Benchmark experiment, every run scored by the
/// harness (KinoBenchmark::useScoringEvent), and writes its log.
void runBenchmarkLog(const BenchOptions& o, const adapters::StudyProblem& problem, adapters::KinoSetup& ss,
                     const std::vector<::ompl::base::PlannerPtr>& planners, double time_s, double period_s,
                     const fs::path& log, const std::function<void(adapters::KinoBenchmark&)>& add_parameters = {}) {
  adapters::KinoBenchmark b(ss, o.suite + "-" + problem.scene_name + "-seed-" + std::to_string(problem.seed));
  for (const auto& p : planners) b.addPlanner(p);
  addCommonParameters(b, o, problem, ss);
  if (add_parameters) add_parameters(b);
  b.useScoringEvent();
  ss.setPlanner(planners.front());
  b.benchmark(ot::Benchmark::Request(time_s, 4096.0, 1, period_s, false, false, false));
  if (!save(b, log)) throw std::runtime_error("cannot write " + log.string());
}

/// One experiment of the frontend or convergence suite. Returns false if the problem is invalid.
bool runPlannerExperiment(const BenchOptions& o, const adapters::StudyProblem& problem, const fs::path& log) {
  auto ss = problem.makeSetup();
  if (const std::string err = ss->problemError(); !err.empty()) {
    std::cerr << "ompl_kino_ro bench: skipping " << problem.scene_name << " seed " << problem.seed << ": " << err
              << "\n";
    writeSkipped(fs::path(log).replace_extension(".skipped"), "invalid problem: " + err);
    return false;
  }
  const auto& si = ss->getSpaceInformation();
  std::vector<::ompl::base::PlannerPtr> planners;
  for (const adapters::PlannerConfig& row : plannerRows(o)) planners.push_back(row.make(si, problem.seed));
  const double period = o.suite == "convergence" ? o.progress_period_s : 0.05;
  runBenchmarkLog(o, problem, *ss, planners, o.time_s, period, log);
  if (o.suite == "frontend" && o.kastar_time_s > 0.0) {
    // Same experiment name, own budget: the logs merge in the database.
    auto astar = std::static_pointer_cast<planners::KinodynamicAstar>(makePlanner({"kastar"}, si));
    for (const auto& [name, value] : o.kastar_parameters) astar->setParameter(name, value);  // checked in runBench
    const fs::path ka_log = fs::path(log).replace_extension("").string() + "-kastar.log";
    runBenchmarkLog(o, problem, *ss, {astar}, o.kastar_time_s, 0.05, ka_log);
  }
  return true;
}

/// One experiment of the backend suite: the front-end once (a harness trial), then the refiners on
/// its trajectory.
bool runBackendExperiment(const BenchOptions& o, const adapters::StudyProblem& problem, const fs::path& log) {
  const fs::path skipped = fs::path(log).replace_extension(".skipped");
  // The refiners need room around the front end: its shortcuts keep the refiners' clearance.
  const adapters::PlannerConfig front_config{
      "krrtstar", [](const ::ompl::control::SpaceInformationPtr& si, unsigned long seed) {
        auto planner = makePlanner({"krrtstar", true, seed}, si);
        planner->params().setParam("shortcut_clearance", ::ompl::toString(planners::kRefinerShortcutClearanceM));
        return planner;
      }};
  const adapters::TrialRun front =
      adapters::runTrial(problem, front_config, {o.time_s}, adapters::GoalCheck::exact_ends);
  if (!front.record.problem_error.empty()) {
    writeSkipped(skipped, "invalid problem: " + front.record.problem_error);
    return false;
  }
  adapters::KinoSetup& ss = *front.setup;
  const auto& front_stats = std::static_pointer_cast<planners::KinoRRTstar>(front.planner)->statistics();
  const auto path = ss.trajectoryPath();
  // The planner's own final check and the harness's independent one.
  if (!front.record.exact || !path || !front_stats.validated || !front.record.validated) {
    writeSkipped(skipped, "front-end kRRTstar_RO found no validated exact solution in " + ::ompl::toString(o.time_s) +
                              " s (" + front.record.status.asString() + ")");
    return false;
  }
  const core::PiecewiseTrajectory input = path->trajectory();
  const double front_first_solution_s = front_stats.first_solution_time_s;
  ss.clear();

  const auto world = ss.world();
  const auto limits = ss.limits();
  const double rho = ss.rho();
  const auto& si = ss.getSpaceInformation();
  // Base1_ref is Base 1 as the paper's table counts it, w = 90 … 100 (docs/reference.md §8.4): its last weight returns
  // the front-end unchanged, which the paper's Base 1 success rates count as a success.
  std::vector<::ompl::base::PlannerPtr> refiners;
  for (const std::string& refiner : optimization::refinerNames()) {
    auto r = std::make_shared<adapters::RefinerPlanner>(si, optimization::makeRefiner(refiner, world, limits, rho),
                                                        world, limits, rho);
    r->setInput(input);
    refiners.push_back(r);
  }
  // The refiners do not poll the termination condition; they take milliseconds.
  runBenchmarkLog(o, problem, ss, refiners, std::max(1.0, o.time_s), 0.05, log, [&](adapters::KinoBenchmark& b) {
    b.addExperimentParameter("front_end_time", "REAL", ::ompl::toString(front.record.solve_wall_s));
    b.addExperimentParameter("front_end_first_solution_time", "REAL", ::ompl::toString(front_first_solution_s));
    b.addExperimentParameter("front_end_length", "REAL", ::ompl::toString(input.length()));
    b.addExperimentParameter("front_end_jerk_integral", "REAL", ::ompl::toString(input.jerkIntegral()));
    b.addExperimentParameter("front_end_cost_over_rho", "REAL", ::ompl::toString(front.record.cost_over_rho));
    b.addExperimentParameter("front_end_segments", "INTEGER", std::to_string(input.size()));
  });
  return true;
}

/// Runs the report step. Returns the exit status of the bench command.
int runReport(const Args& a, const BenchOptions& o) {
  const std::string python = a.get("python", "/usr/bin/python3");
  const std::string stats = a.get("statistics", "/usr/bin/ompl_benchmark_statistics");
  if (access(python.c_str(), X_OK) != 0) {
    std::cerr << "ompl_kino_ro bench: " << python << " not found: no database or report made; the .log files are in "
              << o.out.string() << " (run scripts/bench_report.py " << o.out.string() << " later)\n";
    return 0;
  }
  if (access(stats.c_str(), R_OK) != 0) {
    std::cerr << "ompl_kino_ro bench: " << stats
              << " not found (Debian package ompl-demos / libompl-dev): no database or report made; the .log "
                 "files are in "
              << o.out.string() << "\n";
    return 0;
  }
  const fs::path script = findScript("bench_report.py", a.get("report-script", ""));
  if (script.empty()) {
    std::cerr << "ompl_kino_ro bench: scripts/bench_report.py not found (give --report-script FILE): no report made; "
                 "the .log files are in "
              << o.out.string() << "\n";
    return 0;
  }
  const int code = runShell(shellQuote(python) + " " + shellQuote(script.string()) + " " + shellQuote(o.out.string()) +
                            " --statistics " + shellQuote(stats) + " --python " + shellQuote(python));
  if (code == 3) {  // the script's "a tool is missing" status: it has said which on stderr
    std::cerr << "ompl_kino_ro bench: report incomplete (see above); the .log files are in " << o.out.string() << "\n";
    return 0;
  }
  if (code != 0) {
    std::cerr << "ompl_kino_ro bench: the report step failed (" << script.string() << " exit " << code
              << "); the .log files are in " << o.out.string() << "\n";
    return 1;
  }
  return 0;
}

int runBench(const Args& a) {
  BenchOptions o;
  o.suite = a.require("suite");
  if (o.suite != "frontend" && o.suite != "backend" && o.suite != "convergence")
    throw UsageError("unknown --suite '" + o.suite + "' (frontend, backend or convergence)");
  if (a.has("runs")) o.runs = strictPositive("--runs", a.get("runs", ""));
  if (a.has("shard")) parseShard(a.get("shard", ""), o);
  if (a.has("first-seed")) {
    o.first_seed = a.getInt("first-seed", 1);
    if (o.first_seed < 0) throw UsageError("--first-seed must be >= 0");
  }
  o.time_s = a.getDouble("time", o.suite == "convergence" ? 10.0 : 1.0);
  if (!(o.time_s > 0.0) || o.time_s > 3600.0) throw UsageError("--time must be in (0, 3600] seconds");
  o.progress_period_s = a.getDouble("progress-period", 0.05);
  if (!(o.progress_period_s >= 0.001) || o.progress_period_s > o.time_s)
    throw UsageError("--progress-period must be in [0.001, --time] seconds");
  o.rows = a.get("rows", o.rows);
  if (o.rows != "all" && o.rows != "paper" && o.rows != "extra")
    throw UsageError("unknown --rows '" + o.rows + "' (all, paper or extra)");
  if (o.rows != "all" && o.suite != "frontend") throw UsageError("--rows applies to the frontend suite only");
  o.kastar_time_s = a.getDouble("kastar-time", o.kastar_time_s);
  if (!(o.kastar_time_s >= 0.0) || o.kastar_time_s > 3600.0)
    throw UsageError("--kastar-time must be in [0, 3600] seconds");
  o.kastar_parameters = assignmentsArg(a, "kastar-set");
  planners::KinodynamicAstarOptions checked;  // reject a bad --kastar-set before any experiment runs
  applyAssignments(o.kastar_parameters, "kastar-set", [&](const std::string& n, const std::string& v) {
    planners::kinodynamicAstarParameters().setFromString(checked, n, v);
  });
  o.scenes = splitList(a.get("scenes", o.suite == "convergence" ? "walls" : "forest,cave,corridor"));
  if (o.scenes.empty()) throw UsageError("--scenes is empty");
  for (const auto& s : o.scenes)
    if (s != "forest" && s != "cave" && s != "corridor" && s != "walls")
      throw UsageError("unknown scene '" + s + "' in --scenes (forest, cave, corridor, walls)");
  o.out = a.require("out");
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (!fs::is_directory(o.out)) throw UsageError("cannot create the output folder " + o.out.string());

  ::ompl::msg::setLogLevel(::ompl::msg::LOG_WARN);  // no per-experiment "Info:" chatter
  const std::vector<unsigned long> seeds = studyGrid(o).seeds();
  std::printf("bench %s: scenes %zu, seeds", o.suite.c_str(), o.scenes.size());
  for (const unsigned long k : seeds) std::printf(" %lu", k);
  std::printf(" (shard %ld/%ld), %.3g s per run -> %s\n", o.shard_index, o.shard_count, o.time_s, o.out.c_str());
  std::fflush(stdout);
  int written = 0, skipped = 0, kept = 0;
  const long experiments = static_cast<long>(o.scenes.size() * seeds.size());
  ProgressReporter progress(progressWanted(a), "bench " + o.suite);
  progress.phase("running the experiments");
  for (const auto& scene : o.scenes) {
    for (const unsigned long k : seeds) {
      progress.count(written + skipped, experiments - kept, "experiments done");
      progress.detail(scene + " seed " + std::to_string(k) + " running");
      // --rows extra writes its own file name, so its logs and the paper rows' can share a folder.
      const std::string tag = o.rows == "extra" ? "-extra" : "";
      const fs::path log = o.out / (o.suite + "-" + scene + "-seed-" + std::to_string(k) + tag + ".log");
      if (a.has("resume") && (fs::exists(log) || fs::exists(fs::path(log).replace_extension(".skipped")))) {
        ++kept;
        progress.clear();
        std::printf("  %s: kept (--resume)\n", log.stem().c_str());
        continue;
      }
      bool ok = false;
      try {
        const adapters::StudyProblem problem = adapters::makeStudyProblem(scene, k);
        ok = o.suite == "backend" ? runBackendExperiment(o, problem, log) : runPlannerExperiment(o, problem, log);
        progress.clear();
      } catch (const std::exception& e) {  // a log that cannot be written, a failing experiment
        progress.finish();
        std::cerr << "ompl_kino_ro bench: " << log.filename().string() << ": " << e.what() << "\n";
        return 1;
      }
      if (ok) {
        ++written;
        std::printf("  %s\n", log.filename().c_str());
      } else {
        ++skipped;
        std::printf("  %s-%s-seed-%lu: skipped\n", o.suite.c_str(), scene.c_str(), k);
      }
      std::fflush(stdout);
    }
  }
  progress.finish();
  std::printf("bench %s: %d experiment log(s) written, %d skipped, %d kept\n", o.suite.c_str(), written, skipped, kept);
  std::fflush(stdout);
  if (a.has("no-report")) return 0;
  return runReport(a, o);
}

const Registrar kRegistrar{
    {"bench",
     "run a benchmark suite (frontend, backend, convergence): OMPL logs, database, report.md",
     "--suite frontend|backend|convergence [options] --out DIR",
     {{"suite", "frontend|backend|convergence", "the study to run (required; docs/benchmark.md)"},
      {"runs", "N", "number of trial seeds, >= 1 (default 10)"},
      {"first-seed", "K", "first trial seed, >= 0: seeds K .. K+N-1 (default 1)"},
      {"shard", "i/n", "run only the seeds k with (k - K) mod n = i - 1, 1 <= i <= n (default 1/1)"},
      {"time", "S", "time budget per run, in (0, 3600] s (default 1; 10 for convergence)"},
      {"scenes", "a,b,...", "scenes (default forest,cave,corridor; walls for convergence)"},
      {"progress-period", "S", "best-cost sampling period of the convergence suite, s (default 0.05)"},
      {"rows", "all|paper|extra",
       "frontend: the planner rows: all (default), paper (kRRT* and kFMT* with and without RO, the paper's Rows 1-4) "
       "or extra (OMPL's control planners and the geometric pipelines); kA* is set by --kastar-time"},
      {"kastar-time", "S",
       "frontend: kinodynamic A*'s budget per trial, in [0, 3600] s; it runs until it finishes (default 30; 0 = "
       "not run)"},
      {"kastar-set", "name=value,...", "frontend: kinodynamic A* parameters (ompl_kino_ro params --planner kastar)"},
      {"out", "DIR", "output folder for the logs, benchmark.db and report.md (required)"},
      {"no-report", "", "write only the OMPL logs (no database, no report)"},
      {"resume", "", "keep the complete logs already in DIR and run only the missing trials"},
      progressOption(),
      {"python", "PATH", "python for the report step (default /usr/bin/python3)"},
      {"statistics", "FILE", "ompl_benchmark_statistics script (default /usr/bin/ompl_benchmark_statistics)"},
      {"report-script", "FILE", "the report script (default: scripts/bench_report.py of the sources)"}},
     runBench,
     "Exit status 0 when the suite ran (failed or skipped trials are results), 2 for a usage error, 1 if a log "
     "cannot be written or the report step fails."}};

}  // namespace
}  // namespace ompl_kino_ro::cli
