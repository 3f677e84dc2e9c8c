// `ompl_kino_ro view RESULT_DIR`: writes RESULT_DIR/view.html, one self-contained page (inline SVG,
// no network) with the scene's top and side views, the trajectory coloured by speed, and the
// metrics of result.json (and summary.json of a flight, if present).
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "command.h"

namespace ompl_kino_ro::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json readJson(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw UsageError("cannot read " + p.string());
  try {
    return json::parse(in);
  } catch (const std::exception& e) {
    throw UsageError(p.string() + ": not valid JSON (" + e.what() + ")");
  }
}

struct Sample {
  double x, y, z, speed;
};

std::vector<Sample> sampleTrajectory(const json& result) {
  std::vector<Sample> out;
  if (!result.contains("trajectory") || !result["trajectory"].contains("segments")) return out;
  for (const auto& seg : result["trajectory"]["segments"]) {
    const double T = seg.at("duration").get<double>();
    const auto& c = seg.at("coefficients");
    const int n = std::max(2, static_cast<int>(std::ceil(T / 0.05)) + 1);
    for (int k = 0; k < n; ++k) {
      const double t = T * k / (n - 1);
      double p[3], v[3];
      for (int a = 0; a < 3; ++a) {
        p[a] = 0;
        v[a] = 0;
        for (int i = 5; i >= 0; --i) p[a] = p[a] * t + c[a][i].get<double>();
        for (int i = 5; i >= 1; --i) v[a] = v[a] * t + i * c[a][i].get<double>();
      }
      out.push_back({p[0], p[1], p[2], std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])});
    }
  }
  return out;
}

// Maps world coordinates (u, w) into an SVG box of width W (height from the aspect ratio).
struct Frame {
  double u0, u1, w0, w1, W, H;
  double x(double u) const { return (u - u0) / (u1 - u0) * W; }
  double y(double w) const { return H - (w - w0) / (w1 - w0) * H; }
  double s(double d) const { return d / (u1 - u0) * W; }
};

std::string speedColor(double s, double vmax) {
  const double f = std::clamp(s / std::max(vmax, 1e-9), 0.0, 1.0);
  char buf[32];
  std::snprintf(buf, sizeof(buf), "rgb(%d,%d,%d)", static_cast<int>(40 + 215 * f), static_cast<int>(90 + 60 * (1 - f)),
                static_cast<int>(230 * (1 - f)));
  return buf;
}

std::string svgView(const json& scene, const std::vector<Sample>& traj, bool top, double vmax) {
  const auto& lo = scene["bounds"]["min"];
  const auto& hi = scene["bounds"]["max"];
  const int ia = top ? 0 : 1, ib = top ? 1 : 2;
  Frame f{lo[ia].get<double>(), hi[ia].get<double>(), lo[ib].get<double>(),
          hi[ib].get<double>(), top ? 360.0 : 700.0,  0};
  f.H = f.W * (f.w1 - f.w0) / (f.u1 - f.u0);
  std::ostringstream o;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << f.W << "' height='" << f.H
    << "' style='background:#fafafa;border:1px solid #ccc'>";
  for (const auto& ob : scene.value("obstacles", json::array())) {
    const std::string type = ob.value("type", "");
    const auto& c = ob["center"];
    if (top) {
      // A floor or ceiling slab (floor_ceiling) lies outside the bounds' heights and would hide
      // the whole top view.
      const double half = type == "box"        ? ob["size"][2].get<double>() / 2
                          : type == "cylinder" ? ob.value("height", 0.0) / 2
                                               : ob.value("radius", 0.0);
      const double cz = c[2].get<double>();
      if (cz + half <= lo[2].get<double>() || cz - half >= hi[2].get<double>()) continue;
    }
    if (type == "box") {
      const auto& sz = ob["size"];
      if (top) {
        const double yaw = ob.value("yaw", 0.0), cy = std::cos(yaw), sy = std::sin(yaw);
        o << "<polygon fill='#777' points='";
        const int dx[4] = {-1, 1, 1, -1}, dy[4] = {-1, -1, 1, 1};
        for (int k = 0; k < 4; ++k) {
          const double lx = dx[k] * sz[0].get<double>() / 2, ly = dy[k] * sz[1].get<double>() / 2;
          o << f.x(c[0].get<double>() + cy * lx - sy * ly) << "," << f.y(c[1].get<double>() + sy * lx + cy * ly) << " ";
        }
        o << "'/>";
      } else {
        const double u = c[1].get<double>(), w = c[2].get<double>(), su = sz[1].get<double>(), sw = sz[2].get<double>();
        o << "<rect fill='#777' fill-opacity='0.25' x='" << f.x(u - su / 2) << "' y='" << f.y(w + sw / 2) << "' width='"
          << f.s(su) << "' height='" << f.s(sw) << "'/>";
      }
    } else if (type == "cylinder" || type == "sphere") {
      const double r = ob.value("radius", 0.0);
      if (top) {
        o << "<circle fill='#777' cx='" << f.x(c[0].get<double>()) << "' cy='" << f.y(c[1].get<double>()) << "' r='"
          << f.s(r) << "'/>";
      } else {
        const double h = type == "sphere" ? r : ob.value("height", 0.0) / 2;
        o << "<rect fill='#777' fill-opacity='0.25' x='" << f.x(c[1].get<double>() - r) << "' y='"
          << f.y(c[2].get<double>() + h) << "' width='" << f.s(2 * r) << "' height='" << f.s(2 * h) << "'/>";
      }
    }
  }
  for (std::size_t k = 1; k < traj.size(); ++k) {
    const double a0 = top ? traj[k - 1].x : traj[k - 1].y, b0 = top ? traj[k - 1].y : traj[k - 1].z;
    const double a1 = top ? traj[k].x : traj[k].y, b1 = top ? traj[k].y : traj[k].z;
    o << "<line stroke-width='2' stroke='" << speedColor(traj[k].speed, vmax) << "' x1='" << f.x(a0) << "' y1='"
      << f.y(b0) << "' x2='" << f.x(a1) << "' y2='" << f.y(b1) << "'/>";
  }
  for (const char* key : {"start", "goal"}) {
    if (!scene.contains(key)) continue;
    const auto& p = scene[key];
    o << "<circle cx='" << f.x(p[ia].get<double>()) << "' cy='" << f.y(p[ib].get<double>()) << "' r='5' fill='"
      << (std::string(key) == "start" ? "#2a2" : "#d22") << "'/>";
  }
  o << "</svg>";
  return o.str();
}

std::string metricsTable(const json& obj, const std::string& title) {
  std::ostringstream o;
  o << "<h3>" << title << "</h3><table>";
  for (const auto& [k, v] : obj.items()) o << "<tr><td>" << k << "</td><td>" << v.dump() << "</td></tr>";
  o << "</table>";
  return o.str();
}

int runView(const Args& a) {
  a.rejectUnknown({"scene"});
  if (a.positionals().size() != 1) throw UsageError("usage: ompl_kino_ro view RESULT_DIR [--scene SCENE.json]");
  const fs::path dir = a.positionals()[0];
  const json result = readJson(dir / "result.json");
  const fs::path scenePath = a.has("scene") ? fs::path(a.get("scene", "")) : dir / "scene.json";
  json scene;
  if (fs::exists(scenePath)) scene = readJson(scenePath);
  const auto traj = sampleTrajectory(result);
  double vmax = 1e-9;
  for (const auto& s : traj) vmax = std::max(vmax, s.speed);

  std::ostringstream html;
  html << "<!DOCTYPE html><html><head><meta charset='utf-8'><title>ompl_kino_ro result</title>"
       << "<style>body{font-family:sans-serif;margin:20px}td{padding:2px 10px;border-bottom:1px solid #eee}"
       << ".views{display:flex;gap:20px;align-items:flex-start}</style></head><body>";
  html << "<h2>" << result.value("planner", std::string("planner")) << " &mdash; status "
       << result.value("status", std::string("?")) << "</h2>";
  if (!scene.is_null() && scene.contains("bounds")) {
    html << "<p>Scene " << scene.value("name", std::string("?")) << " (seed " << scene.value("seed", 0)
         << "). Trajectory coloured by speed: blue slow, red " << vmax << " m/s.</p><div class='views'>"
         << svgView(scene, traj, true, vmax) << svgView(scene, traj, false, vmax) << "</div>";
  } else {
    html << "<p>No scene.json next to result.json (pass --scene): obstacles not drawn.</p>";
  }
  if (result.contains("metrics")) html << metricsTable(result["metrics"], "Metrics");
  if (fs::exists(dir / "summary.json")) html << metricsTable(readJson(dir / "summary.json"), "Flight");
  html << "</body></html>\n";
  std::ofstream out(dir / "view.html");
  if (!out) throw UsageError("cannot write " + (dir / "view.html").string());
  out << html.str();
  std::cout << "wrote " << (dir / "view.html").string() << "\n";
  return 0;
}

const Registrar kRegistrar{{"view", "write RESULT_DIR/view.html: a self-contained page of a plan result", {}, runView}};

}  // namespace
}  // namespace ompl_kino_ro::cli
