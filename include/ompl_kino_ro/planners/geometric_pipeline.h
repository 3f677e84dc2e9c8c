#pragma once
// The strongest pipeline a user would assemble from OMPL's geometric planners, as one
// ompl::base::Planner on our control SpaceInformation (so it runs in the same Benchmark as kRRT*):
//  1. a geometric planner (RRT*, Informed RRT* or BIT*) on the 3-D position problem: the same world,
//     the robot sphere kept `path_clearance` clear, path length minimized, for `geometric_time` s;
//  2. the path simplified (shortcuts, fewer vertices) and turned into a feasible piecewise quintic
//     through its waypoints (planners/waypoint_spline.h: optimal-time steer between waypoint states,
//     time enlargement within the limits, midpoint subdivision where a piece collides);
//  3. optionally our Proposed refiner on it (optimization/proposed_refiner.h);
//  4. the independent check against the problem (evaluation/trajectory_validator.h) with the problem's
//     start and goal states: only a trajectory that passes is published as exact.
// Planner-data properties (Benchmark run columns): "geometric time REAL", "geometric path length
// REAL", "waypoints INTEGER", "spline subdivisions INTEGER", "refine success BOOLEAN", "independent
// check BOOLEAN", "stage TEXT" (where a failed run stopped).

#include <ompl/base/Planner.h>
#include <ompl/control/SpaceInformation.h>
#include <string>
#include <vector>

#include "ompl_kino_ro/planners/parameter_table.h"

namespace ompl_kino_ro::planners {

struct GeometricPipelineOptions {
  std::string geometric_planner = "rrtstar";  ///< "rrtstar", "informed_rrtstar" or "bitstar"
  double geometric_time_s = 0.5;              ///< the geometric planner's share of the budget (s; the rest is unused)
  double path_clearance_m = 0.02;             ///< clearance the geometric path keeps (m), slack for the spline
  double cruise_speed_fraction = 0.7;         ///< waypoint speed on straight stretches, share of v_max
  int max_subdivisions = 6;                   ///< midpoint halvings of one geometric segment at most
  bool simplify = true;                       ///< shortcut and reduce the geometric path before the spline
  bool refine = true;                         ///< our Proposed refiner on the spline
  /// Throws std::invalid_argument naming the first option outside its range (the parameter table).
  void validate() const;
};

/// The parameter table of GeometricPipeline (docs/planner.md).
const ParameterTable<GeometricPipelineOptions>& geometricPipelineParameters();

class GeometricPipeline : public ::ompl::base::Planner {
 public:
  /// `geometric_planner` as in the options; the planner is named "pipeline_RRTstar",
  /// "pipeline_InformedRRTstar" or "pipeline_BITstar" (OMPL's class names).
  explicit GeometricPipeline(const ::ompl::control::SpaceInformationPtr& si,
                             const std::string& geometric_planner = "rrtstar");

  ::ompl::base::PlannerStatus solve(const ::ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void getPlannerData(::ompl::base::PlannerData& data) const override;

  void setOptions(const GeometricPipelineOptions& options);
  const GeometricPipelineOptions& options() const { return options_; }
  /// Sets a declared parameter from text (range-checked; std::invalid_argument otherwise).
  void setParameter(const std::string& name, const std::string& value);

  /// The names geometric_planner accepts.
  static std::vector<std::string> geometricPlannerNames();

 private:
  void declareParameters();

  GeometricPipelineOptions options_;
  // Results of the last solve() (planner-data properties).
  double geometric_time_s_ = 0.0, geometric_length_m_ = 0.0;
  int waypoints_ = 0, subdivisions_ = 0;
  bool refined_ = false, checked_ = false;
  std::string stage_;
};

}  // namespace ompl_kino_ro::planners
