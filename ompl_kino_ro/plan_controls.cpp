// `plan`'s budget and planner parameters (plan_controls.h).
#include "plan_controls.h"

#include <stdexcept>

namespace ompl_kino_ro::cli {

namespace ob = ::ompl::base;

namespace {
constexpr double kMaxTimeS = 3600.0;
constexpr long kMaxIterations = 1'000'000'000L;
}  // namespace

PlanBudget planBudgetArgs(const Args& a) {
  PlanBudget b;
  if (a.has("time") && a.has("iterations"))
    throw UsageError("--time and --iterations are exclusive (a time budget or an iteration budget)");
  if (a.has("iterations")) {
    const long n = a.getInt("iterations", 0);
    if (n < 1 || n > kMaxIterations) throw UsageError("--iterations must be in [1, 1000000000]");
    b.iterations = static_cast<unsigned long>(n);
    return b;
  }
  b.time_s = a.getDouble("time", b.time_s);
  if (!(b.time_s > 0 && b.time_s <= kMaxTimeS)) throw UsageError("--time must be in (0, 3600] seconds");
  return b;
}

ob::PlannerTerminationCondition terminationCondition(const PlanBudget& budget) {
  if (budget.iterations > 0) return ob::plannerNonTerminatingCondition();
  return ob::timedPlannerTerminationCondition(budget.time_s);
}

std::vector<std::pair<std::string, std::string>> paramArgs(const Args& a) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const std::string& p : a.all("param")) {
    const std::size_t eq = p.find('=');
    if (eq == std::string::npos || eq == 0)
      throw UsageError("--param expects NAME=VALUE, got '" + p +
                       "'; valid parameters: " + planners::kinoRRTstarParameters().summary());
    out.emplace_back(p.substr(0, eq), p.substr(eq + 1));
  }
  return out;
}

void configurePlanner(planners::KinoRRTstar& planner, const PlanBudget& budget,
                      const std::vector<std::pair<std::string, std::string>>& params) {
  if (budget.iterations > 0) {
    planner.setMaxIterations(budget.iterations);
    planner.setDeterministic(true);
  }
  for (const auto& [name, value] : params) {
    try {
      planner.setParameter(name, value);
    } catch (const std::invalid_argument& e) {
      // Every message lists the valid names with their ranges (an unknown name's already does).
      const std::string what = e.what();
      const bool listed = what.find("; valid: ") != std::string::npos;
      throw UsageError("--param: " + what +
                       (listed ? "" : "; valid parameters: " + planners::kinoRRTstarParameters().summary()));
    }
  }
}

}  // namespace ompl_kino_ro::cli
