// Micro benchmarks of the simulator: one plant step (RK4, 1 kHz), one attitude loop + mixer, one
// position loop, the flatness map, a whole flight of a 10 m rest-to-rest quintic in 4 s (+1 s settle),
// and a 20 s flight at the paper's limits (the slalom of tests/sim/reference_trajectories.h), whose
// `realtime` counter is simulated seconds per wall-clock second (real time, not CPU time).
//
//   bench_sim_flight --benchmark_filter=Fly20s --benchmark_repetitions=5 --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include "../../tests/sim/reference_trajectories.h"
#include "ompl_kino_ro/sim/differential_flatness.h"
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

void BM_FlatStateWithSnap(benchmark::State& state) {
  sim::FlatOutputs f;
  f.acceleration = Eigen::Vector3d(2, 1, 0);
  f.jerk = Eigen::Vector3d(0, 3, 1);
  f.snap = Eigen::Vector3d(5, -4, 2);
  f.yaw_rad = 0.3;
  f.yaw_rate_radps = 0.5;
  f.yaw_acceleration_radps2 = -1.0;
  for (auto _ : state) benchmark::DoNotOptimize(sim::flatState(f, 0.98, 9.81));
}
BENCHMARK(BM_FlatStateWithSnap);

/// A 20 s flight (3 s ramp, 14 s slalom at 7 / 5 / 15, 3 s ramp) plus the 1 s settle, with the
/// 200 Hz log. Arg 0: the default controller; 1: the same in a 3 m/s wind with 1 m/s gusts and 1 cm
/// of position noise; 2: the authors' controller.
void BM_Fly20sAtThePapersLimits(benchmark::State& state) {
  const core::PiecewiseTrajectory ref = sim::test::slalom(14.0);
  sim::SimOptions o;
  if (state.range(0) == 1) {
    o.environment.wind_velocity_mps = Eigen::Vector3d(3, 0, 0);
    o.gusts.std_mps = 1.0;
    o.position_noise_std_m = 0.01;
  } else if (state.range(0) == 2) {
    o.gains = sim::Se3Gains::authors();
  }
  double simulated_s = 0.0;
  for (auto _ : state) {
    const sim::FlightResult r = sim::fly(ref, o);
    simulated_s += r.metrics.sim_time_s;
    benchmark::DoNotOptimize(r.metrics.rms_tracking_error_m);
  }
  state.counters["realtime"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Fly20sAtThePapersLimits)->Arg(0)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
