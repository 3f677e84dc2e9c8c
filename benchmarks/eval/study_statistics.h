#pragma once
// Summary statistics of the evaluation programs: medians with distribution-free 95 % intervals
// and success rates with Wilson 95 % intervals.
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace okr_eval {

// Two-sided 95 % normal quantile.
inline constexpr double kZ95 = 1.959963984540054;

inline double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// A 95 % confidence interval of the median from order statistics: [x_(j), x_(k)] with j, k from
/// the normal approximation of Binomial(n, 1/2) (conservative for small n: the whole range).
inline std::pair<double, double> medianInterval(std::vector<double> v) {
  if (v.empty()) return {NAN, NAN};
  std::sort(v.begin(), v.end());
  const double n = static_cast<double>(v.size());
  const double half_width = 0.5 * kZ95 * std::sqrt(n);
  const auto j = static_cast<long>(std::floor(n / 2 - half_width));     // 1-based rank
  const auto k = static_cast<long>(std::ceil(n / 2 + 1 + half_width));  // 1-based rank
  const long last = static_cast<long>(v.size());
  return {v[static_cast<std::size_t>(std::clamp(j, 1L, last) - 1)],
          v[static_cast<std::size_t>(std::clamp(k, 1L, last) - 1)]};
}

/// Wilson 95 % interval of a success rate (successes of n).
inline std::pair<double, double> wilsonInterval(int successes, int n) {
  if (n <= 0) return {NAN, NAN};
  const double p = static_cast<double>(successes) / n, z2 = kZ95 * kZ95, nn = n;
  const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = kZ95 * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn)) / (1 + z2 / nn);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace okr_eval
