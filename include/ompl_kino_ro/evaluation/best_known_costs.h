#pragma once
// The best known cost of each benchmark problem, so that every reported cost can also be given as
// a ratio to it. A problem is (scene type, variant, seed): the scene generated with that seed, the
// variant being its parameter overrides as text ("" for the defaults, e.g. "gap_width=0.66").
// Every result offered is kept with its source (planner and configuration, budget, commit), so
// results of other planners (a kinodynamic A*, longer runs) can be added later by any program:
// the best known cost is the smallest validated cost over all results of the problem.
//
// File (JSON, docs/benchmark.md § Best known costs):
//   {"format": "ompl_kino_ro best-known costs", "version": 1, "rho": 50,
//    "problems": [{"scene": "forest", "variant": "", "seed": 1,
//                  "results": [{"cost_over_rho": 14.9, "source": "KinoRRTstar ...", "time_s": 30}]}]}
// Costs are J/ρ of J = ∫(ρ + ½|j|²)dt for the file's ρ; only independently validated trajectories
// belong in it (the writer's duty).

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ompl_kino_ro::evaluation {

struct BestKnownResult {
  double cost_over_rho = 0.0;  ///< J/ρ of a validated trajectory
  std::string source;          ///< who found it: planner, configuration, commit
  double time_s = 0.0;         ///< the budget that found it (s)
};

struct BestKnownProblem {
  std::string scene;    ///< scene type (forest, corridor, walls, cave, ...)
  std::string variant;  ///< scene parameter overrides as "k=v,k=v" ("" = defaults)
  unsigned long seed = 0;
  std::vector<BestKnownResult> results;
  /// The smallest cost of the results (+inf if none).
  double best() const;
};

class BestKnownCosts {
 public:
  explicit BestKnownCosts(double rho = 50.0);

  /// Reads a file; std::runtime_error naming the file and the problem (missing, malformed, a
  /// non-positive or non-finite cost).
  static BestKnownCosts load(const std::string& path);
  /// `load` if the file exists, else an empty table with this ρ.
  static BestKnownCosts loadOrEmpty(const std::string& path, double rho);
  /// Writes the file (problems sorted by scene, variant, seed); std::runtime_error if it cannot.
  void save(const std::string& path) const;

  double rho() const { return rho_; }
  const std::vector<BestKnownProblem>& problems() const { return problems_; }

  /// Adds a result; returns true if it is the problem's new best. std::invalid_argument for a
  /// non-positive or non-finite cost, or a ρ other than the file's.
  bool add(const std::string& scene, const std::string& variant, unsigned long seed, const BestKnownResult& result,
           double rho);
  /// The best known J/ρ of a problem, if any result exists.
  std::optional<double> best(const std::string& scene, const std::string& variant, unsigned long seed) const;

 private:
  BestKnownProblem* find(const std::string& scene, const std::string& variant, unsigned long seed);
  double rho_;
  std::vector<BestKnownProblem> problems_;
};

/// The variant text of scene overrides: "k=v" pairs in key order, joined by ','.
std::string variantText(const std::vector<std::pair<std::string, double>>& overrides);

}  // namespace ompl_kino_ro::evaluation
