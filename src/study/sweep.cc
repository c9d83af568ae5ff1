#include "study/sweep.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include <fmt/format.h>

#include "core/error.h"
#include "fem/structure.h"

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
    if (!match || match->label == m.label || match->label.empty() || best < 0.9 ||
        best < own + 0.2)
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

SweepResult RunSweep(const std::function<Case(const std::vector<std::string>&)>& load,
                     const SweepSpec& spec, const SweepOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  SweepResult out;
  out.jobs = ResolveJobs(options.jobs);
  std::vector<SweepPoint> points = spec.Points();
  const int n = static_cast<int>(points.size());
  out.points.resize(n);
  for (int i = 0; i < n; ++i) {
    out.points[i].point = points[i];
    out.points[i].input = load(points[i].Overrides());
  }

  if (options.on_start) options.on_start(n);

  // Lines of constant non-mu values: consecutive points (mu is innermost).
  const int per_line = spec.PointsPerLine();
  const int lines = (n + per_line - 1) / per_line;
  std::vector<std::optional<Structure>> structures(lines);
  std::vector<std::string> structure_errors(lines);
  ParallelFor(lines, out.jobs, [&](int l) {
    const Case& c = out.points[l * per_line].input;
    if (c.model.type != ModelType::kElasticBlade) return;
    try {
      structures[l].emplace(BuildStructure(c));
    } catch (const std::exception& e) {
      structure_errors[l] = std::string("structure: ") + e.what();
    }
  });

  ParallelFor(n, out.jobs, [&](int i) {
    SweepPointResult& p = out.points[i];
    const auto ti = std::chrono::steady_clock::now();
    const double mu = p.input.flight.mu;
    try {
      if (p.input.model.type == ModelType::kRigidFlap) {
        p.result = AnalyzeRigidFlap(p.input, mu);
      } else if (structures[i / per_line]) {
        p.result = Analyze(p.input, *structures[i / per_line], mu,
                           {.tip_points = options.tip_points});
      } else {
        p.result.mu = mu;
        p.result.failure = structure_errors[i / per_line];
      }
    } catch (const std::exception& e) {  // one point's failure: the others go on
      p.result = AnalysisResult{};
      p.result.mu = mu;
      p.result.failure = e.what();
    }
    p.seconds = Since(ti);
    if (options.on_point) options.on_point(p);
  });

  if (options.track) {
    for (int l = 0; l < lines; ++l) {
      const AnalysisResult* previous = nullptr;
      for (int i = l * per_line; i < std::min(n, (l + 1) * per_line); ++i) {
        AnalysisResult& r = out.points[i].result;
        if (!r.ok()) continue;
        if (previous) CrossCheckLabels(*previous, &r);
        previous = &r;
      }
    }
  }
  out.seconds = Since(t0);
  return out;
}

}  // namespace rotoraero
