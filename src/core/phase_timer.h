// CPU-time accounting by solution phase (Celi & Friedmann Fig. 2). A PhaseProfiler
// installed on a thread collects exclusive times: entering a phase charges the time
// since the last switch to the phase being left, so nested phases are not counted
// twice and the phases sum to the profiled wall time. Without a profiler on the
// thread a PhaseScope costs one thread-local load.
#pragma once

#include <array>
#include <chrono>
#include <string_view>

namespace rotoraero {

enum class Phase {
  kOther,        // outside every named phase: setup, output
  kTrim,         // propulsive trim
  kModes,        // modes and basis
  kStructural,   // structural and inertia terms of the blade operator (linear and nonlinear)
  kAerodynamic,  // section kinematics and aerodynamic loads
  kProjection,   // modal fields in, generalized forces out, Jacobian assembly
  kSolver,       // integrator, Floquet, quasilinearization bookkeeping
  kCount
};

// "trim", "modes", "structural and inertia", ...
std::string_view PhaseName(Phase p);

struct PhaseTimes {
  std::array<double, static_cast<int>(Phase::kCount)> seconds{};
  double operator[](Phase p) const { return seconds[static_cast<int>(p)]; }
  double total() const;
  PhaseTimes& operator+=(const PhaseTimes& o);
};

class PhaseProfiler {
 public:
  // Installs itself on the calling thread (the previous profiler, if any, is restored
  // by the destructor) in phase kOther.
  PhaseProfiler();
  ~PhaseProfiler();
  PhaseProfiler(const PhaseProfiler&) = delete;
  PhaseProfiler& operator=(const PhaseProfiler&) = delete;

  // Times so far, the current phase included up to now.
  PhaseTimes times() const;

  // The profiler of this thread, or nullptr.
  static PhaseProfiler* Current();
  // Charges the time since the last switch to the current phase and enters `p`;
  // returns the phase left.
  Phase Switch(Phase p);

 private:
  using Clock = std::chrono::steady_clock;
  PhaseTimes times_;
  Phase current_ = Phase::kOther;
  Clock::time_point last_;
  PhaseProfiler* previous_;
};

// Enters `p` for the scope's lifetime (no-op without a profiler).
class PhaseScope {
 public:
  explicit PhaseScope(Phase p) : profiler_(PhaseProfiler::Current()) {
    if (profiler_) left_ = profiler_->Switch(p);
  }
  ~PhaseScope() {
    if (profiler_) profiler_->Switch(left_);
  }
  PhaseScope(const PhaseScope&) = delete;
  PhaseScope& operator=(const PhaseScope&) = delete;

 private:
  PhaseProfiler* profiler_;
  Phase left_ = Phase::kOther;
};

}  // namespace rotoraero
