// Parameter sweeps: every point of a SweepSpec analysed (trim, response, Floquet) in
// parallel, with the mode labels carried along each line of constant parameters so a
// curve against mu is one mode. Results do not depend on the number of threads: each
// point is computed alone, from the rigid blade, and the labels are tracked afterwards
// in mu order.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "blade/case.h"
#include "io/sweep_spec.h"
#include "solve/analysis.h"

namespace rotoraero {

struct SweepPointResult {
  SweepPoint point;
  Case input;             // the case of the point (overrides applied)
  AnalysisResult result;  // result.ok() false: failure says why
  double seconds = 0.0;   // wall time of the point's analysis
};

struct SweepOptions {
  int jobs = 0;  // threads; 0: all cores (std::thread::hardware_concurrency)
  // Label each point's exponents by MAC tracking from the previous converged point of
  // its line (mu ascending); false: every point labelled alone from its reference modes.
  bool track = true;
  int tip_points = 73;
  // Called once, with the number of points, after every case loaded and before any work.
  std::function<void(int)> on_start = nullptr;
  // Called once per point as it finishes, from the worker threads, in any order.
  std::function<void(const SweepPointResult&)> on_point = nullptr;
};

struct SweepResult {
  std::vector<SweepPointResult> points;  // in SweepSpec::Points() order
  int jobs = 1;                          // threads used
  double seconds = 0.0;                  // wall time
  int failed() const;
};

// The case of each point: `load(point.Overrides())`, e.g. LoadCase(path, sets + those).
// Every point's case is loaded (and so validated) before any work starts, so a bad
// value throws InputError with nothing computed. Points sharing their non-mu values
// share one Structure. A point whose structure, trim or response fails, or whose
// analysis throws, is kept as failed with its reason; the sweep goes on, and the
// finished points are kept.
SweepResult RunSweep(const std::function<Case(const std::vector<std::string>&)>& load,
                     const SweepSpec& spec, const SweepOptions& options = {});

// Runs fn(0), ..., fn(n-1) on `jobs` threads (jobs <= 1: on the caller's thread), the
// indices handed out in increasing order. The first exception (lowest index) is
// rethrown after every thread has stopped; later indices still run.
void ParallelFor(int n, int jobs, const std::function<void(int)>& fn);

// `jobs`, or the number of cores if jobs <= 0 (at least 1).
int ResolveJobs(int jobs);

}  // namespace rotoraero
