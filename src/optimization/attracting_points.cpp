#include "optimization/attracting_points.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ompl_kino_ro::optimization {

std::optional<Eigen::Vector3d> regionalAttractingPosition(const Eigen::Vector3d& path_middle,
                                                          const Eigen::Vector3d& colliding_point, double min_push_m) {
  const Eigen::Vector3d d = path_middle - colliding_point;
  const double len = d.norm();
  if (!(len > 1e-9)) return std::nullopt;
  return Eigen::Vector3d(path_middle + d * (std::max(len, min_push_m) / len));
}

Eigen::Vector3d mirroredAttractingPosition(const Eigen::Vector3d& reference_point,
                                           const Eigen::Vector3d& colliding_point, bool later_revision) {
  constexpr double kLaterGain = 2.0;  // the later code's gain for deviations below 2 m
  return reference_point + (later_revision ? kLaterGain : 1.0) * (reference_point - colliding_point);
}

int addMirroredPoints(const core::PiecewiseTrajectory& trajectory,
                      const std::vector<collision::CollisionInterval>& intervals,
                      const std::vector<core::PolySegment>& reference, double window_s, double sample_dt_s,
                      SplineQP& qp, const MirrorRule& rule) {
  // Last attracting time per piece in this call (a new point when the piece has none yet or more
  // than window_s of collision has passed).
  std::vector<double> last_point(reference.size(), -std::numeric_limits<double>::infinity());
  int added = 0;
  std::vector<AttractingPoint> carried;
  for (const collision::CollisionInterval& c : intervals) {
    for (double t = c.t_entry; t <= c.t_exit; t += sample_dt_s) {
      const auto [k, local] = trajectory.locate(t);
      if (t - last_point[k] <= window_s) continue;
      last_point[k] = t;
      const double Tk = qp.durations()[k];
      const Eigen::Vector3d p_r = reference[k].position(local / Tk * reference[k].duration);
      AttractingPoint ap;
      ap.piece = static_cast<int>(k);
      const Eigen::Vector3d p_c = trajectory.position(t);
      ap.position = mirroredAttractingPosition(p_r, p_c, rule.later_revision);
      if (rule.world && rule.normal_push_m > 0.0) {
        Eigen::Vector3d out_of_obstacle;
        const double c = rule.world->clearance(p_c, &out_of_obstacle);  // zero vector deep inside
        if (std::isfinite(c)) ap.position += out_of_obstacle * std::max(0.0, rule.normal_push_m - c);
      }
      if (rule.carry_over_pieces) {
        carried.clear();
        appendWindowOverPieces(ap.position, t - window_s, t + window_s, qp.durations(), carried);
        for (const AttractingPoint& part : carried) qp.addAttractingPoint(part);
        added += carried.empty() ? 0 : 1;
        continue;
      }
      ap.t_begin = std::max(0.0, local - window_s);
      ap.t_end = std::min(Tk, local + window_s);
      if (!(ap.t_end > ap.t_begin)) continue;
      qp.addAttractingPoint(ap);
      ++added;
    }
  }
  return added;
}

void appendWindowOverPieces(const Eigen::Vector3d& position, double t_begin, double t_end,
                            const std::vector<double>& durations, std::vector<AttractingPoint>& out) {
  double start = 0.0;
  for (std::size_t k = 0; k < durations.size(); ++k) {
    const double end = start + durations[k];
    const double a = std::max(t_begin, start), b = std::min(t_end, end);
    if (b > a) {
      AttractingPoint ap;
      ap.piece = static_cast<int>(k);
      ap.position = position;
      ap.t_begin = std::max(0.0, a - start);
      ap.t_end = std::min(durations[k], b - start);
      if (ap.t_end > ap.t_begin) out.push_back(ap);
    }
    start = end;
  }
}

}  // namespace ompl_kino_ro::optimization
