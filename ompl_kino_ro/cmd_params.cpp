// `ompl_kino_ro params --planner krrtstar [--markdown]`: a planner's parameters from its parameter
// table (name, default, range, meaning). --markdown prints the table of docs/planner.md, which a
// test compares with the file.
#include <cstdio>
#include <iostream>

#include "command.h"
#include "ompl_kino_ro/planners/kino_rrt_star_options.h"

namespace ompl_kino_ro::cli {
namespace {

int runParams(const Args& a) {
  a.rejectUnknown({"planner", "markdown"});
  const std::string planner = a.get("planner", "krrtstar");
  if (planner != "krrtstar") throw UsageError("unknown planner \"" + planner + "\" (valid: krrtstar)");
  const auto& table = planners::kinoRRTstarParameters();
  const planners::KinoRRTstarOptions defaults;
  if (a.has("markdown")) {
    std::cout << table.markdown(defaults);
    return 0;
  }
  for (const auto& p : table.parameters())
    std::printf("%-26s default %-8s range %-20s %s\n", p.name.c_str(), table.value(defaults, p.name).c_str(),
                p.range.empty() ? "any" : p.range.c_str(), p.doc.c_str());
  return 0;
}

const Registrar kRegistrar{
    {"params",
     "a planner's parameters: name, default, range, meaning (--markdown: docs/planner.md's table)",
     {"markdown"},
     runParams}};

}  // namespace
}  // namespace ompl_kino_ro::cli
