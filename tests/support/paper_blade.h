// The test blade of the model tests: a uniform hingeless blade tuned to the paper's
// rotating frequencies (flap 1.125, lag 1.42, torsion 3.17 per rev; Celi & Friedmann
// Table 1's configuration), with centre-of-mass and aerodynamic-centre offsets
// (x_I = 0.05, x_A = -0.05) and -8 deg of linear twist. Header-only.
#pragma once

#include "blade/blade.h"

namespace rotoraero::testing_support {

inline BladeProperties PaperTestBlade() {
  BladeProperties blade;
  blade.EI_flap = Distribution(0.01);
  blade.EI_lag = Distribution(0.03);
  blade.GJ = Distribution(0.002);
  blade.targets = {.flap1 = 1.125, .lag1 = 1.42, .torsion1 = 3.17};
  blade.x_I = Distribution(0.05);
  blade.x_A = Distribution(-0.05);
  blade.twist_deg = Distribution({0.0, 1.0}, {0.0, -8.0});
  return blade;
}

}  // namespace rotoraero::testing_support
