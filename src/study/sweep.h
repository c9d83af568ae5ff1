// Parameter sweeps: every point of a SweepSpec analysed (trim, response, Floquet) in
// parallel. Each point is computed and labelled alone (labels by continuation from the
// clean modes, solve/mode_continuation.h), so a point of a sweep gets the labels
// `analyze` gives it and results do not depend on the number of threads; MAC tracking
// along mu, afterwards in mu order, only cross-checks the labels.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "analysis/analysis.h"
#include "analysis/case.h"
#include "fem/structure.h"
#include "io/case_reader.h"
#include "io/sweep_spec.h"

namespace rotoraero {

struct SweepPointResult {
  SweepPoint point;
  Case input;             // the case of the point (overrides applied)
  AnalysisResult result;  // result.ok() false: failure says why
  double seconds = 0.0;   // wall time of the point's analysis
};

// The cross-check of SweepOptions::track: a labelled mode of `r` whose eigenvector
// matches a mode of `previous` (the preceding point of its line) carrying another label
// with MAC >= 0.9, better by 0.2 than the mode of its own label, is flagged (ambiguous,
// note naming both). Labels are not changed.
void CrossCheckLabels(const AnalysisResult& previous, AnalysisResult* r);

struct SweepOptions {
  int jobs = 0;  // threads; 0: all cores (std::thread::hardware_concurrency)
  // Cross-check each point's labels by MAC tracking from the previous converged point of
  // its line (mu ascending): a disagreement is flagged (ambiguous, with a note).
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

// The steps of RunSweep, for a sweep whose points are evaluated elsewhere (the Python
// package's Dask sweep, python/rotoraero/_sweep.py): PrepareSweep, then EvaluateSweepPoint
// for each point (on any machine: the point's case travels as a CaseSource), then
// CrossCheckSweep. The result equals RunSweep's, timing fields aside.

// Every point of `spec` with its case loaded (so validated), nothing computed; throws
// InputError as RunSweep.
SweepResult PrepareSweep(const std::function<Case(const std::vector<std::string>&)>& load,
                         const SweepSpec& spec);

// The elastic blade's structure for the points of one line, or std::nullopt (rigid flap;
// or it failed: *error says why, "structure: ...").
std::optional<Structure> BuildSweepStructure(const Case& c, std::string* error);

// Analyses p->input at its flight.mu into p->result and p->seconds. `structure` is the
// line's (BuildSweepStructure); if it is null an elastic point fails with
// `structure_error`. Never throws: an exception of the analysis makes a failed point.
void EvaluateSweepPoint(SweepPointResult* p, const Structure* structure,
                        const std::string& structure_error, int tip_points = 73);

// SweepOptions::track: each point's labels cross-checked against the previous converged
// point of its line (CrossCheckLabels).
void CrossCheckSweep(const SweepSpec& spec, SweepResult* r);

// A case as data rather than a path, as a distributed sweep sends it to its workers: the
// text of the case file, the path that names it in messages (its stem is the default case
// name) and the --set overrides. A case file reads no other file, so this is all of it.
struct CaseSource {
  std::string text;
  std::string path;
  std::vector<std::string> sets;
};

// Reads `path` into a CaseSource; the case (with `sets`) is loaded and validated first,
// with LoadCase's errors, and returned in *base if given.
CaseSource ReadCaseSource(const std::string& path, const std::vector<std::string>& sets,
                          Case* base = nullptr);

// The case of a sweep point: the source's text with its sets and then the point's
// `overrides`, checked by `check`. An InputError caused at a point names it
// ("... (sweep point: flight.mu=0.3, blade.x_I=-0.05)").
Case LoadSweepPointCase(const CaseSource& source, const std::vector<std::string>& overrides,
                        const CaseCheck& check = nullptr);

// Runs fn(0), ..., fn(n-1) on `jobs` threads (jobs <= 1: on the caller's thread), the
// indices handed out in increasing order. The first exception (lowest index) is
// rethrown after every thread has stopped; later indices still run.
void ParallelFor(int n, int jobs, const std::function<void(int)>& fn);

// `jobs`, or the number of cores if jobs <= 0 (at least 1).
int ResolveJobs(int jobs);

}  // namespace rotoraero
