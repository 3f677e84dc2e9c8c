#pragma once
// Reads the trajectory of a `plan` / `refine` result.json (docs/result-format.md): {"trajectory":
// {"segments": [{"duration": T, "coefficients": [[c0..c5] x, [..] y, [..] z], "yaw": [c0..c5]}, ...]}},
// coefficients in ascending powers of local time t in [0, T]; "yaw" is optional. Units: s, m, rad.

#include <nlohmann/json.hpp>
#include <string>

#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/sim/yaw_profile.h"

namespace ompl_kino_ro::cli {

/// The trajectory in `doc`: a whole result.json, or its "trajectory" object. Each axis may list
/// 1..6 coefficients (missing high powers are 0). Throws std::invalid_argument with a message that
/// names the segment and the problem: no trajectory (with the result's status, if any), no segments,
/// a non-numeric, non-finite or non-positive duration, a malformed or non-finite coefficient, or a
/// position jump of more than `max_gap_m` between consecutive segments.
core::PiecewiseTrajectory trajectoryFromJson(const nlohmann::json& doc, double max_gap_m = 1e-4);

/// The yaw profile of the trajectory in `doc`, from each segment's optional "yaw" (1..6 coefficients,
/// rad, ascending powers of the segment's local time; the segment's duration). Empty when no segment
/// has one. Throws std::invalid_argument (naming the segment) when only some segments have one, for a
/// malformed or non-finite coefficient, or a yaw jump of more than `max_gap_rad` between segments.
sim::YawProfile yawProfileFromJson(const nlohmann::json& doc, double max_gap_rad = 1e-4);

/// trajectoryFromJson() of the file at `path`; the message also names the file. Throws
/// std::invalid_argument if the file cannot be read or is not JSON.
core::PiecewiseTrajectory readTrajectoryFile(const std::string& path, double max_gap_m = 1e-4);

struct TrajectoryWithYaw {
  core::PiecewiseTrajectory trajectory;
  sim::YawProfile yaw;  ///< empty when the file has none
};
/// readTrajectoryFile() and yawProfileFromJson() of the file at `path`.
TrajectoryWithYaw readTrajectoryAndYaw(const std::string& path, double max_gap_m = 1e-4);

}  // namespace ompl_kino_ro::cli
