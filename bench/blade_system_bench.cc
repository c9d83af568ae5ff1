// Cost of one evaluation of the blade's first-order system and of its Jacobians
// (6 coupled modes, stiff in-plane baseline, mu = 0.3; modal_ad_12: the default basis of
// 12 coupled modes, the Jacobian of every table sample of BM_ElasticDefault).
#include <benchmark/benchmark.h>

#include "io/case_reader.h"
#include "model/blade_system.h"

namespace rotoraero {
namespace {

struct Setup {
  Case c;
  Structure s;
  std::unique_ptr<BladeSystem> sys;
  Setup(Coordinates coords, JacobianMethod jac, int modes)
      : c(LoadCase(std::string(ROTORAERO_SOURCE_DIR) + "/cases/stiff-inplane.toml",
                   {"solution.modes=" + std::to_string(modes)})),
        s(BuildStructure(c)) {
    c.solution.coordinates = coords;
    BladeSystemOptions o;
    o.jacobian = jac;
    sys = MakeBladeSystem(
        c, s, {.theta0 = 0.14, .theta1c = 0.02, .theta1s = -0.06, .mu = 0.3, .lambda = 0.02}, o);
  }
};

void Evaluate(benchmark::State& state, Coordinates coords, JacobianMethod jac, bool with_jac,
              int modes = 6) {
  Setup s(coords, jac, modes);
  const int n = s.sys->size();
  Eigen::VectorXd q = 0.01 * Eigen::VectorXd::Ones(n), qd = 0.01 * Eigen::VectorXd::Ones(n), F;
  Eigen::MatrixXd A, B;
  double psi = 0;
  for (auto _ : state) {
    s.sys->Evaluate(psi, q, qd, &F, with_jac ? &A : nullptr, with_jac ? &B : nullptr);
    psi += 0.01;
    benchmark::DoNotOptimize(F.data());
  }
}

BENCHMARK_CAPTURE(Evaluate, modal_value, Coordinates::kModal, JacobianMethod::kAutomatic, false);
BENCHMARK_CAPTURE(Evaluate, modal_ad, Coordinates::kModal, JacobianMethod::kAutomatic, true);
BENCHMARK_CAPTURE(Evaluate, modal_ad_12, Coordinates::kModal, JacobianMethod::kAutomatic, true, 12);
BENCHMARK_CAPTURE(Evaluate, modal_fd, Coordinates::kModal, JacobianMethod::kFiniteDifference, true);
BENCHMARK_CAPTURE(Evaluate, nodal_ad, Coordinates::kNodal, JacobianMethod::kAutomatic, true);

}  // namespace
}  // namespace rotoraero
