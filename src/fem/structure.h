// The blade's structural model ready for analysis: the blade with its stiffnesses
// resolved from the target frequencies, and its finite-element mesh.
#pragma once

#include "blade/blade.h"
#include "fem/mesh.h"
#include "fem/targets.h"

namespace rotoraero {

struct Structure {
  TargetSolution targets;  // targets.blade is the resolved blade
  Mesh mesh;
};

// `gauss_points` per element. Throws InputError for an unreachable target.
Structure BuildStructure(const BladeProperties& blade, int gauss_points);

}  // namespace rotoraero
