// The section aerodynamic models by name (case key aero.model, docs/case-file.md): the
// one place a model is chosen, so that a new one (airfoil tables, dynamic stall, an
// inflow model with states) is added here and nowhere else.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "aero/section_model.h"

namespace rotoraero {

enum class SectionModelType {
  kQuasiSteady,  // Greenberg's quasi-steady strip theory (aero/quasi_steady.h)
};

// [aero]
struct AeroOptions {
  SectionModelType model = SectionModelType::kQuasiSteady;
};

// The section's airfoil constants, per radian and about the aerodynamic centre.
struct AirfoilCoefficients {
  double lift_slope = 0.0;          // a, > 0
  double drag_coefficient = 0.0;    // C_d0, >= 0
  double moment_coefficient = 0.0;  // C_m0
};

// "quasi-steady"; the names are those of the case key aero.model.
std::string SectionModelName(SectionModelType type);
// The type of a name, nullopt if there is none of that name.
std::optional<SectionModelType> SectionModelFromName(std::string_view name);
// Every name, in the enum's order.
std::vector<std::string> SectionModelNames();

// The section model of `options` with the airfoil constants `airfoil`. Throws InputError
// for constants out of the model's range.
std::shared_ptr<const SectionModel> MakeSectionModel(const AeroOptions& options,
                                                     const AirfoilCoefficients& airfoil);

}  // namespace rotoraero
