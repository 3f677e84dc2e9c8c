#pragma once
// What `ompl_kino_ro view` reads: a result.json (its trajectory, the front-end or input
// trajectory beside it, an optional search tree), the scene, and a flight (flight_log.csv and
// summary.json) if one was flown. Every reader throws UsageError naming the file and the problem.

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/scenes/scene.h"

namespace ompl_kino_ro::cli {

struct TrajectorySample {
  double t_s;
  Eigen::Vector3d position_m;
  double speed_mps;
};

/// One row of a flight log: time, position and attitude (roll, pitch, yaw about x, y, z; Z-Y-X order).
struct FlightPose {
  double t_s;
  Eigen::Vector3d position_m;
  Eigen::Vector3d rpy_rad;
};

struct ViewInputs {
  std::filesystem::path result_path;
  nlohmann::json result;
  std::optional<scenes::Scene> scene;
  std::string scene_source;                  ///< where the scene came from (for the page)
  std::vector<TrajectorySample> trajectory;  ///< the result's trajectory (empty if it has none)
  std::vector<TrajectorySample> second;      ///< the front-end (refined plan) or input (refine) trajectory
  std::string second_label;                  ///< "front-end" or "input"
  std::vector<std::array<Eigen::Vector3d, 2>> tree_edges;  ///< the search tree, if the result has one
  std::vector<FlightPose> flight;                          ///< empty if no flight log was found
  std::filesystem::path flight_log_path;
  std::optional<nlohmann::json> flight_summary;
};

/// A JSON file; UsageError("<file>: cannot read (<reason>)" / "<file>: not valid JSON (...)").
nlohmann::json readJsonFile(const std::filesystem::path& path);

/// Positions and speeds every `dt` (at most max_samples; the step grows for long trajectories),
/// always including both ends of every segment.
std::vector<TrajectorySample> sampleTrajectory(const core::PiecewiseTrajectory& t, double dt_s = 0.02,
                                               std::size_t max_samples = 20000);

/// `key` of a result ("trajectory", "front_end_trajectory", ...) sampled; empty if absent.
/// Throws UsageError naming `file` and the segment if it is malformed.
std::vector<TrajectorySample> resultTrajectory(const nlohmann::json& result, const std::string& key,
                                               const std::filesystem::path& file);

/// The optional search tree of a result: {"tree": {"vertices": [[x, y, z], ...], "edges": [[i, j], ...]}}
/// as straight segments between vertex positions (docs/result-format.md).
std::vector<std::array<Eigen::Vector3d, 2>> resultTree(const nlohmann::json& result, const std::filesystem::path& file);

/// The rows of a `fly` flight_log.csv (columns t_s, x_m, y_m, z_m, roll_rad, pitch_rad, yaw_rad, found
/// by name); UsageError naming the file and line for a missing column or a malformed number.
std::vector<FlightPose> readFlightLog(const std::filesystem::path& path);

}  // namespace ompl_kino_ro::cli
