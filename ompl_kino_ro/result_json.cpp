#include "result_json.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace ompl_kino_ro::cli {

using nlohmann::json;

json vec3(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

json trajectoryToJson(const core::PiecewiseTrajectory& t) {
  json segs = json::array();
  for (const auto& s : t.segments()) {
    json c = json::array();
    for (int k = 0; k < 3; ++k) {
      json row = json::array();
      for (int i = 0; i < 6; ++i) row.push_back(s.coeffs(k, i));
      c.push_back(row);
    }
    segs.push_back({{"duration", s.duration}, {"coefficients", c}});
  }
  return {{"segments", segs}};
}

json metricsToJson(const evaluation::TrajectoryMetrics& m) {
  return {{"cost", m.cost},         {"cost_over_rho", m.cost_over_rho}, {"duration_s", m.duration_s},
          {"length_m", m.length_m}, {"jerk_integral", m.jerk_integral}, {"max_speed", m.max_speed},
          {"max_acc", m.max_acc},   {"max_jerk", m.max_jerk},           {"min_clearance_m", m.min_clearance_m}};
}

json limitsToJson(const dynamics::DynamicLimits& l) {
  return {{"v_max", l.v_max}, {"a_max", l.a_max}, {"j_max", l.j_max}};
}

void writeResult(const std::string& dir, const json& result) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string path = (std::filesystem::path(dir) / "result.json").string();
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << result.dump(2) << "\n";
  if (!out) throw std::runtime_error("cannot write " + path);
}

void printMetrics(const json& result) {
  std::printf("status: %s\n", result.value("status", "?").c_str());
  if (!result.contains("metrics")) return;
  for (const auto& [k, v] : result["metrics"].items()) {
    if (v.is_number_float())
      std::printf("  %-24s %.6g\n", k.c_str(), v.get<double>());
    else
      std::printf("  %-24s %s\n", k.c_str(), v.dump().c_str());
  }
}

}  // namespace ompl_kino_ro::cli
