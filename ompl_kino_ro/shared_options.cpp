// Options several subcommands declare (--scene, --margin, --rho): their help text and parsing
// live here once, with their defaults and ranges taken from the library's constants.
#include <cstdio>

#include "command.h"
#include "ompl_kino_ro/adapters/kino_setup.h"
#include "ompl_kino_ro/dynamics/trajectory_cost.h"
#include "ompl_kino_ro/optimization/clearance_options.h"

namespace ompl_kino_ro::cli {

std::string numberText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

Option sceneOption(const std::string& extra) {
  return {"scene", "NAME|FILE",
          "a built-in scene (forest, cave, corridor, walls; generated with --seed) or a scene file: .json, .bt / .ot "
          "(OctoMap), .pcd" +
              extra};
}

Option marginOption(const std::string& what) {
  return {"margin", "M",
          what + ", in [0, " + numberText(adapters::SetupOptions::kMaxSafetyMarginM) + "] m, or auto (default 0)"};
}

Option rhoOption(const std::string& what) {
  return {"rho", "R", what + ", > 0 (default " + numberText(dynamics::kDefaultRho) + ")"};
}

Margin marginArg(const Args& a, const std::string& fallback) {
  Margin margin;
  if (a.get("margin", fallback) == "auto") {
    margin.soft_target_m = optimization::ClearanceOptions::kAutoMarginCapM;
    return margin;
  }
  const double m = a.has("margin") ? a.getDouble("margin", 0.0) : std::stod(fallback);
  if (!(m >= 0.0 && m <= adapters::SetupOptions::kMaxSafetyMarginM))
    throw UsageError("--margin must be 'auto' or in [0, " + numberText(adapters::SetupOptions::kMaxSafetyMarginM) +
                     "] m");
  margin.hard_m = m;
  return margin;
}

}  // namespace ompl_kino_ro::cli
