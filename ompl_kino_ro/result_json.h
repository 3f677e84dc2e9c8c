#pragma once
// Writing `plan` / `refine` results: DIR/result.json (docs/result-format.md). Reading
// the trajectory back is fly_trajectory_io.h's trajectoryFromJson().

#include <nlohmann/json.hpp>
#include <string>

#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"
#include "ompl_kino_ro/evaluation/trajectory_metrics.h"

namespace ompl_kino_ro::cli {

/// {"segments": [{"duration": T, "coefficients": [[c0..c5] x, y, z]}]}, ascending powers.
nlohmann::json trajectoryToJson(const core::PiecewiseTrajectory& t);

/// The stable metric keys of a trajectory (docs/result-format.md): cost, cost_over_rho, duration_s,
/// length_m, jerk_integral, max_speed, max_acc, max_jerk, min_clearance_m.
nlohmann::json metricsToJson(const evaluation::TrajectoryMetrics& m);

nlohmann::json limitsToJson(const dynamics::DynamicLimits& l);
nlohmann::json vec3(const Eigen::Vector3d& v);

/// Creates DIR if needed and writes DIR/result.json (pretty, numbers round-trip). Throws
/// std::runtime_error if it cannot.
void writeResult(const std::string& dir, const nlohmann::json& result);

/// Prints the metrics block of a result as "key: value" lines (the README's summary).
void printMetrics(const nlohmann::json& result);

}  // namespace ompl_kino_ro::cli
