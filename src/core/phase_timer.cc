#include "core/phase_timer.h"

namespace rotoraero {

namespace {
thread_local PhaseProfiler* t_profiler = nullptr;
}  // namespace

std::string_view PhaseName(Phase p) {
  switch (p) {
    case Phase::kOther:
      return "other";
    case Phase::kTrim:
      return "trim";
    case Phase::kModes:
      return "modes";
    case Phase::kStructural:
      return "structural and inertia";
    case Phase::kAerodynamic:
      return "aerodynamic";
    case Phase::kProjection:
      return "modal projection";
    case Phase::kSolver:
      return "ODE and Floquet";
    case Phase::kCount:
      break;
  }
  return "?";
}

double PhaseTimes::total() const {
  double t = 0.0;
  for (double s : seconds) t += s;
  return t;
}

PhaseTimes& PhaseTimes::operator+=(const PhaseTimes& o) {
  for (std::size_t i = 0; i < seconds.size(); ++i) seconds[i] += o.seconds[i];
  return *this;
}

PhaseProfiler::PhaseProfiler() : last_(Clock::now()), previous_(t_profiler) { t_profiler = this; }

PhaseProfiler::~PhaseProfiler() { t_profiler = previous_; }

PhaseProfiler* PhaseProfiler::Current() { return t_profiler; }

Phase PhaseProfiler::Switch(Phase p) {
  const auto now = Clock::now();
  times_.seconds[static_cast<int>(current_)] += std::chrono::duration<double>(now - last_).count();
  last_ = now;
  const Phase left = current_;
  current_ = p;
  return left;
}

PhaseTimes PhaseProfiler::times() const {
  PhaseTimes t = times_;
  t.seconds[static_cast<int>(current_)] +=
      std::chrono::duration<double>(Clock::now() - last_).count();
  return t;
}

}  // namespace rotoraero
