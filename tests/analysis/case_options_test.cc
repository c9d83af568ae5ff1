// The analysis-level options of a case (analysis/case.h): the solver and model options
// they give, and their defaults, which are the solvers' and models' own (one default
// for the library and the case files).
#include "analysis/case.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace rotoraero {
namespace {

TEST(CaseOptionsTest, DefaultsAreTheSolversAndModels) {
  const Case c;
  const QuasilinearizationOptions ql;
  const QuasilinearizationOptions from = QuasilinearizationOptionsFrom(c.solution);
  EXPECT_EQ(from.ode.method, ql.ode.method);
  EXPECT_EQ(from.ode.tolerance, ql.ode.tolerance);
  EXPECT_EQ(from.ode.rk4_steps, ql.ode.rk4_steps);
  EXPECT_EQ(from.floquet, ql.floquet);
  EXPECT_EQ(from.tolerance, ql.tolerance);
  EXPECT_EQ(from.max_iterations, ql.max_iterations);
  EXPECT_EQ(from.samples, ql.samples);
  EXPECT_EQ(from.method, ql.method);
  EXPECT_EQ(from.predictive_stop, ql.predictive_stop);
  // The validated values of the case files (docs/case-file.md).
  EXPECT_EQ(ql.ode.tolerance, 1e-10);
  EXPECT_EQ(ql.samples, 64);
  EXPECT_EQ(ql.tolerance, 1e-5);
  EXPECT_EQ(ql.method, SolutionMethod::kPropagator);

  const BasisOptions basis = BasisOptionsFrom(c.solution), b0;
  EXPECT_EQ(basis.basis, b0.basis);
  EXPECT_EQ(basis.modes, b0.modes);
  EXPECT_EQ(basis.modes_per_dof, b0.modes_per_dof);
  EXPECT_EQ(basis.coordinates, b0.coordinates);
  const BladeSystemOptions system = SystemOptionsFrom(c.solution), s0;
  EXPECT_EQ(system.jacobian, s0.jacobian);
  EXPECT_EQ(system.fd_step, s0.fd_step);
  const TrimSolverOptions trim = TrimSolverOptionsFrom(c.trim), t0;
  EXPECT_EQ(trim.tolerance, t0.tolerance);
  EXPECT_EQ(trim.max_iterations, t0.max_iterations);
  EXPECT_EQ(c.aero.model, SectionModelType::kQuasiSteady);
}

TEST(CaseOptionsTest, QuasilinearizationOptionsFromSolutionOptions) {
  SolutionOptions s;
  s.integrator = Integrator::kRk4;
  s.tolerance = 1e-5;
  s.rk4_steps = 360;
  s.floquet = FloquetAlgorithm::kNPass;
  s.ql_tolerance = 1e-4;
  s.ql_max_iterations = 7;
  s.samples = 0;
  s.method = SolutionMethod::kIntegrate;
  const QuasilinearizationOptions o = QuasilinearizationOptionsFrom(s);
  EXPECT_EQ(o.ode.method, Integrator::kRk4);
  EXPECT_EQ(o.ode.tolerance, 1e-5);
  EXPECT_EQ(o.ode.rk4_steps, 360);
  EXPECT_EQ(o.floquet, FloquetAlgorithm::kNPass);
  EXPECT_EQ(o.tolerance, 1e-4);
  EXPECT_EQ(o.max_iterations, 7);
  EXPECT_EQ(o.samples, 0);
  EXPECT_EQ(o.method, SolutionMethod::kIntegrate);
  EXPECT_FALSE(o.predictive_stop);
  QuasilinearizationOptions bad = o;
  bad.max_iterations = 0;
  EXPECT_THROW(bad.Validate(), UsageError);
}

// jump_samples not given: 128 for modal bases (issue 11's 1e-6), `samples` for the nodal
// model (its 2e-3 check); given: that value in both coordinates.
TEST(CaseOptionsTest, JumpSamplesDefaultPerCoordinates) {
  SolutionOptions s;
  EXPECT_FALSE(s.jump_samples.has_value());
  EXPECT_EQ(QuasilinearizationOptionsFrom(s).jump_samples, 128);
  EXPECT_EQ(QuasilinearizationOptionsFrom(s).jump_samples,
            QuasilinearizationOptions{}.jump_samples);
  s.coordinates = Coordinates::kNodal;
  EXPECT_EQ(QuasilinearizationOptionsFrom(s).jump_samples, 0);
  s.jump_samples = 256;
  EXPECT_EQ(QuasilinearizationOptionsFrom(s).jump_samples, 256);
  s.coordinates = Coordinates::kModal;
  s.jump_samples = 0;
  EXPECT_EQ(QuasilinearizationOptionsFrom(s).jump_samples, 0);
}

// solution.start: "auto" is the plain-table start in modal coordinates and the rigid
// start in nodal ones; "rigid" and "plain-table" hold in both.
TEST(CaseOptionsTest, StartPerCoordinates) {
  SolutionOptions s;
  EXPECT_EQ(s.start, ResponseStart::kAuto);
  EXPECT_EQ(QuasilinearizationOptionsFrom(s).plain_start, kPlainStartChange);
  s.coordinates = Coordinates::kNodal;
  EXPECT_EQ(QuasilinearizationOptionsFrom(s).plain_start, 0.0);
  s.start = ResponseStart::kPlainTable;
  EXPECT_EQ(QuasilinearizationOptionsFrom(s).plain_start, kPlainStartChange);
  s.coordinates = Coordinates::kModal;
  s.start = ResponseStart::kRigid;
  EXPECT_EQ(QuasilinearizationOptionsFrom(s).plain_start, 0.0);
  EXPECT_EQ(QuasilinearizationOptions{}.plain_start, 0.0);
}

TEST(CaseOptionsTest, RigidFlapParametersOfTheCase) {
  Case c;
  c.model.lock_number = 7.0;
  c.model.flap_frequency = 1.04;
  c.flight.mu = 0.25;
  const RigidFlapParameters p = RigidFlapParametersOf(c, {.theta0 = 0.12, .inflow = 0.03});
  EXPECT_EQ(p.lock_number, 7.0);
  EXPECT_EQ(p.flap_frequency, 1.04);
  EXPECT_EQ(p.mu, 0.25);
  EXPECT_EQ(p.theta0, 0.12);
  EXPECT_EQ(p.inflow, 0.03);
}

}  // namespace
}  // namespace rotoraero
