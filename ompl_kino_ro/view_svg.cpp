#include "view_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <sstream>

#include "view_colors.h"

namespace ompl_kino_ro::cli {
namespace {

using collision::Obstacle;

constexpr double kTopWidthPx = 360.0, kSideWidthPx = 700.0;
constexpr double kMarkerRadiusPx = 5.0, kTrajectoryStrokePx = 2.0;
constexpr int kLowGrey = 0xbb, kHighGrey = 0x55;  // top view: low obstacles light, tall ones dark

// Maps world coordinates (u, w) into an SVG box of width W (height from the aspect ratio).
struct Frame {
  double u0, u1, w0, w1, W, H;
  double x(double u) const { return (u - u0) / (u1 - u0) * W; }
  double y(double w) const { return H - (w - w0) / (w1 - w0) * H; }
  double s(double d) const { return d / (u1 - u0) * W; }
};

double halfHeight(const Obstacle& o) {
  switch (o.type) {
    case Obstacle::Type::kBox:
      return o.size.z() / 2;
    case Obstacle::Type::kCylinder:
      return o.height / 2;
    case Obstacle::Type::kSphere:
      return o.radius;
  }
  return 0.0;
}

/// Area the obstacle covers in the view (m^2), to keep the largest when there are too many.
double viewArea(const Obstacle& o, bool top) {
  const double r = o.radius;
  switch (o.type) {
    case Obstacle::Type::kBox:
      return top ? o.size.x() * o.size.y() : o.size.y() * o.size.z();
    case Obstacle::Type::kCylinder:
      return top ? M_PI * r * r : 2 * r * o.height;
    case Obstacle::Type::kSphere:
      return M_PI * r * r;
  }
  return 0.0;
}

std::string grey(double f) {
  const int v = static_cast<int>(std::lround(kLowGrey + (kHighGrey - kLowGrey) * std::clamp(f, 0.0, 1.0)));
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", v, v, v);
  return buf;
}

void drawObstacle(std::ostringstream& o, const Obstacle& ob, const Frame& f, bool top, const std::string& fill) {
  const Eigen::Vector3d& c = ob.center;
  if (ob.type == Obstacle::Type::kBox) {
    if (top) {
      const double cy = std::cos(ob.yaw), sy = std::sin(ob.yaw);
      o << "<polygon fill='" << fill << "' points='";
      const int dx[4] = {-1, 1, 1, -1}, dy[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        const double lx = dx[k] * ob.size.x() / 2, ly = dy[k] * ob.size.y() / 2;
        o << f.x(c.x() + cy * lx - sy * ly) << "," << f.y(c.y() + sy * lx + cy * ly) << " ";
      }
      o << "'/>";
    } else {
      o << "<rect fill='#777' fill-opacity='0.25' x='" << f.x(c.y() - ob.size.y() / 2) << "' y='"
        << f.y(c.z() + ob.size.z() / 2) << "' width='" << f.s(ob.size.y()) << "' height='" << f.s(ob.size.z()) << "'/>";
    }
    return;
  }
  const double r = ob.radius;
  if (top) {
    o << "<circle fill='" << fill << "' cx='" << f.x(c.x()) << "' cy='" << f.y(c.y()) << "' r='" << f.s(r) << "'/>";
  } else {
    const double h = halfHeight(ob);
    o << "<rect fill='#777' fill-opacity='0.25' x='" << f.x(c.y() - r) << "' y='" << f.y(c.z() + h) << "' width='"
      << f.s(2 * r) << "' height='" << f.s(2 * h) << "'/>";
  }
}

}  // namespace

std::string svgView(const scenes::Scene& scene, const std::vector<TrajectorySample>& trajectory,
                    const Eigen::Vector3d* start, const Eigen::Vector3d* goal, bool top, double vmax) {
  const Eigen::Vector3d& lo = scene.bounds.min;
  const Eigen::Vector3d& hi = scene.bounds.max;
  const int ia = top ? 0 : 1, ib = top ? 1 : 2;
  Frame f{lo[ia], hi[ia], lo[ib], hi[ib], top ? kTopWidthPx : kSideWidthPx, 0};
  f.H = f.W * (f.w1 - f.w0) / (f.u1 - f.u0);

  // The obstacles this view draws: in the top view not the slabs outside the bounds' heights;
  // the largest kMaxSvgObstacles; top view in order of their top height (tall ones on top).
  std::vector<std::size_t> drawn;
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    const Obstacle& ob = scene.obstacles[i];
    const double half = halfHeight(ob);
    if (top && (ob.center.z() + half <= lo.z() || ob.center.z() - half >= hi.z())) continue;
    drawn.push_back(i);
  }
  const std::size_t candidates = drawn.size();
  if (drawn.size() > kMaxSvgObstacles) {
    std::nth_element(drawn.begin(), drawn.begin() + kMaxSvgObstacles, drawn.end(), [&](std::size_t a, std::size_t b) {
      return viewArea(scene.obstacles[a], top) > viewArea(scene.obstacles[b], top);
    });
    drawn.resize(kMaxSvgObstacles);
  }
  auto topZ = [&](std::size_t i) { return scene.obstacles[i].center.z() + halfHeight(scene.obstacles[i]); };
  if (top)
    std::stable_sort(drawn.begin(), drawn.end(), [&](std::size_t a, std::size_t b) { return topZ(a) < topZ(b); });

  std::ostringstream o;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << f.W << "' height='" << f.H
    << "' style='background:#fafafa;border:1px solid #ccc'>";
  for (std::size_t i : drawn)
    drawObstacle(o, scene.obstacles[i], f, top, grey((topZ(i) - lo.z()) / std::max(hi.z() - lo.z(), 1e-9)));
  for (std::size_t k = 1; k < trajectory.size(); ++k) {
    const Eigen::Vector3d& p0 = trajectory[k - 1].position_m;
    const Eigen::Vector3d& p1 = trajectory[k].position_m;
    o << "<line stroke-width='" << kTrajectoryStrokePx << "' stroke='"
      << cssColor(speedColor(trajectory[k].speed_mps, vmax)) << "' x1='" << f.x(p0[ia]) << "' y1='" << f.y(p0[ib])
      << "' x2='" << f.x(p1[ia]) << "' y2='" << f.y(p1[ib]) << "'/>";
  }
  for (const auto& [p, colour] : {std::pair{start, "#2a2"}, std::pair{goal, "#d22"}}) {
    if (!p) continue;
    o << "<circle cx='" << f.x((*p)[ia]) << "' cy='" << f.y((*p)[ib]) << "' r='" << kMarkerRadiusPx << "' fill='"
      << colour << "'/>";
  }
  if (candidates > drawn.size())
    o << "<text x='4' y='14' font-size='11' fill='#a00'>" << drawn.size() << " largest of " << candidates
      << " obstacles drawn (all in the 3-D tab)</text>";
  o << "</svg>";
  return o.str();
}

}  // namespace ompl_kino_ro::cli
