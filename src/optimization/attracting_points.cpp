#include "optimization/attracting_points.h"

#include <algorithm>

namespace ompl_kino_ro::optimization {

std::optional<Eigen::Vector3d> regionalAttractingPosition(const Eigen::Vector3d& path_middle,
                                                          const Eigen::Vector3d& colliding_point, double min_push_m) {
  const Eigen::Vector3d d = path_middle - colliding_point;
  const double len = d.norm();
  if (!(len > 1e-9)) return std::nullopt;
  return Eigen::Vector3d(path_middle + d * (std::max(len, min_push_m) / len));
}

Eigen::Vector3d mirroredAttractingPosition(const Eigen::Vector3d& reference_point,
                                           const Eigen::Vector3d& colliding_point) {
  return 2.0 * reference_point - colliding_point;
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
