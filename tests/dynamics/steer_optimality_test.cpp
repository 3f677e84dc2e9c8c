// τ* is the global minimiser of J(T) on (0, T_max]: checked against a brute-force oracle that
// knows nothing of the Laurent energy or the stationarity polynomial. The oracle builds the
// quintic at fixed T with minimumJerkSegment, takes J(T) = ρT + ½∫|j|² from the segment's own
// coefficients (PolySegment::jerkIntegral), scans T on a dense log grid, and polishes every
// local minimum of the grid with golden-section search.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "ompl_kino_ro/dynamics/bvp_steer.h"
#include "random_states.h"

namespace ompl_kino_ro::dynamics {
namespace {

double oracleCost(const KinoState& from, const KinoState& to, double T, double rho, BoundaryVariant v) {
  return rho * T + 0.5 * minimumJerkSegment(from, to, T, v).jerkIntegral();
}

struct OracleMinimum {
  double T = 0.0;
  double J = std::numeric_limits<double>::infinity();
  bool at_t_max = false;                                ///< the minimum over (0, T_max] is the end point T_max
  std::vector<std::pair<double, double>> local_minima;  ///< (T, J) of every polished local minimum
};

// Golden-section search for the minimum of J on [a, b] (J unimodal there), to ~1e-14 relative.
template <class F>
std::pair<double, double> goldenSection(const F& J, double a, double b) {
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = J(x1), f2 = J(x2);
  while (b - a > 1e-14 * b) {
    if (f1 <= f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - g * (b - a);
      f1 = J(x1);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + g * (b - a);
      f2 = J(x2);
    }
  }
  return (f1 <= f2) ? std::make_pair(x1, f1) : std::make_pair(x2, f2);
}

OracleMinimum oracleMinimize(const KinoState& from, const KinoState& to, double rho, double t_max, BoundaryVariant v) {
  const auto J = [&](double T) { return oracleCost(from, to, T, rho, v); };
  constexpr int kGrid = 600;  // log-spaced over [1e-6 T_max, T_max]: neighbouring points 2.3 % apart
  std::vector<double> T(kGrid + 1), F(kGrid + 1);
  for (int k = 0; k <= kGrid; ++k) {
    T[k] = t_max * std::pow(10.0, -6.0 * (1.0 - static_cast<double>(k) / kGrid));
    F[k] = J(T[k]);
  }
  OracleMinimum best;
  for (int k = 1; k < kGrid; ++k) {
    if (!(F[k] <= F[k - 1] && F[k] <= F[k + 1])) continue;
    const auto [t, f] = goldenSection(J, T[k - 1], T[k + 1]);
    best.local_minima.emplace_back(t, f);
    if (f < best.J) {
      best.J = f;
      best.T = t;
    }
  }
  // J falling into T_max: the minimum over the last cell is either inside it or T_max itself.
  if (F[kGrid] < F[kGrid - 1]) {
    auto [t, f] = goldenSection(J, T[kGrid - 1], T[kGrid]);
    const bool end = t >= t_max * (1.0 - 1e-9) || F[kGrid] <= f;
    if (end) {
      t = t_max;
      f = F[kGrid];
    } else {
      best.local_minima.emplace_back(t, f);
    }
    if (f < best.J) {
      best.J = f;
      best.T = t;
      best.at_t_max = end;
    }
  }
  return best;
}

struct Tally {
  int ok = 0, at_t_max = 0, ties = 0, several_minima = 0;
};

// Compares steer / steerCost with the oracle on one pair. A "tie" is a pair with two local minima
// whose J differ by less than the oracle's own resolution (1e-12 relative): there either is the
// global minimiser, and steer must return one of them.
void compareWithOracle(const test::StatePair& q, const SteerOptions& o, std::size_t index, Tally& tally) {
  const OracleMinimum m = oracleMinimize(q.from, q.to, o.rho, o.max_duration_s, o.variant);
  const SteerResult r = steerCost(q.from, q.to, o);
  const SteerResult s = steer(q.from, q.to, o);
  if (m.local_minima.size() + (m.at_t_max ? 1 : 0) > 1) ++tally.several_minima;
  ASSERT_EQ(r.status, s.status);
  EXPECT_EQ(r.duration, s.duration);
  EXPECT_EQ(r.cost, s.cost);
  const auto where = [&] {
    char buf[256];
    std::snprintf(
        buf, sizeof buf, "pair %zu (%s, rho %g, T_max %g): oracle tau %.15g J %.15g; steer %s tau %.15g J %.15g", index,
        test::variantName(o.variant), o.rho, o.max_duration_s, m.T, m.J, toString(r.status), r.duration, r.cost);
    return std::string(buf);
  };
  if (m.at_t_max) {
    EXPECT_EQ(r.status, SteerStatus::kNoRootInRange) << where();
    EXPECT_EQ(r.duration, o.max_duration_s) << where();
    EXPECT_NEAR(r.cost, m.J, 1e-9 * m.J) << where();
    ++tally.at_t_max;
    return;
  }
  ASSERT_EQ(r.status, SteerStatus::kOk) << where();
  EXPECT_NEAR(r.cost, m.J, 1e-9 * m.J) << where();
  if (std::abs(r.duration - m.T) <= 1e-6 * m.T) {
    ++tally.ok;
    return;
  }
  for (const auto& [t, f] : m.local_minima) {
    if (std::abs(r.duration - t) <= 1e-6 * t && f <= m.J * (1.0 + 1e-12)) {
      ++tally.ties;
      return;
    }
  }
  ADD_FAILURE() << "tau* is not the global minimiser: " << where();
}

TEST(SteerOptimality, TauStarIsTheGlobalMinimiserOnRandomPairs) {
  // 10,000 pairs per variant, default ρ = 50 and T_max = 100 s.
  const auto pairs = test::randomPairs(101, test::sampleCount(10000));
  for (const BoundaryVariant v : test::kAllVariants) {
    SteerOptions o;
    o.variant = v;
    Tally tally;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      compareWithOracle(pairs[i], o, i, tally);
      if (HasFailure()) return;
    }
    std::printf("[ info ] %s: %d exact, %d ties, %d at T_max; %d with several local minima\n", test::variantName(v),
                tally.ok, tally.ties, tally.at_t_max, tally.several_minima);
    EXPECT_EQ(tally.ok + tally.ties + tally.at_t_max, static_cast<int>(pairs.size()));
    EXPECT_LE(tally.ties, 10);
  }
}

TEST(SteerOptimality, RandomRhoAndShortHorizons) {
  // ρ from 0.5 to 5000 and T_max from 1 s to 32 s: many pairs whose optimum lies beyond T_max
  // (kNoRootInRange, τ = T_max) and many whose J has several local minima in range.
  std::mt19937_64 rng(202);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto pairs = test::randomPairs(203, test::sampleCount(3000));
  for (const BoundaryVariant v : test::kAllVariants) {
    Tally tally;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      SteerOptions o;
      o.variant = v;
      o.rho = 0.5 * std::pow(10.0, 4.0 * u(rng));
      o.max_duration_s = std::pow(10.0, 1.5 * u(rng));
      compareWithOracle(pairs[i], o, i, tally);
      if (HasFailure()) return;
    }
    std::printf("[ info ] %s: %d exact, %d ties, %d at T_max; %d with several local minima\n", test::variantName(v),
                tally.ok, tally.ties, tally.at_t_max, tally.several_minima);
    EXPECT_GT(tally.at_t_max, static_cast<int>(test::sampleCount(100)));  // the end-point case is exercised
    EXPECT_GT(tally.ok, static_cast<int>(test::sampleCount(1000)));
  }
}

TEST(SteerOptimality, PairsWithSeveralLocalMinima) {
  // J with two or more local minima (short distances, high accelerations) is rare in the 30 m
  // box; draw from such a distribution and keep the pairs where the oracle sees several minima,
  // so the choice between minima (and the fall-back isolation path) is tested on hundreds.
  std::mt19937_64 rng(205);
  const int wanted = static_cast<int>(test::sampleCount(300));
  int kept = 0, tries = 0;
  Tally tally;
  while (kept < wanted && tries < 60000) {
    ++tries;
    test::StatePair q;
    q.from = test::randomState(rng, 3.0, 2.0, 15.0);
    q.to = test::randomState(rng, 3.0, 2.0, 15.0);
    SteerOptions o;
    o.variant = test::kAllVariants[tries % 3];
    const OracleMinimum m = oracleMinimize(q.from, q.to, o.rho, o.max_duration_s, o.variant);
    if (m.local_minima.size() < 2) continue;
    ++kept;
    compareWithOracle(q, o, static_cast<std::size_t>(tries), tally);
    if (HasFailure()) return;
  }
  std::printf("[ info ] %d pairs with several local minima (of %d drawn): %d exact, %d ties\n", kept, tries, tally.ok,
              tally.ties);
  EXPECT_EQ(kept, wanted);
  EXPECT_LE(tally.ties, 3);
}

TEST(SteerOptimality, CloseAndSlowPairs) {
  // Short hops (1 mm .. 1 m) at low speed: small τ*, the scale where a root finder with an absolute
  // tolerance would lose accuracy.
  std::mt19937_64 rng(204);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Tally tally;
  for (std::size_t i = 0; i < test::sampleCount(2000); ++i) {
    const double scale = std::pow(10.0, -3.0 * u(rng));
    test::StatePair q;
    q.from = test::randomState(rng, 30.0, 7.0 * scale, 5.0 * scale);
    q.to = q.from;
    q.to.p += test::uniformInBall(rng, scale);
    q.to.v = test::uniformInBall(rng, 7.0 * scale);
    q.to.a = test::uniformInBall(rng, 5.0 * scale);
    SteerOptions o;
    o.variant = test::kAllVariants[i % 3];
    compareWithOracle(q, o, i, tally);
    if (HasFailure()) return;
  }
  EXPECT_LE(tally.ties, 5);
}

}  // namespace
}  // namespace ompl_kino_ro::dynamics
