// One closed-form QP solve: the O(m) block-tridiagonal solver (SplineQP) against the dense
// reference formulation (A⁻¹ of 6m x 6m, R = MᵀQM, LLT of the reduced system; tests' oracle), same
// problems, same run. Each iteration assembles and solves from the problem data and writes the
// m pieces, as one iteration of the regional optimizer or the refiner does.
//
//   bench_optimization_qp --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <random>

#include "../../tests/optimization/dense_spline_qp.h"
#include "../../tests/optimization/random_problems.h"
#include "ompl_kino_ro/optimization/spline_qp.h"

namespace {

using ompl_kino_ro::optimization::SplineQP;

// A regional/back-end-like problem: m pieces of 0.3-1.5 s, one attracting point on every other piece.
SplineQP makeProblem(int m) {
  std::mt19937 rng(42u + static_cast<unsigned>(m));
  SplineQP qp;
  qp.reset(okr_test::randomReference(rng, m, 0.3, 1.5));
  for (int k = 0; k < m; k += 2) {
    const double T = qp.durations()[static_cast<std::size_t>(k)];
    qp.addAttractingPoint(
        {k, qp.referencePiece(k).position(0.5 * T) + Eigen::Vector3d(0.5, -0.3, 0.2), 0.3 * T, 0.7 * T});
  }
  return qp;
}

void BM_SplineQP(benchmark::State& state) {
  SplineQP qp = makeProblem(static_cast<int>(state.range(0)));
  std::vector<ompl_kino_ro::core::PolySegment> out;
  qp.solve();
  qp.pieces(out);  // warm the scratch: no allocation inside the loop
  for (auto _ : state) {
    benchmark::DoNotOptimize(qp.solve());
    qp.pieces(out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
}

void BM_DenseQP(benchmark::State& state) {
  const SplineQP qp = makeProblem(static_cast<int>(state.range(0)));
  const okr_test::DenseProblem problem = okr_test::DenseProblem::from(qp);
  for (auto _ : state) {
    const okr_test::DenseSplineQP<double> dense(problem);
    auto junctions = dense.solve();
    benchmark::DoNotOptimize(junctions.data());
    benchmark::ClobberMemory();
  }
}

BENCHMARK(BM_SplineQP)->Arg(2)->Arg(8)->Arg(32)->Arg(64)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DenseQP)->Arg(2)->Arg(8)->Arg(32)->Arg(64)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
