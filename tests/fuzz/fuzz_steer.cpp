// Fuzz target: the steer and the limit checks fed arbitrary doubles (NaN, inf, huge, denormal).
//
// Promises checked (bvp_steer.h, derivative_limits.h, time_enlargement.h):
// - steer() and steerCost() always return a status: kInvalidInput for a non-finite state, ρ or
//   T_max, or ρ, T_max <= 0; kOk with 0 < τ* <= T_max and a finite cost; kNoRootInRange with
//   τ* = T_max and a finite cost; the same status and duration from both.
// - withinLimits(), maxDerivativeNorm() and steerWithinLimits() return (or throw
//   std::invalid_argument only for a negative or NaN duration or limit), and on well-scaled
//   segments withinLimits() agrees with the exact maxima.
// A hang (the root finders looping on inf or denormal coefficients) is caught by libFuzzer's
// -timeout (scripts/fuzz).
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "fuzz_support.h"
#include "ompl_kino_ro/dynamics/bvp_steer.h"
#include "ompl_kino_ro/dynamics/derivative_limits.h"
#include "ompl_kino_ro/dynamics/time_enlargement.h"

namespace {

namespace dyn = ompl_kino_ro::dynamics;
namespace core = ompl_kino_ro::core;
using okr_fuzz::check;

/// Reads doubles from the input: a mode byte picks raw bits, a small multiple of 1/64, a special
/// value or a widened float, so that both structured and pathological values are reachable.
class DoubleReader {
 public:
  DoubleReader(const std::uint8_t* data, std::size_t size) : p_(data), end_(data + size) {}

  std::uint8_t byte() { return p_ < end_ ? *p_++ : 0; }

  double next() {
    switch (byte() % 4) {
      case 0: {
        std::uint64_t bits = 0;
        take(&bits, sizeof bits);
        double v;
        std::memcpy(&v, &bits, sizeof v);
        return v;
      }
      case 1: {
        std::int16_t i = 0;
        take(&i, sizeof i);
        return i / 64.0;
      }
      case 2: {
        constexpr double kInf = std::numeric_limits<double>::infinity();
        static const double kSpecial[] = {0.0,
                                          -0.0,
                                          kInf,
                                          -kInf,
                                          std::numeric_limits<double>::quiet_NaN(),
                                          std::numeric_limits<double>::max(),
                                          -std::numeric_limits<double>::max(),
                                          std::numeric_limits<double>::min(),
                                          std::numeric_limits<double>::denorm_min(),
                                          -std::numeric_limits<double>::denorm_min(),
                                          std::numeric_limits<double>::epsilon(),
                                          1e150,
                                          -1e150,
                                          1e-150,
                                          1e300,
                                          1e-300};
        return kSpecial[byte() % (sizeof kSpecial / sizeof kSpecial[0])];
      }
      default: {
        float f = 0.0f;
        take(&f, sizeof f);
        return f;
      }
    }
  }

  Eigen::Vector3d vector() {
    const double x = next(), y = next();
    return {x, y, next()};
  }

 private:
  void take(void* out, std::size_t n) {
    const std::size_t k = std::min<std::size_t>(n, static_cast<std::size_t>(end_ - p_));
    std::memcpy(out, p_, k);
    p_ += k;
  }
  const std::uint8_t* p_;
  const std::uint8_t* end_;
};

bool validLimit(double l) { return l >= 0.0; }
bool validLimits(const dyn::DynamicLimits& l) {
  return validLimit(l.v_max) && validLimit(l.a_max) && validLimit(l.j_max);
}

/// Calls f; an std::invalid_argument is allowed only when `may_reject`; anything else escaping
/// is a finding.
template <typename F>
void expectReturnOrReject(bool may_reject, const char* what, F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    check(may_reject, std::string(what) + " rejected valid input: " + e.what());
  }
}

void checkSteer(const dyn::KinoState& from, const dyn::KinoState& to, const dyn::SteerOptions& o,
                const dyn::SteerResult& r) {
  const bool invalid = !from.isFinite() || !to.isFinite() || !std::isfinite(o.rho) || !(o.rho > 0.0) ||
                       !std::isfinite(o.max_duration_s) || !(o.max_duration_s > 0.0);
  if (invalid) check(r.status == dyn::SteerStatus::kInvalidInput, "invalid steer input not reported as such");
  switch (r.status) {
    case dyn::SteerStatus::kOk:
      check(r.duration > 0.0 && r.duration <= o.max_duration_s, "kOk duration outside (0, T_max]");
      check(std::isfinite(r.cost), "kOk with a non-finite cost");
      break;
    case dyn::SteerStatus::kNoRootInRange:
      check(r.duration == o.max_duration_s, "kNoRootInRange duration is not T_max");
      check(std::isfinite(r.cost), "kNoRootInRange with a non-finite cost");
      break;
    case dyn::SteerStatus::kIdenticalStates:
    case dyn::SteerStatus::kInvalidInput:
      check(r.duration == 0.0, "zero-duration status with a non-zero duration");
      break;
    default:
      okr_fuzz::violation("steer returned an unknown status");
  }
  const dyn::SteerResult c = dyn::steerCost(from, to, o);
  check(c.status == r.status && (c.duration == r.duration || (std::isnan(c.duration) && std::isnan(r.duration))),
        "steer and steerCost disagree");
}

/// withinLimits must agree with the exact maxima (derivative_limits.h), checked where rounding
/// cannot decide it: moderate coefficients and durations, and maxima not within 1e-6 of a limit.
void checkAgreement(const core::PolySegment& s, const dyn::DynamicLimits& l) {
  constexpr double kModerate = 1e3, kMinDuration_s = 1e-3, kMaxDuration_s = 1e2, kTieTolerance = 1e-6;
  if (!(s.coeffs.cwiseAbs().maxCoeff() <= kModerate) || !(s.duration >= kMinDuration_s) ||
      !(s.duration <= kMaxDuration_s))
    return;
  const double limit[3] = {l.v_max, l.a_max, l.j_max};
  bool expected = true;
  for (int k = 0; k < 3; ++k) {
    const double m = dyn::maxDerivativeNorm(s, k + 1);
    if (std::abs(m - limit[k]) <= kTieTolerance * std::max(1.0, limit[k])) return;  // a tie: either answer
    expected = expected && m <= limit[k];
  }
  check(dyn::withinLimits(s, l) == expected, "withinLimits disagrees with the exact maxima");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  DoubleReader in(data, size);
  dyn::SteerOptions o;
  o.variant = static_cast<dyn::BoundaryVariant>(in.byte() % 3);
  dyn::KinoState from, to;
  from.p = in.vector();
  from.v = in.vector();
  from.a = in.vector();
  to.p = in.vector();
  to.v = in.vector();
  to.a = in.vector();
  o.rho = in.next();
  o.max_duration_s = in.next();
  dyn::DynamicLimits limits;
  limits.v_max = in.next();
  limits.a_max = in.next();
  limits.j_max = in.next();
  dyn::TimeEnlargementOptions enlarge;
  enlarge.factor = in.next();
  enlarge.max_steps = in.byte() % 16;

  const dyn::SteerResult r = dyn::steer(from, to, o);
  checkSteer(from, to, o, r);
  const bool limits_ok = validLimits(limits);
  if (r.status == dyn::SteerStatus::kOk || r.status == dyn::SteerStatus::kNoRootInRange)
    expectReturnOrReject(!limits_ok, "withinLimits(steer segment)", [&] { dyn::withinLimits(r.segment, limits); });
  expectReturnOrReject(!limits_ok, "steerWithinLimits", [&] {
    bool feasible = false;
    dyn::steerWithinLimits(from, to, o, limits, enlarge, feasible);
  });

  // An arbitrary segment, as the limit checks receive it from the optimizers.
  core::PolySegment s;
  s.duration = in.next();
  for (int i = 0; i < 6; ++i) s.coeffs.col(i) = in.vector();
  const bool duration_ok = s.duration >= 0.0;
  for (int order = 1; order <= 3; ++order)
    expectReturnOrReject(!duration_ok, "maxDerivativeNorm", [&] { dyn::maxDerivativeNorm(s, order); });
  expectReturnOrReject(!duration_ok || !limits_ok, "withinLimits", [&] { dyn::withinLimits(s, limits); });
  if (duration_ok && limits_ok) checkAgreement(s, limits);
  return 0;
}
