// Micro benchmarks of the simulator: one plant step (RK4, 1 kHz), one attitude loop + mixer, one
// position loop, and a whole flight of a 10 m rest-to-rest quintic in 4 s (+1 s settle).
#include <benchmark/benchmark.h>

#include "ompl_kino_ro/sim/simulator.h"

namespace {

using namespace ompl_kino_ro;

core::PiecewiseTrajectory straightQuintic() {
  // x(t) = 10 (10 s³ − 15 s⁴ + 6 s⁵), s = t / 4: rest to rest, 10 m in 4 s.
  core::PolySegment s;
  s.duration = 4.0;
  s.coeffs(0, 3) = 100.0 / 64.0;
  s.coeffs(0, 4) = -150.0 / 256.0;
  s.coeffs(0, 5) = 60.0 / 1024.0;
  s.coeffs(2, 0) = 1.0;
  return core::PiecewiseTrajectory({s});
}

void BM_Rk4Step(benchmark::State& state) {
  const sim::QuadrotorParams p;
  sim::QuadrotorState x = sim::QuadrotorState::hover({0, 0, 1}, 0.0, p);
  x.body_rate = Eigen::Vector3d(0.1, -0.2, 0.05);
  const Eigen::Vector4d cmd(16000, 16500, 16200, 16400);
  for (auto _ : state) {
    x = sim::rk4Step(x, cmd, 1e-3, p, {});
    benchmark::DoNotOptimize(x);
  }
}
BENCHMARK(BM_Rk4Step);

void BM_AttitudeLoop(benchmark::State& state) {
  const sim::QuadrotorParams p;
  const sim::Se3Controller c(p, {});
  sim::FlatReference ref;
  ref.acceleration = Eigen::Vector3d(2, 1, 0);
  ref.jerk = Eigen::Vector3d(0, 3, 1);
  const sim::AttitudeCommand cmd = c.positionLoop(ref, {0.01, 0, 0}, {0, 0.02, 0});
  const Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  for (auto _ : state) benchmark::DoNotOptimize(c.attitudeLoop(cmd, r, Eigen::Vector3d(0.1, 0, 0)));
}
BENCHMARK(BM_AttitudeLoop);

void BM_PositionLoop(benchmark::State& state) {
  const sim::Se3Controller c(sim::QuadrotorParams{}, {});
  sim::FlatReference ref;
  ref.acceleration = Eigen::Vector3d(2, 1, 0);
  ref.jerk = Eigen::Vector3d(0, 3, 1);
  for (auto _ : state) benchmark::DoNotOptimize(c.positionLoop(ref, {0.01, 0, 0}, {0, 0.02, 0}));
}
BENCHMARK(BM_PositionLoop);

void BM_FlyStraightQuintic(benchmark::State& state) {
  const core::PiecewiseTrajectory ref = straightQuintic();
  sim::SimOptions o;
  o.log_rate_hz = static_cast<double>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(sim::fly(ref, o).metrics.rms_tracking_error_m);
}
BENCHMARK(BM_FlyStraightQuintic)->Arg(0)->Arg(200)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
