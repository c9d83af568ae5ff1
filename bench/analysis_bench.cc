// One complete analysis (trim, modes at the trimmed collective, quasilinearization to
// convergence, Floquet, labels) of the stiff in-plane baseline at mu = 0.3 with 6 coupled
// modes; issue target: median under 20 ms. `with_structure` also solves the stiffnesses
// from the target frequencies (done once per blade in a sweep).
#include <benchmark/benchmark.h>

#include "analysis/analysis.h"
#include "io/case_reader.h"

namespace rotoraero {
namespace {

Case Stiff() {
  return LoadCase(std::string(ROTORAERO_SOURCE_DIR) + "/cases/stiff-inplane.toml",
                  {"solution.modes=6"});  // the paper's basis (the default is 12: basis_bench)
}

void BM_Analyze(benchmark::State& state) {
  Case c = Stiff();
  c.solution.samples = static_cast<int>(state.range(0));
  Structure s = BuildStructure(c);
  for (auto _ : state) {
    AnalysisResult r = Analyze(c, s, 0.3);
    if (!r.ok()) state.SkipWithError(r.failure.c_str());
    benchmark::DoNotOptimize(r.modes.data());
  }
}
BENCHMARK(BM_Analyze)->Arg(64)->Arg(32)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_AnalyzeWithStructure(benchmark::State& state) {
  Case c = Stiff();
  for (auto _ : state) {
    Structure s = BuildStructure(c);
    AnalysisResult r = Analyze(c, s, 0.3);
    benchmark::DoNotOptimize(r.modes.data());
  }
}
BENCHMARK(BM_AnalyzeWithStructure)->Unit(benchmark::kMillisecond);

void BM_BuildStructure(benchmark::State& state) {
  Case c = Stiff();
  for (auto _ : state) benchmark::DoNotOptimize(BuildStructure(c).mesh.num_dofs());
}
BENCHMARK(BM_BuildStructure)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rotoraero
