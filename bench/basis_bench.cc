// Cost of one complete analysis (trim, modes, quasilinearization, Floquet, labels) of the
// stiff in-plane baseline at mu = 0.5 against the size of the coupled basis: the time
// column of the basis convergence table (docs/user-guide.md, "Basis convergence").
#include <benchmark/benchmark.h>

#include <string>

#include "analysis/analysis.h"
#include "io/case_reader.h"

namespace rotoraero {
namespace {

void BM_AnalysisByBasis(benchmark::State& state) {
  const Case c = LoadCase(std::string(ROTORAERO_SOURCE_DIR) + "/cases/stiff-inplane.toml",
                          {"solution.modes=" + std::to_string(state.range(0))});
  const Structure s = BuildStructure(c);
  for (auto _ : state) {
    AnalysisResult r = Analyze(c, s, 0.5);
    if (!r.ok()) state.SkipWithError(r.failure.c_str());
    benchmark::DoNotOptimize(r.modes.data());
  }
}
BENCHMARK(BM_AnalysisByBasis)
    ->DenseRange(6, 12, 3)
    ->ArgName("modes")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

}  // namespace
}  // namespace rotoraero
