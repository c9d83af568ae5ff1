// Cost of labelling the exponents of a converged analysis by continuation
// (solve/mode_continuation.h), against the analysis itself (BM_Analyze in
// analysis_bench.cc): stiff in-plane, 6 coupled modes at mu = 0.3 (forward flight:
// both homotopies and the harmonic content), 2 uncoupled modes per dof at mu = 0.4
// (Table 1), and hover (constant coefficients: the first homotopy only).
#include <benchmark/benchmark.h>

#include "analysis/analysis.h"
#include "io/case_reader.h"

namespace rotoraero {
namespace {

void BM_LabelModes(benchmark::State& state) {
  Case c = LoadCase(std::string(ROTORAERO_SOURCE_DIR) + "/cases/stiff-inplane.toml");
  const double mu = state.range(0) / 10.0;
  if (state.range(1)) c.solution.basis = Basis::kUncoupled;
  Structure s = BuildStructure(c);
  const AnalysisResult r = Analyze(c, s, mu);
  if (!r.ok()) state.SkipWithError(r.failure.c_str());
  for (auto _ : state) {
    auto modes = LabelModes(r.response, r.reference);
    benchmark::DoNotOptimize(modes.data());
  }
}
BENCHMARK(BM_LabelModes)->Args({3, 0})->Args({4, 1})->Args({0, 0})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rotoraero
