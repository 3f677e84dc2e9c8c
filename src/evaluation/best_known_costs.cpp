#include "ompl_kino_ro/evaluation/best_known_costs.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace ompl_kino_ro::evaluation {

namespace {
constexpr const char* kFormat = "ompl_kino_ro best-known costs";
constexpr int kVersion = 1;
// Two ρ are the same if they agree to this relative tolerance (the file stores decimal text).
constexpr double kRhoTolerance = 1e-9;

bool validCost(double c) { return std::isfinite(c) && c > 0.0; }
}  // namespace

double BestKnownProblem::best() const {
  double b = std::numeric_limits<double>::infinity();
  for (const BestKnownResult& r : results) b = std::min(b, r.cost_over_rho);
  return b;
}

BestKnownCosts::BestKnownCosts(double rho) : rho_(rho) {
  if (!(std::isfinite(rho) && rho > 0)) throw std::invalid_argument("BestKnownCosts: rho must be finite and > 0");
}

BestKnownCosts BestKnownCosts::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("best-known costs: cannot read " + path);
  const auto fail = [&](const std::string& what) {
    throw std::runtime_error("best-known costs " + path + ": " + what);
  };
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    fail(std::string("not JSON: ") + e.what());
  }
  try {
    if (j.value("format", std::string()) != kFormat) fail(std::string("\"format\" is not \"") + kFormat + "\"");
    if (j.value("version", 0) != kVersion) fail("unsupported \"version\" (expected 1)");
    BestKnownCosts table(j.at("rho").get<double>());
    for (const auto& p : j.at("problems")) {
      BestKnownProblem problem;
      problem.scene = p.at("scene").get<std::string>();
      problem.variant = p.value("variant", std::string());
      problem.seed = p.at("seed").get<unsigned long>();
      for (const auto& r : p.at("results")) {
        BestKnownResult result;
        result.cost_over_rho = r.at("cost_over_rho").get<double>();
        result.source = r.value("source", std::string());
        result.time_s = r.value("time_s", 0.0);
        if (!validCost(result.cost_over_rho))
          fail(problem.scene + " seed " + std::to_string(problem.seed) + ": cost_over_rho must be finite and > 0");
        problem.results.push_back(result);
      }
      if (table.find(problem.scene, problem.variant, problem.seed))
        fail("problem " + problem.scene + " [" + problem.variant + "] seed " + std::to_string(problem.seed) +
             " listed twice");
      table.problems_.push_back(std::move(problem));
    }
    return table;
  } catch (const nlohmann::json::exception& e) {
    fail(std::string("malformed: ") + e.what());
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
  return BestKnownCosts();  // not reached
}

BestKnownCosts BestKnownCosts::loadOrEmpty(const std::string& path, double rho) {
  return std::filesystem::exists(path) ? load(path) : BestKnownCosts(rho);
}

void BestKnownCosts::save(const std::string& path) const {
  std::vector<BestKnownProblem> sorted = problems_;
  std::sort(sorted.begin(), sorted.end(), [](const BestKnownProblem& a, const BestKnownProblem& b) {
    return std::tie(a.scene, a.variant, a.seed) < std::tie(b.scene, b.variant, b.seed);
  });
  nlohmann::json problems = nlohmann::json::array();
  for (const BestKnownProblem& p : sorted) {
    nlohmann::json results = nlohmann::json::array();
    for (const BestKnownResult& r : p.results)
      results.push_back({{"cost_over_rho", r.cost_over_rho}, {"source", r.source}, {"time_s", r.time_s}});
    problems.push_back({{"scene", p.scene},
                        {"variant", p.variant},
                        {"seed", p.seed},
                        {"best_cost_over_rho", p.best()},
                        {"results", results}});
  }
  const nlohmann::json j = {{"format", kFormat}, {"version", kVersion}, {"rho", rho_}, {"problems", problems}};
  std::ofstream out(path);
  if (!(out << j.dump(1) << "\n")) throw std::runtime_error("best-known costs: cannot write " + path);
}

BestKnownProblem* BestKnownCosts::find(const std::string& scene, const std::string& variant, unsigned long seed) {
  for (BestKnownProblem& p : problems_)
    if (p.scene == scene && p.variant == variant && p.seed == seed) return &p;
  return nullptr;
}

bool BestKnownCosts::add(const std::string& scene, const std::string& variant, unsigned long seed,
                         const BestKnownResult& result, double rho) {
  if (!validCost(result.cost_over_rho))
    throw std::invalid_argument("BestKnownCosts::add: cost_over_rho must be finite and > 0");
  if (!(std::abs(rho - rho_) <= kRhoTolerance * rho_))
    throw std::invalid_argument("BestKnownCosts::add: the result's rho differs from the file's");
  BestKnownProblem* p = find(scene, variant, seed);
  if (!p) {
    problems_.push_back({scene, variant, seed, {}});
    p = &problems_.back();
  }
  const bool better = result.cost_over_rho < p->best();
  p->results.push_back(result);
  return better;
}

std::optional<double> BestKnownCosts::best(const std::string& scene, const std::string& variant,
                                           unsigned long seed) const {
  for (const BestKnownProblem& p : problems_)
    if (p.scene == scene && p.variant == variant && p.seed == seed && !p.results.empty()) return p.best();
  return std::nullopt;
}

std::string variantText(const std::vector<std::pair<std::string, double>>& overrides) {
  std::vector<std::pair<std::string, double>> sorted = overrides;
  std::sort(sorted.begin(), sorted.end());
  std::ostringstream os;
  for (std::size_t i = 0; i < sorted.size(); ++i) os << (i ? "," : "") << sorted[i].first << "=" << sorted[i].second;
  return os.str();
}

}  // namespace ompl_kino_ro::evaluation
