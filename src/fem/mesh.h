// The Galerkin finite-element discretization of the blade: the 11-DOF element of
// Celi & Friedmann (1988) (cubic Hermite flap w and lag v, quadratic torsion phi with a
// mid-element node), the global degrees of freedom of a cantilevered blade, and the
// blade's fields at every Gauss point as linear maps of the degrees of freedom.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "blade/blade.h"

namespace rotoraero {

// The eight section fields the blade equations need at a spanwise station; ' = d/dx.
enum Field : int { kV = 0, kV1, kV2, kW, kW1, kW2, kPhi, kPhi1, kNumFields };
inline constexpr std::array<const char*, kNumFields> kFieldNames = {"v",  "v'",  "v''", "w",
                                                                    "w'", "w''", "phi", "phi'"};

enum class DofType { kFlap, kLag, kTorsion };

// Properties sampled at one Gauss point (nondimensional; see blade/blade.h).
struct StationProperties {
  double x;       // distance from the blade root along the undeformed elastic axis
  double weight;  // quadrature weight including the element length
  int element;
  double mass, EI_flap, EI_lag, GJ;
  double km1_sq, km2_sq;  // squared mass radii of gyration about the elastic axis
  double e_g;             // centre-of-mass offset ahead of the EA, in R (x_I * chord)
  double x_A;             // aerodynamic-centre offset ahead of the EA, in chords
  double twist;           // built-in twist, radians
  double twist_rate;      // d(twist)/dx, radians per R
  double kA_sq;           // squared tensile (area) radius of gyration about the EA, R^2
};

// Root boundary condition: cantilevered (hingeless, the paper's) or pinned in flap
// and lag (slopes free; for textbook limits such as the spinning string).
enum class RootCondition { kCantilever, kPinned };

class Mesh {
 public:
  // `gauss_points` per element.
  Mesh(const BladeProperties& blade, int gauss_points,
       RootCondition root = RootCondition::kCantilever);

  int num_elements() const { return static_cast<int>(nodes_.size()) - 1; }
  // Free degrees of freedom: 6 per element (+ the two root slopes if pinned).
  int num_dofs() const { return 6 * num_elements() + (pinned_ ? 2 : 0); }
  int num_stations() const { return static_cast<int>(stations_.size()); }
  double length() const { return length_; }  // blade length 1 - e
  double root_offset() const { return root_offset_; }
  double precone() const { return precone_; }  // radians
  double chord() const { return chord_; }
  const std::vector<double>& node_x() const { return nodes_; }  // from the root
  const std::vector<StationProperties>& stations() const { return stations_; }

  // Field f at every station as S_f * dofs (num_stations x num_dofs).
  const Eigen::MatrixXd& field(Field f) const { return fields_[f]; }
  // Cumulative integrals over stations of a quantity sampled at the stations:
  // inboard(g) = int_0^{x_g} f dx, outboard(g) = int_{x_g}^{L} f dx, both as matrices
  // acting on the vector of station values; exact for piecewise polynomials of degree
  // < gauss_points.
  const Eigen::MatrixXd& inboard_integral() const { return inboard_; }
  const Eigen::MatrixXd& outboard_integral() const { return outboard_; }

  DofType dof_type(int dof) const { return dof_types_[dof]; }
  // Global index of the (w, w', v, v', phi) dof of node n >= 1, or of the torsion
  // mid-node of element e.
  // For a pinned root, node 0 has only its slopes w' (k = 1) and v' (k = 3); -1 = clamped.
  int node_dof(int node, int k) const {
    if (node > 0) return 5 * (node - 1) + k + num_elements();
    if (pinned_ && k == 1) return 6 * num_elements();
    if (pinned_ && k == 3) return 6 * num_elements() + 1;
    return -1;
  }
  int mid_dof(int element) const { return element; }

  // Values of the fields at arbitrary x (for plotting mode shapes): rows of S.
  Eigen::RowVectorXd FieldRow(Field f, double x) const;

 private:
  void ElementShape(int e, double xi, Field f, double* values, int* dofs) const;

  bool pinned_;
  std::vector<double> nodes_;
  double length_, root_offset_, precone_, chord_;
  std::vector<StationProperties> stations_;
  std::array<Eigen::MatrixXd, kNumFields> fields_;
  Eigen::MatrixXd inboard_, outboard_;
  std::vector<DofType> dof_types_;
};

}  // namespace rotoraero
