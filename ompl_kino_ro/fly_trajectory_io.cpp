#include "fly_trajectory_io.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ompl_kino_ro::cli {
namespace {

using nlohmann::json;

[[noreturn]] void fail(std::size_t segment, const std::string& what) {
  std::ostringstream os;
  os << "trajectory segment " << segment << ": " << what;
  throw std::invalid_argument(os.str());
}

double finiteNumber(const json& v, std::size_t segment, const std::string& what) {
  if (!v.is_number()) fail(segment, what + " is not a number");
  const double x = v.get<double>();
  if (!std::isfinite(x)) fail(segment, what + " is not finite");
  return x;
}

/// The "segments" array of a result.json or of its "trajectory" object (checked to be non-empty).
const json& segmentsOf(const json& doc) {
  if (!doc.is_object()) throw std::invalid_argument("expected a JSON object (a result.json)");
  const json* traj = &doc;
  if (doc.contains("trajectory")) {
    traj = &doc["trajectory"];
  } else if (!doc.contains("segments")) {
    std::string msg = "no \"trajectory\" in the result";
    if (doc.contains("status") && doc["status"].is_string())
      msg += " (status \"" + doc["status"].get<std::string>() + "\")";
    throw std::invalid_argument(msg);
  }
  if (!traj->is_object() || !traj->contains("segments") || !(*traj)["segments"].is_array())
    throw std::invalid_argument("\"trajectory\" has no \"segments\" array");
  const json& segs = (*traj)["segments"];
  if (segs.empty()) throw std::invalid_argument("the trajectory has no segments");
  return segs;
}

json parseFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read the trajectory file '" + path + "'");
  try {
    return json::parse(in);
  } catch (const std::exception& e) {
    throw std::invalid_argument(path + ": not valid JSON (" + e.what() + ")");
  }
}

}  // namespace

core::PiecewiseTrajectory trajectoryFromJson(const json& doc, double max_gap_m) {
  const json& segs = segmentsOf(doc);

  std::vector<core::PolySegment> out;
  out.reserve(segs.size());
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const json& s = segs[i];
    if (!s.is_object()) fail(i, "is not an object");
    if (!s.contains("duration")) fail(i, "has no \"duration\"");
    core::PolySegment seg;
    seg.duration = finiteNumber(s["duration"], i, "duration");
    if (!(seg.duration > 0.0)) fail(i, "duration must be > 0 s");
    if (!s.contains("coefficients") || !s["coefficients"].is_array() || s["coefficients"].size() != 3)
      fail(i, "\"coefficients\" must be 3 arrays (x, y, z)");
    for (int k = 0; k < 3; ++k) {
      const json& c = s["coefficients"][static_cast<std::size_t>(k)];
      if (!c.is_array() || c.empty() || c.size() > 6) fail(i, "each axis needs 1 to 6 coefficients (c0..c5)");
      for (std::size_t d = 0; d < c.size(); ++d)
        seg.coeffs(k, static_cast<int>(d)) = finiteNumber(c[d], i, "a coefficient");
    }
    if (!out.empty()) {
      const double gap = (out.back().position(out.back().duration) - seg.position(0.0)).norm();
      if (gap > max_gap_m) {
        std::ostringstream os;
        os << "starts " << gap << " m away from where segment " << i - 1 << " ends";
        fail(i, os.str());
      }
    }
    out.push_back(seg);
  }
  return core::PiecewiseTrajectory(std::move(out));
}

sim::YawProfile yawProfileFromJson(const json& doc, double max_gap_rad) {
  const json& segs = segmentsOf(doc);
  std::size_t with_yaw = 0;
  for (const json& s : segs) with_yaw += s.is_object() && s.contains("yaw") ? 1 : 0;
  if (with_yaw == 0) return {};
  std::vector<sim::YawSegment> out;
  out.reserve(segs.size());
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const json& s = segs[i];
    if (!s.is_object() || !s.contains("yaw")) fail(i, "has no \"yaw\" (give it for every segment or for none)");
    const json& c = s["yaw"];
    if (!c.is_array() || c.empty() || c.size() > 6) fail(i, "\"yaw\" needs 1 to 6 coefficients (c0..c5)");
    sim::YawSegment seg;
    seg.duration_s = finiteNumber(s["duration"], i, "duration");
    for (std::size_t d = 0; d < c.size(); ++d)
      seg.yaw_rad.setCoefficient(static_cast<int>(d), finiteNumber(c[d], i, "a yaw coefficient"));
    if (!out.empty()) {
      const double gap = std::abs(out.back().yaw_rad(out.back().duration_s) - seg.yaw_rad(0.0));
      if (gap > max_gap_rad) {
        std::ostringstream os;
        os << "its yaw starts " << gap << " rad away from where segment " << i - 1 << "'s ends";
        fail(i, os.str());
      }
    }
    out.push_back(seg);
  }
  return sim::YawProfile(std::move(out));
}

core::PiecewiseTrajectory readTrajectoryFile(const std::string& path, double max_gap_m) {
  return readTrajectoryAndYaw(path, max_gap_m).trajectory;
}

TrajectoryWithYaw readTrajectoryAndYaw(const std::string& path, double max_gap_m) {
  const json doc = parseFile(path);
  try {
    TrajectoryWithYaw out;
    out.trajectory = trajectoryFromJson(doc, max_gap_m);
    out.yaw = yawProfileFromJson(doc);
    return out;
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
}

}  // namespace ompl_kino_ro::cli
