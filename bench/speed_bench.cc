// The rows of issue 11's target table that run in-process (docs/solvers.md, "Speed"):
//  - BM_ElasticDefault: one complete analysis (trim, modes, quasilinearization, Floquet,
//    labels) of the stiff in-plane baseline at mu = 0.3 with the default basis (12 coupled
//    modes), by the propagator method (the default, arg 0) and the paper's Adams single
//    pass on the same table (arg 1); issue target <= 15 ms;
//  - BM_Nodal: the same in nodal coordinates at mu = 0 and 0.3; target <= 1 s;
//  - BM_RigidFlapSweep: 101 points of the rigid flapping blade, mu 0 to 0.5, one thread;
//    target <= 20 ms (arg 1: the Adams single pass).
// The whole-process and `paper` rows: scripts/bench-cli.sh.
#include <benchmark/benchmark.h>

#include "analysis/analysis.h"
#include "io/case_reader.h"
#include "study/sweep.h"

namespace rotoraero {
namespace {

std::string CasePath(const char* name) {
  return std::string(ROTORAERO_SOURCE_DIR) + "/cases/" + name + ".toml";
}

void BM_ElasticDefault(benchmark::State& state) {
  Case c = LoadCase(CasePath("stiff-inplane"), {});
  c.solution.method =
      state.range(0) == 0 ? SolutionMethod::kPropagator : SolutionMethod::kIntegrate;
  const Structure s = BuildStructure(c);
  for (auto _ : state) {
    AnalysisResult r = Analyze(c, s, 0.3);
    if (!r.ok()) state.SkipWithError(r.failure.c_str());
    benchmark::DoNotOptimize(r.modes.data());
  }
}
BENCHMARK(BM_ElasticDefault)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("integrate")
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

void BM_Nodal(benchmark::State& state) {
  Case c = LoadCase(CasePath("stiff-inplane"), {"solution.coordinates=nodal"});
  const Structure s = BuildStructure(c);
  const double mu = state.range(0) / 10.0;
  for (auto _ : state) {
    AnalysisResult r = Analyze(c, s, mu);
    if (!r.ok()) state.SkipWithError(r.failure.c_str());
    benchmark::DoNotOptimize(r.modes.data());
  }
}
BENCHMARK(BM_Nodal)
    ->Arg(0)
    ->Arg(3)
    ->ArgName("mu_x10")
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->Repetitions(3);

void BM_RigidFlapSweep(benchmark::State& state) {
  const std::string path = CasePath("rigid-flap");
  const std::string method = state.range(0) == 0 ? "propagator" : "integrate";
  auto load = [&](const std::vector<std::string>& o) {
    std::vector<std::string> sets = o;
    sets.push_back("solution.method=" + method);
    return LoadCase(path, sets);
  };
  const SweepSpec spec = ParseSweepSpec("0:0.5:0.005", {});
  for (auto _ : state) {
    SweepResult r = RunSweep(load, spec, {.jobs = 1});
    if (r.failed() > 0 || r.points.size() != 101) state.SkipWithError("a point failed");
    benchmark::DoNotOptimize(r.points.data());
  }
}
BENCHMARK(BM_RigidFlapSweep)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("integrate")
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

}  // namespace
}  // namespace rotoraero
