// The response trims (docs/theory.md, "Trim types"): one complete analysis of the stiff
// in-plane baseline under trim.type = "coupled" with the paper's 6 modes (the coupled
// points of `rotoraero paper`), at mu = 0, 0.3 (Args: 10 mu), for trim.jacobian and
// trim.differences. Counters: the trim's steps, residual (SolveTrim's) and Jacobian
// evaluations; the periodic responses and quasilinearization iterations of the whole
// analysis (the trim's responses and the reported one).
#include <benchmark/benchmark.h>

#include "analysis/analysis.h"
#include "io/case_reader.h"
#include "solve/quasilinearization.h"

namespace rotoraero {
namespace {

void BM_CoupledTrim(benchmark::State& state, const char* jacobian, const char* differences) {
  const Case c =
      LoadCase(std::string(ROTORAERO_SOURCE_DIR) + "/cases/stiff-inplane.toml",
               {"trim.type=coupled", "solution.modes=6", std::string("trim.jacobian=") + jacobian,
                std::string("trim.differences=") + differences});
  const Structure s = BuildStructure(c);
  const double mu = 0.1 * static_cast<double>(state.range(0));
  long iterations = 0, responses = 0;
  const ScopedIterationObserver count([&](const QuasilinearizationIteration& it) {
    ++iterations;
    responses += it.iteration == 0;
  });
  AnalysisResult r;
  for (auto _ : state) {
    r = Analyze(c, s, mu);
    if (!r.ok()) state.SkipWithError(r.failure.c_str());
  }
  const double runs = static_cast<double>(state.iterations());
  state.counters["residuals"] = r.trim.residual_evaluations;
  state.counters["jacobians"] = r.trim.jacobian_evaluations;
  state.counters["steps"] = r.trim.iterations;
  state.counters["ql_iterations"] = static_cast<double>(iterations) / runs;
  state.counters["responses"] = static_cast<double>(responses) / runs;
}
BENCHMARK_CAPTURE(BM_CoupledTrim, broyden, "broyden", "central")
    ->Arg(0)
    ->Arg(3)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);
BENCHMARK_CAPTURE(BM_CoupledTrim, broyden_forward, "broyden", "forward")
    ->Arg(0)
    ->Arg(3)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);
BENCHMARK_CAPTURE(BM_CoupledTrim, newton, "newton", "central")
    ->Arg(3)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);

}  // namespace
}  // namespace rotoraero
