// `ompl_kino_ro params --planner krrtstar|kfmtstar|kastar|geometric [--markdown]`: a planner's parameters from its
// parameter table (name, default, range, meaning). --markdown prints the table of docs/planner.md, which a test
// compares with the file.
#include <cstdio>
#include <iostream>

#include "command.h"
#include "ompl_kino_ro/planners/geometric_pipeline.h"
#include "ompl_kino_ro/planners/kino_fmt_star_options.h"
#include "ompl_kino_ro/planners/kino_rrt_star_options.h"
#include "ompl_kino_ro/planners/kinodynamic_astar_options.h"

namespace ompl_kino_ro::cli {
namespace {

template <class Options>
int printTable(const planners::ParameterTable<Options>& table, bool markdown) {
  const Options defaults;
  if (markdown) {
    std::cout << table.markdown(defaults);
    return 0;
  }
  for (const auto& p : table.parameters())
    std::printf("%-26s default %-8s range %-20s %s\n", p.name.c_str(), table.value(defaults, p.name).c_str(),
                p.range.empty() ? "any" : p.range.c_str(), p.doc.c_str());
  return 0;
}

int runParams(const Args& a) {
  const std::string planner = a.get("planner", "krrtstar");
  if (planner == "krrtstar") return printTable(planners::kinoRRTstarParameters(), a.has("markdown"));
  if (planner == "kfmtstar") return printTable(planners::kinoFMTstarParameters(), a.has("markdown"));
  if (planner == "kastar") return printTable(planners::kinodynamicAstarParameters(), a.has("markdown"));
  if (planner == "geometric") return printTable(planners::geometricPipelineParameters(), a.has("markdown"));
  throw UsageError("unknown planner \"" + planner + "\" (valid: krrtstar, kfmtstar, kastar, geometric)");
}

const Registrar kRegistrar{
    {"params",
     "a planner's parameters: name, default, range, meaning (--markdown: docs/planner.md's table)",
     "[--planner krrtstar|kfmtstar|kastar|geometric] [--markdown]",
     {{"planner", "NAME",
       "the planner whose parameters to list: krrtstar, kfmtstar, kastar or geometric (the geometric pipeline; default "
       "krrtstar)"},
      {"markdown", "", "print the Markdown table of docs/planner.md instead of one line per parameter"}},
     runParams,
     "The parameters are the planner's OMPL parameters (setParam / declareParam names); the table is "
     "generated from the planner's parameter table, so it lists exactly what the planner accepts."}};

}  // namespace
}  // namespace ompl_kino_ro::cli
