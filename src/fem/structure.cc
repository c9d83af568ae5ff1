#include "fem/structure.h"

namespace rotoraero {

Structure BuildStructure(const BladeProperties& blade, int gauss_points) {
  TargetSolution t = ResolveTargets(blade, gauss_points);
  Mesh mesh(t.blade, gauss_points);
  return Structure{std::move(t), std::move(mesh)};
}

}  // namespace rotoraero
