#include "study/sweep.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

#include <fmt/format.h>

#include "core/error.h"
#include "fem/structure.h"
#include "io/case_reader.h"

namespace rotoraero {

namespace {

double Since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

// The labels come from each point's own continuation (solve/mode_continuation.h), so a
// sweep and `analyze` agree. Tracking along mu is the cross-check: a labelled mode whose
// eigenvector matches (MAC >= 0.9, conjugates included) a mode of the previous point
// carrying another label, clearly better (by 0.2) than the mode carrying its own label,
// is flagged with both names.
void CrossCheckLabels(const AnalysisResult& previous, AnalysisResult* r) {
  for (IdentifiedMode& m : r->modes) {
    if (m.label.empty()) continue;
    double best = 0.0, own = 0.0;
    const IdentifiedMode* match = nullptr;
    for (const IdentifiedMode& p : previous.modes) {
      const double mac = std::max(Mac(p.eigenvector, m.eigenvector),
                                  Mac(p.eigenvector, m.eigenvector.conjugate()));
      if (p.label == m.label) own = std::max(own, mac);
      if (mac > best) {
        best = mac;
        match = &p;
      }
    }
    if (!match || match->label == m.label || match->label.empty() || best < 0.9 || best < own + 0.2)
      continue;
    m.ambiguous = true;
    m.note += (m.note.empty() ? "" : "; ") +
              fmt::format("tracking from mu = {:g} would call it '{}' (MAC {:.2f}, '{}' {:.2f})",
                          previous.mu, match->label, best, m.label, own);
  }
}

int SweepResult::failed() const {
  return static_cast<int>(std::count_if(points.begin(), points.end(),
                                        [](const SweepPointResult& p) { return !p.result.ok(); }));
}

int ResolveJobs(int jobs) {
  if (jobs > 0) return jobs;
  return std::max(1u, std::thread::hardware_concurrency());
}

void ParallelFor(int n, int jobs, const std::function<void(int)>& fn) {
  std::vector<std::exception_ptr> errors(std::max(n, 0));
  std::atomic<int> next{0};
  auto work = [&] {
    for (int i = next++; i < n; i = next++) {
      try {
        fn(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const int threads = std::min(std::max(jobs, 1), std::max(n, 1));
  if (threads <= 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(work);
    for (auto& t : pool) t.join();
  }
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

SweepResult PrepareSweep(const std::function<Case(const std::vector<std::string>&)>& load,
                         const SweepSpec& spec) {
  SweepResult out;
  std::vector<SweepPoint> points = spec.Points();
  const int n = static_cast<int>(points.size());
  out.points.resize(n);
  for (int i = 0; i < n; ++i) {
    out.points[i].point = points[i];
    out.points[i].input = load(points[i].Overrides());
  }
  return out;
}

std::optional<Structure> BuildSweepStructure(const Case& c, std::string* error) {
  if (c.model.type != ModelType::kElasticBlade) return std::nullopt;
  try {
    return BuildStructure(c);
  } catch (const std::exception& e) {
    *error = std::string("structure: ") + e.what();
    return std::nullopt;
  }
}

void EvaluateSweepPoint(SweepPointResult* p, const Structure* structure,
                        const std::string& structure_error, int tip_points) {
  const auto ti = std::chrono::steady_clock::now();
  const double mu = p->input.flight.mu;
  try {
    if (p->input.model.type == ModelType::kRigidFlap) {
      p->result = AnalyzeRigidFlap(p->input, mu);
    } else if (structure) {
      p->result = Analyze(p->input, *structure, mu, {.tip_points = tip_points});
    } else {
      p->result = AnalysisResult{};
      p->result.mu = mu;
      p->result.failure = structure_error;
    }
  } catch (const std::exception& e) {  // one point's failure: the others go on
    p->result = AnalysisResult{};
    p->result.mu = mu;
    p->result.failure = e.what();
  }
  p->seconds = Since(ti);
}

void CrossCheckSweep(const SweepSpec& spec, SweepResult* r) {
  const int n = static_cast<int>(r->points.size());
  const int per_line = spec.PointsPerLine();
  for (int first = 0; first < n; first += per_line) {
    const AnalysisResult* previous = nullptr;
    for (int i = first; i < std::min(n, first + per_line); ++i) {
      AnalysisResult& a = r->points[i].result;
      if (!a.ok()) continue;
      if (previous) CrossCheckLabels(*previous, &a);
      previous = &a;
    }
  }
}

SweepResult RunSweep(const std::function<Case(const std::vector<std::string>&)>& load,
                     const SweepSpec& spec, const SweepOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  SweepResult out = PrepareSweep(load, spec);
  out.jobs = ResolveJobs(options.jobs);
  const int n = static_cast<int>(out.points.size());

  if (options.on_start) options.on_start(n);

  // Lines of constant non-mu values: consecutive points (mu is innermost).
  const int per_line = spec.PointsPerLine();
  const int lines = (n + per_line - 1) / per_line;
  std::vector<std::optional<Structure>> structures(lines);
  std::vector<std::string> structure_errors(lines);
  ParallelFor(lines, out.jobs, [&](int l) {
    structures[l] = BuildSweepStructure(out.points[l * per_line].input, &structure_errors[l]);
  });

  ParallelFor(n, out.jobs, [&](int i) {
    const int l = i / per_line;
    EvaluateSweepPoint(&out.points[i], structures[l] ? &*structures[l] : nullptr,
                       structure_errors[l], options.tip_points);
    if (options.on_point) options.on_point(out.points[i]);
  });

  if (options.track) CrossCheckSweep(spec, &out);
  out.seconds = Since(t0);
  return out;
}

CaseSource ReadCaseSource(const std::string& path, const std::vector<std::string>& sets,
                          Case* base) {
  Case c = LoadCase(path, sets);  // LoadCase's errors for a missing or bad file
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw InputError(path, "", "cannot read the case file");
  if (base) *base = std::move(c);
  return {text.str(), path, sets};
}

Case LoadSweepPointCase(const CaseSource& source, const std::vector<std::string>& overrides,
                        const CaseCheck& check) {
  std::vector<std::string> sets = source.sets;
  sets.insert(sets.end(), overrides.begin(), overrides.end());
  try {
    return ParseCase(source.text, source.path, sets, check);
  } catch (const InputError& e) {
    std::string point;
    for (const auto& o : overrides) point += (point.empty() ? "" : ", ") + o;
    if (point.empty()) throw;
    throw InputError(e.where(), e.key(), e.message() + " (sweep point: " + point + ")");
  }
}

}  // namespace rotoraero
