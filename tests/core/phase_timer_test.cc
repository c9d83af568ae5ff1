// Exclusive CPU-time accounting by phase (Celi & Friedmann Fig. 2).
#include "core/phase_timer.h"

#include <gtest/gtest.h>

#include <chrono>

namespace rotoraero {
namespace {

using Clock = std::chrono::steady_clock;

// Busy-waits at least `ms` milliseconds.
void Spin(double ms) {
  const auto t0 = Clock::now();
  while (std::chrono::duration<double, std::milli>(Clock::now() - t0).count() < ms) {
  }
}

TEST(PhaseTimerTest, NestedPhasesAreChargedExclusively) {
  const auto t0 = Clock::now();
  PhaseTimes t;
  {
    PhaseProfiler profiler;
    EXPECT_EQ(PhaseProfiler::Current(), &profiler);
    {
      PhaseScope solver(Phase::kSolver);
      Spin(3);
      {
        PhaseScope aero(Phase::kAerodynamic);
        Spin(2);
      }
      Spin(1);
    }
    t = profiler.times();
  }
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  EXPECT_EQ(PhaseProfiler::Current(), nullptr);
  EXPECT_GE(t[Phase::kSolver], 0.004);  // 3 + 1 ms, without the nested 2 ms
  EXPECT_GE(t[Phase::kAerodynamic], 0.002);
  EXPECT_LE(t.total(), wall);  // nothing counted twice
  EXPECT_EQ(t[Phase::kTrim], 0.0);
}

TEST(PhaseTimerTest, WithoutAProfilerScopesDoNothingAndProfilersNest) {
  EXPECT_EQ(PhaseProfiler::Current(), nullptr);
  { PhaseScope s(Phase::kTrim); }  // no profiler: no effect, no crash
  PhaseProfiler outer;
  {
    PhaseProfiler inner;
    EXPECT_EQ(PhaseProfiler::Current(), &inner);
    PhaseScope s(Phase::kTrim);
    Spin(1);
  }
  EXPECT_EQ(PhaseProfiler::Current(), &outer);
  EXPECT_EQ(outer.times()[Phase::kTrim], 0.0);  // the inner profiler took it
  PhaseTimes a, b;
  a.seconds[0] = 1;
  b.seconds[0] = 2;
  a += b;
  EXPECT_EQ(a.total(), 3.0);
  EXPECT_EQ(PhaseName(Phase::kStructural), "structural and inertia");
}

}  // namespace
}  // namespace rotoraero
