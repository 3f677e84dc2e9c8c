// GeometricPipeline's parameter table: the one place of every parameter's OMPL name, range and doc.
#include "ompl_kino_ro/planners/geometric_pipeline.h"

#include <algorithm>
#include <stdexcept>

namespace ompl_kino_ro::planners {
namespace {

using Options = GeometricPipelineOptions;
using Table = ParameterTable<Options>;

template <class T>
Table::Parameter row(std::string name, std::function<T&(Options&)> field, std::string range, std::string doc) {
  return {std::move(name), Table::Field(std::move(field)), std::move(range), std::move(doc), false};
}

Table makeTable() {
  return Table(
      "GeometricPipeline",
      {
          row<double>(
              "geometric_time", [](Options& o) -> double& { return o.geometric_time_s; }, "0.01:0.05:60.",
              "seconds the geometric planner runs (or less, when the termination condition comes first); the "
              "spline, refiner and check follow"),
          row<double>(
              "path_clearance", [](Options& o) -> double& { return o.path_clearance_m; }, "0.:0.01:1.",
              "clearance (m) the geometric path keeps from every obstacle for the robot sphere: slack for the "
              "spline, which leaves the straight segments between waypoints"),
          row<double>(
              "cruise_speed_fraction", [](Options& o) -> double& { return o.cruise_speed_fraction; }, "0.05:0.05:1.",
              "waypoint speed on straight stretches as a share of v_max (slower at turns and before short "
              "segments)"),
          row<int>(
              "max_subdivisions", [](Options& o) -> int& { return o.max_subdivisions; }, "0:1:12",
              "midpoint halvings of one geometric segment when its spline piece collides or breaks a limit"),
          row<bool>(
              "simplify", [](Options& o) -> bool& { return o.simplify; }, "0,1",
              "shortcut the geometric path and drop redundant vertices before the spline"),
          row<bool>(
              "refine", [](Options& o) -> bool& { return o.refine; }, "0,1",
              "run our Proposed refiner on the spline (the result is checked either way)"),
      });
}

}  // namespace

const ParameterTable<GeometricPipelineOptions>& geometricPipelineParameters() {
  static const Table table = makeTable();
  return table;
}

void GeometricPipelineOptions::validate() const {
  geometricPipelineParameters().validate(*this);
  const auto names = GeometricPipeline::geometricPlannerNames();
  if (std::find(names.begin(), names.end(), geometric_planner) == names.end())
    throw std::invalid_argument("GeometricPipeline: unknown geometric planner \"" + geometric_planner +
                                "\"; valid: rrtstar, informed_rrtstar, bitstar");
}

}  // namespace ompl_kino_ro::planners
