// Sweep throughput (points per second) at 1 and 2 threads: the stiff in-plane baseline,
// x_I = -0.05, 0, 0.05 and mu = 0, 0.1, ..., 0.5 (18 complete analyses, three
// structures), as `rotoraero sweep` runs it. Reported as the `points_per_s` counter.
#include <benchmark/benchmark.h>

#include "io/case_reader.h"
#include "study/sweep.h"

namespace rotoraero {
namespace {

void BM_Sweep(benchmark::State& state) {
  const std::string path = std::string(ROTORAERO_SOURCE_DIR) + "/cases/stiff-inplane.toml";
  auto load = [&](const std::vector<std::string>& o) { return LoadCase(path, o); };
  SweepSpec spec = ParseSweepSpec("0:0.5:0.1", {"blade.x_I=-0.05,0,0.05"});
  const int jobs = static_cast<int>(state.range(0));
  long points = 0;
  for (auto _ : state) {
    SweepResult r = RunSweep(load, spec, {.jobs = jobs});
    if (r.failed() > 0) state.SkipWithError("a point failed");
    points += static_cast<long>(r.points.size());
  }
  state.counters["points_per_s"] =
      benchmark::Counter(static_cast<double>(points), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Sweep)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->MinTime(5.0);

}  // namespace
}  // namespace rotoraero
