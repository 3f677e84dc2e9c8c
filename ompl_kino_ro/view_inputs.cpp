#include "view_inputs.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "../src/scenes/file_open_error.h"  // header-only: the loaders' wording of file errors
#include "command.h"
#include "fly_trajectory_io.h"

namespace ompl_kino_ro::cli {

namespace fs = std::filesystem;
using nlohmann::json;

json readJsonFile(const fs::path& path) {
  std::ifstream in(path);
  if (!in || scenes::detail::isFolder(path.string())) throw UsageError(scenes::detail::fileOpenError(path.string()));
  try {
    return json::parse(in);
  } catch (const std::exception& e) {
    throw UsageError(path.string() + ": not valid JSON (" + e.what() + ")");
  }
}

std::vector<TrajectorySample> sampleTrajectory(const core::PiecewiseTrajectory& t, double dt_s,
                                               std::size_t max_samples) {
  std::vector<TrajectorySample> out;
  if (t.empty()) return out;
  const double dt = std::max(dt_s, t.duration() / static_cast<double>(std::max<std::size_t>(max_samples, 2)));
  double t0 = 0.0;
  for (const core::PolySegment& s : t.segments()) {
    const long n = std::max(1L, static_cast<long>(std::ceil(s.duration / dt)));
    for (long k = out.empty() ? 0 : 1; k <= n; ++k) {
      const double local = s.duration * static_cast<double>(k) / static_cast<double>(n);
      out.push_back({t0 + local, s.position(local), s.velocity(local).norm()});
    }
    t0 += s.duration;
  }
  return out;
}

std::vector<TrajectorySample> resultTrajectory(const json& result, const std::string& key, const fs::path& file) {
  if (!result.is_object() || !result.contains(key)) return {};
  try {
    // The viewer draws what the result holds, also a trajectory whose segments do not join.
    return sampleTrajectory(trajectoryFromJson(result[key], std::numeric_limits<double>::infinity()));
  } catch (const std::invalid_argument& e) {
    throw UsageError(file.string() + ": \"" + key + "\": " + e.what());
  }
}

std::vector<std::array<Eigen::Vector3d, 2>> resultTree(const json& result, const fs::path& file) {
  std::vector<std::array<Eigen::Vector3d, 2>> edges;
  if (!result.is_object() || !result.contains("tree")) return edges;
  const json& tree = result["tree"];
  auto bad = [&](const std::string& what) { return UsageError(file.string() + ": \"tree\": " + what); };
  if (!tree.is_object() || !tree.contains("vertices") || !tree["vertices"].is_array() || !tree.contains("edges") ||
      !tree["edges"].is_array())
    throw bad("expected {\"vertices\": [[x, y, z], ...], \"edges\": [[i, j], ...]}");
  std::vector<Eigen::Vector3d> vertices;
  for (std::size_t i = 0; i < tree["vertices"].size(); ++i) {
    const json& v = tree["vertices"][i];
    if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
      throw bad("vertex " + std::to_string(i) + " is not [x, y, z]");
    vertices.emplace_back(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
    if (!vertices.back().allFinite()) throw bad("vertex " + std::to_string(i) + " is not finite");
  }
  for (std::size_t e = 0; e < tree["edges"].size(); ++e) {
    const json& ij = tree["edges"][e];
    if (!ij.is_array() || ij.size() != 2 || !ij[0].is_number_unsigned() || !ij[1].is_number_unsigned() ||
        ij[0].get<std::size_t>() >= vertices.size() || ij[1].get<std::size_t>() >= vertices.size())
      throw bad("edge " + std::to_string(e) + " is not a pair of vertex indices below " +
                std::to_string(vertices.size()));
    edges.push_back({vertices[ij[0].get<std::size_t>()], vertices[ij[1].get<std::size_t>()]});
  }
  return edges;
}

std::vector<FlightPose> readFlightLog(const fs::path& path) {
  std::ifstream in(path);
  if (!in || scenes::detail::isFolder(path.string()))
    throw UsageError("flight log " + scenes::detail::fileOpenError(path.string()));
  std::string line;
  if (!std::getline(in, line)) throw UsageError(path.string() + ": empty flight log (no header line)");
  std::vector<std::string> header;
  {
    std::stringstream ss(line);
    std::string name;
    while (std::getline(ss, name, ',')) header.push_back(name);
  }
  const char* kColumns[] = {"t_s", "x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "yaw_rad"};
  std::array<std::size_t, 7> column{};
  for (std::size_t c = 0; c < column.size(); ++c) {
    std::size_t k = 0;
    while (k < header.size() && header[k] != kColumns[c]) ++k;
    if (k == header.size())
      throw UsageError(path.string() + ": no column '" + kColumns[c] + "' in the header (a fly flight_log.csv?)");
    column[c] = k;
  }
  std::vector<FlightPose> poses;
  for (long number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    std::array<double, 7> v{};
    for (std::size_t c = 0; c < column.size(); ++c) {
      const std::string& s = column[c] < cells.size() ? cells[column[c]] : std::string();
      std::size_t pos = 0;
      try {
        v[c] = std::stod(s, &pos);
      } catch (const std::exception&) {
        pos = 0;
      }
      if (s.empty() || pos != s.size() || !std::isfinite(v[c]))
        throw UsageError(path.string() + ":" + std::to_string(number) + ": '" + kColumns[c] +
                         "' is not a finite number ('" + s + "')");
    }
    poses.push_back({v[0], {v[1], v[2], v[3]}, {v[4], v[5], v[6]}});
  }
  return poses;
}

}  // namespace ompl_kino_ro::cli
