// Celi & Friedmann's single-pass Floquet algorithm (Eqs. 10-14) against the classic
// n-pass algorithm, on a 12-state periodic system (6 coupled oscillators with periodic
// stiffness and damping, tests/problems/textbook.h), with CVODE Adams and RK4.
#include <cmath>

#include <benchmark/benchmark.h>

#include "problems/textbook.h"
#include "solve/floquet.h"

namespace rotoraero {
namespace {

void BM_Floquet(benchmark::State& state, FloquetAlgorithm algorithm, Integrator method) {
  const CoupledOscillators system(6, 0.05);
  FloquetOptions options;
  options.algorithm = algorithm;
  options.ode.method = method;
  options.ode.tolerance = std::pow(10.0, -static_cast<double>(state.range(0)));
  options.ode.rk4_steps = 720;
  long evaluations = 0;
  for (auto _ : state) {
    const FloquetResult r = ComputeFloquet(
        [&](double psi, Eigen::MatrixXd* B) { system.Matrix(psi, B); }, system.size(), options);
    if (!r.converged()) state.SkipWithError(r.message.c_str());
    evaluations = r.rhs_evaluations;
    benchmark::DoNotOptimize(r.transition.data());
  }
  // B(psi) evaluations per transition matrix: what dominates for a real blade model.
  state.counters["B_evals"] = static_cast<double>(evaluations);
}

BENCHMARK_CAPTURE(BM_Floquet, SinglePassAdams, FloquetAlgorithm::kSinglePass, Integrator::kAdams)
    ->Arg(3)
    ->Arg(6)
    ->Arg(9)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Floquet, NPassAdams, FloquetAlgorithm::kNPass, Integrator::kAdams)
    ->Arg(3)
    ->Arg(6)
    ->Arg(9)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Floquet, SinglePassRk4, FloquetAlgorithm::kSinglePass, Integrator::kRk4)
    ->Arg(6)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Floquet, NPassRk4, FloquetAlgorithm::kNPass, Integrator::kRk4)
    ->Arg(6)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rotoraero
