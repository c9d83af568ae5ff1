// Stiffnesses from target frequencies: [blade.targets] flap1, lag1, torsion1 are the
// uncoupled rotating fundamental frequencies (per rev) of the blade at zero pitch
// without cross-sectional offsets. Each target scales its stiffness distribution
// (EI_flap, EI_lag, GJ; a zero distribution is taken as uniform) so that the
// fundamental of the corresponding uncoupled block equals the target. The solve uses a
// reference mesh of kTargetElements equal elements, so the stiffness is a property
// of the blade, not of the case's mesh.
#pragma once

#include "blade/blade.h"

namespace rotoraero {

inline constexpr int kTargetElements = 40;

struct TargetSolution {
  BladeProperties blade;  // with EI_flap, EI_lag, GJ replaced where targeted
  double flap_scale = 0, lag_scale = 0, torsion_scale = 0;  // 0: not targeted
};

// Throws InputError if a target cannot be reached (e.g. a lag target below the
// spinning-string limit of the given mass distribution).
TargetSolution ResolveTargets(const BladeProperties& blade, int gauss_points);

// The uncoupled fundamental frequencies (flap, lag, torsion) of `blade` at zero pitch
// without offsets, on `elements` equal elements.
struct UncoupledFundamentals {
  double flap, lag, torsion;
};
UncoupledFundamentals ComputeUncoupledFundamentals(const BladeProperties& blade, int gauss_points,
                                                   int elements);

}  // namespace rotoraero
