#pragma once
// Reads the trajectory of a `plan` / `refine` result.json (docs/result-format.md): {"trajectory": {"segments":
// [{"duration": T, "coefficients": [[c0..c5] x, [..] y, [..] z]}, ...]}}, coefficients in ascending
// powers of local time t in [0, T]. Units: s, m.

#include <nlohmann/json.hpp>
#include <string>

#include "ompl_kino_ro/core/piecewise_trajectory.h"

namespace ompl_kino_ro::cli {

/// The trajectory in `doc`: a whole result.json, or its "trajectory" object. Each axis may list
/// 1..6 coefficients (missing high powers are 0). Throws std::invalid_argument with a message that
/// names the segment and the problem: no trajectory (with the result's status, if any), no segments,
/// a non-numeric, non-finite or non-positive duration, a malformed or non-finite coefficient, or a
/// position jump of more than `max_gap_m` between consecutive segments.
core::PiecewiseTrajectory trajectoryFromJson(const nlohmann::json& doc, double max_gap_m = 1e-4);

/// trajectoryFromJson() of the file at `path`; the message also names the file. Throws
/// std::invalid_argument if the file cannot be read or is not JSON.
core::PiecewiseTrajectory readTrajectoryFile(const std::string& path, double max_gap_m = 1e-4);

}  // namespace ompl_kino_ro::cli
