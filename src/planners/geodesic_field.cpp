#include "planners/geodesic_field.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <utility>

namespace ompl_kino_ro::planners {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr std::int8_t kNoStep = 13;  // the code of the offset (0, 0, 0)

// Neighbour code c in 0..26 <-> offset (c % 3 - 1, c / 3 % 3 - 1, c / 9 - 1).
Eigen::Vector3i offsetOf(int code) { return {code % 3 - 1, code / 3 % 3 - 1, code / 9 - 1}; }

}  // namespace

GeodesicField::GeodesicField(const collision::World& world, const Eigen::Vector3d& goal, double cell_m,
                             double doubtful_penalty, std::size_t max_cells)
    : origin_(world.bounds().min), h_(cell_m) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!(cell_m > 0.0) || !std::isfinite(cell_m)) throw std::invalid_argument("GeodesicField: cell size must be > 0");
  if (!(doubtful_penalty >= 1.0) || !std::isfinite(doubtful_penalty))
    throw std::invalid_argument("GeodesicField: the doubtful-cell penalty must be >= 1");
  const Eigen::Vector3d size = world.bounds().size();
  nx_ = std::max(1, static_cast<int>(std::ceil(size.x() / h_)));
  ny_ = std::max(1, static_cast<int>(std::ceil(size.y() / h_)));
  nz_ = std::max(1, static_cast<int>(std::ceil(size.z() / h_)));
  const std::size_t total = static_cast<std::size_t>(nx_) * ny_ * nz_;
  if (total > max_cells) throw std::invalid_argument("GeodesicField: grid too large; use a larger cell");
  dist_.assign(total, kInf);
  next_.assign(total, kNoStep);
  enum : std::uint8_t { kUnknown, kFree, kDoubtful, kBlocked };
  std::vector<std::uint8_t> state(total, kUnknown);
  // A cell is blocked only if no point of it can be free. The clearance is 1-Lipschitz but not
  // signed inside obstacles (there it is -r), so the test uses sub-cells small enough that their
  // half diagonal is below the robot radius: a free point lies within that half diagonal of a
  // sub-cell centre, whose clearance is then above minus it. (Without a radius nothing is
  // provably blocked.)
  const double r = world.robotRadius();
  const int n = r > 0.0 ? std::max(1, static_cast<int>(std::ceil(0.5 * std::sqrt(3.0) * h_ / r * (1.0 + 1e-9)))) : 0;
  const double sub = n > 0 ? h_ / n : h_, sub_half_diagonal = 0.5 * std::sqrt(3.0) * sub;
  const auto classify = [&](std::size_t idx, int i, int j, int k) {
    if (state[idx] == kUnknown) {
      const Eigen::Vector3d corner = origin_ + h_ * Eigen::Vector3d(i, j, k);
      const Eigen::Vector3d c = corner + Eigen::Vector3d::Constant(0.5 * h_);
      const double lb = world.clearanceLowerBound(c);
      if (lb > 0.0 || world.clearance(c) > 0.0) {
        state[idx] = kFree;
      } else {
        bool blocked = n > 0;
        for (int a = 0; a < n && blocked; ++a)
          for (int b = 0; b < n && blocked; ++b)
            for (int e = 0; e < n && blocked; ++e)
              blocked =
                  !(world.clearance(corner + sub * Eigen::Vector3d(a + 0.5, b + 0.5, e + 0.5)) > -sub_half_diagonal);
        state[idx] = blocked ? kBlocked : kDoubtful;
      }
    }
    return state[idx];
  };
  float step_length[27];
  for (int c = 0; c < 27; ++c) step_length[c] = static_cast<float>(h_ * offsetOf(c).cast<double>().norm());

  int gi, gj, gk;
  if (!cellOf(goal, gi, gj, gk)) throw std::invalid_argument("GeodesicField: goal outside the bounds");
  using Item = std::pair<float, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  const std::size_t g = index(gi, gj, gk);
  dist_[g] = 0.0f;
  state[g] = kFree;
  const auto penalty = static_cast<float>(doubtful_penalty);
  open.push({0.0f, static_cast<std::uint32_t>(g)});
  while (!open.empty()) {
    const auto [d, idx] = open.top();
    open.pop();
    if (d > dist_[idx]) continue;
    const int i = static_cast<int>(idx % nx_), j = static_cast<int>(idx / nx_ % ny_),
              k = static_cast<int>(idx / (static_cast<std::size_t>(nx_) * ny_));
    for (int c = 0; c < 27; ++c) {
      if (c == kNoStep) continue;
      const Eigen::Vector3i o = offsetOf(c);
      const int a = i + o.x(), b = j + o.y(), e = k + o.z();
      if (a < 0 || b < 0 || e < 0 || a >= nx_ || b >= ny_ || e >= nz_) continue;
      const std::size_t n = index(a, b, e);
      if (dist_[n] <= d) continue;
      const std::uint8_t kind = classify(n, a, b, e);
      if (kind == kBlocked) continue;
      const float nd = d + step_length[c] * (kind == kDoubtful ? penalty : 1.0f);
      if (nd >= dist_[n]) continue;
      dist_[n] = nd;
      next_[n] = static_cast<std::int8_t>(26 - c);  // the step from n back towards idx
      open.push({nd, static_cast<std::uint32_t>(n)});
    }
  }
  build_time_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool GeodesicField::cellOf(const Eigen::Vector3d& p, int& i, int& j, int& k) const {
  const Eigen::Vector3d q = (p - origin_) / h_;
  i = static_cast<int>(std::floor(q.x()));
  j = static_cast<int>(std::floor(q.y()));
  k = static_cast<int>(std::floor(q.z()));
  // The upper bound itself belongs to the last cell.
  if (i == nx_) --i;
  if (j == ny_) --j;
  if (k == nz_) --k;
  return i >= 0 && j >= 0 && k >= 0 && i < nx_ && j < ny_ && k < nz_;
}

double GeodesicField::distance(const Eigen::Vector3d& p) const {
  int i, j, k;
  if (!cellOf(p, i, j, k)) return std::numeric_limits<double>::infinity();
  return dist_[index(i, j, k)];
}

Eigen::Vector3d GeodesicField::direction(const Eigen::Vector3d& p) const {
  int i, j, k;
  if (!cellOf(p, i, j, k)) return Eigen::Vector3d::Zero();
  const std::int8_t c = next_[index(i, j, k)];
  if (c == kNoStep) return Eigen::Vector3d::Zero();
  return offsetOf(c).cast<double>().normalized();
}

}  // namespace ompl_kino_ro::planners
