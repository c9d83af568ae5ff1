#include "model/propulsive_trim.h"

#include <cmath>
#include <string>
#include <utility>

#include "core/error.h"
#include "core/format.h"

namespace rotoraero {

namespace {

void Require(bool ok, const std::string& field, const std::string& range, double value) {
  if (!ok) throw InputError("trim: " + field + " must be " + range + ", got " + Num(value));
}

}  // namespace

void PropulsiveTrimTarget::Validate() const {
  Require(std::isfinite(mu) && mu >= 0.0, "mu", "finite and >= 0", mu);
  Require(std::isfinite(thrust_coefficient) && thrust_coefficient > 0.0, "C_T", "finite and > 0",
          thrust_coefficient);
  Require(std::isfinite(flat_plate_area) && flat_plate_area >= 0.0, "f/(pi R^2)", "finite and >= 0",
          flat_plate_area);
}

PropulsiveTrimEquations::PropulsiveTrimEquations(const PropulsiveTrimTarget& target,
                                                 HubLoadsFunction hub_loads, double fd_step)
    : TrimEquations(fd_step), target_(target), hub_loads_(std::move(hub_loads)) {
  target_.Validate();
  ROTORAERO_ASSERT(static_cast<bool>(hub_loads_));
}

TrimVector PropulsiveTrimEquations::Residual(const TrimVector& x) const {
  return PropulsiveTrimResidual(target_, x, hub_loads_(x));
}

}  // namespace rotoraero
