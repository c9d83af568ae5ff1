#include "system/trim_equations.h"

namespace rotoraero {

TrimMatrix TrimEquations::Jacobian(const TrimVector& x) const {
  TrimMatrix j;
  for (int c = 0; c < kTrimSize; ++c) {
    TrimVector xp = x;
    TrimVector xm = x;
    xp(c) += fd_step_;
    xm(c) -= fd_step_;
    j.col(c) = (Residual(xp) - Residual(xm)) / (2.0 * fd_step_);
  }
  return j;
}

TrimMatrix TrimEquations::JacobianAt(const TrimVector& x, const TrimVector& /*r*/) const {
  return Jacobian(x);
}

}  // namespace rotoraero
