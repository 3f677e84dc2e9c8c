// The planners by their command-line names (planner_factory.h).
#include "planner_factory.h"

#include <ompl/control/planners/est/EST.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/pdst/PDST.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>

#include "command.h"
#include "ompl_kino_ro/planners/geometric_pipeline.h"
#include "ompl_kino_ro/planners/kino_fmt_star.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"
#include "ompl_kino_ro/planners/kinodynamic_astar.h"

namespace ompl_kino_ro::cli {

namespace {
constexpr const char* kGeometricPrefix = "geometric-";

/// "informed-rrtstar" -> "informed_rrtstar" (GeometricPipeline's option values).
std::string pipelineName(const std::string& cli_name) {
  std::string s = cli_name.substr(std::string(kGeometricPrefix).size());
  for (char& c : s)
    if (c == '-') c = '_';
  return s;
}
}  // namespace

const std::vector<std::string>& plannerNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n{"krrtstar", "kfmtstar", "kastar", "rrt", "sst", "kpiece", "est", "pdst"};
    for (std::string g : planners::GeometricPipeline::geometricPlannerNames()) {
      for (char& c : g)
        if (c == '_') c = '-';
      n.push_back(kGeometricPrefix + g);
    }
    return n;
  }();
  return names;
}

std::string plannerNameList() {
  std::string s;
  for (const std::string& n : plannerNames()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

::ompl::base::PlannerPtr makePlanner(const PlannerChoice& c, const ::ompl::control::SpaceInformationPtr& si) {
  const std::string suffix = c.regional_optimization ? "_RO" : "_noRO";
  if (c.name == "krrtstar") {
    auto p = std::make_shared<planners::KinoRRTstar>(si);
    p->setName("kRRTstar" + suffix);
    p->setRegionalOptimization(c.regional_optimization);
    if (c.seed > 0) p->setSeed(c.seed);
    return p;
  }
  if (c.name == "kfmtstar") {
    auto p = std::make_shared<planners::KinoFMTstar>(si);
    p->setName("kFMTstar" + suffix);
    p->setRegionalOptimization(c.regional_optimization);
    if (c.seed > 0) p->setSeed(c.seed);
    return p;
  }
  if (c.name == "kastar") return std::make_shared<planners::KinodynamicAstar>(si);
  if (c.name == "rrt") return std::make_shared<::ompl::control::RRT>(si);
  if (c.name == "sst") return std::make_shared<::ompl::control::SST>(si);
  if (c.name == "kpiece") return std::make_shared<::ompl::control::KPIECE1>(si);
  if (c.name == "est") return std::make_shared<::ompl::control::EST>(si);
  if (c.name == "pdst") return std::make_shared<::ompl::control::PDST>(si);
  if (c.name.rfind(kGeometricPrefix, 0) == 0) {
    const std::string g = pipelineName(c.name);
    for (const std::string& known : planners::GeometricPipeline::geometricPlannerNames())
      if (g == known) return std::make_shared<planners::GeometricPipeline>(si, g);
  }
  throw UsageError("--planner: unknown planner '" + c.name + "' (valid: " + plannerNameList() + ")");
}

}  // namespace ompl_kino_ro::cli
