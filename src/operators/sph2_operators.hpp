// SPH(2): second-order operators of METHOD.md section 1 (items 4-7, paper eqs. 3-7).
// buildSph2Geometry computes the position-only parts once (the 3x3 matrices M_i and their
// inverses, the weights F_ij); the derivatives of any field then cost two neighbour passes.
#pragma once

#include "operators/geometry.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace isph2 {

/// Where M_i is too ill-conditioned to invert (too few or collinear neighbours), particle i
/// falls back to lower-order operators:
///   Laplacian and PPE stencil -> Morris Laplacian (eta^2 = eta2_factor h^2);
///   Hessian -> isotropic, phi_xx = phi_yy = Morris Laplacian / 2, phi_xy = 0;
///   SPH(2) gradient -> corrected gradient.
struct Sph2Settings {
  /// Fallback when the reciprocal condition number of M_i in the L1 norm,
  /// 1 / (|M_i|_1 |M_i^-1|_1), is below this.
  double min_M_rcond = 1e-6;
  double eta2_factor = 0.01;
  /// A PPE stencil row whose diagonal sum_j c_ij is below this fraction of sum_j |c_ij|
  /// takes Morris coefficients instead. Near a free surface the SPH(2) row can lose its
  /// diagonal (negative sum): such a row gives no maximum principle, and on the dam break's
  /// thin front it produced -55 kPa and a 7 m/s particle within one step. Interior rows
  /// have all c_ij > 0 (ratio 1), so any value in (0, 1) only catches the bad rows; 0
  /// switches the check off. 0.9 rather than 0.5: at 0.5 the paper dam break (dx 5 mm)
  /// stopped at t = 2.91 s (a converged solve gave 1.15 MPa on a near-surface cluster), at 0.9
  /// it reaches 3 s; Martin & Moyce fronts, the hydrostatic tank and Taylor-Green at +-0.4 dx
  /// disorder (no weak rows at all) were the same within 0.5 % with either value.
  double min_stencil_dominance = 0.9;
  void validate() const;
};

using Matrix23 = Eigen::Matrix<double, 2, 3>;

struct Sph2Geometry {
  Sph2Settings settings;
  std::vector<double> F_ij;           ///< per pair: r_ij . grad~ w_ij / |r_ij|^4
  std::vector<Matrix23> G;            ///< per particle: sum_k V_k grad~ w_ik q_ik^T
  std::vector<Eigen::Matrix3d> M_inv; ///< per particle, zero on fallback
  std::vector<std::uint8_t> fallback; ///< 1 where M_i was not invertible
  std::size_t fallback_count = 0;
};

Sph2Geometry buildSph2Geometry(const Geometry& g, const Sph2Settings& settings = {});
/// The same into existing storage (no reallocation when the counts do not grow).
void rebuildSph2Geometry(Sph2Geometry& s, const Geometry& g, const Sph2Settings& settings = {});

/// q_ij = (x_ij^2, y_ij^2, x_ij y_ij).
inline Eigen::Vector3d quadraticMonomials(const Vec2& r) {
  return {r.x() * r.x(), r.y() * r.y(), r.x() * r.y()};
}

/// The SPH(2) derivatives of one scalar field.
struct Sph2Derivatives {
  std::vector<Vec2> gradient;           ///< SPH(2) gradient (exact for quadratics)
  std::vector<Eigen::Vector3d> hessian; ///< (phi_xx, phi_yy, phi_xy)
  std::vector<double> laplacian;        ///< phi_xx + phi_yy
  std::size_t fallback_count = 0;       ///< particles that used the lower-order operators
};

/// Hessian, Laplacian and SPH(2) gradient of phi in one pass:
/// L -> corrected gradient -> b_i -> h_i = M_i^-1 b_i -> SPH(2) gradient.
Sph2Derivatives sph2Derivatives(const Geometry& g, const Sph2Geometry& s,
                                std::span<const double> phi);

/// SPH(2) Laplacian only (same values as sph2Derivatives(...).laplacian).
std::vector<double> laplacianSph2(const Geometry& g, const Sph2Geometry& s,
                                  std::span<const double> phi);

/// The SPH(2) Laplacian as a linear stencil: lap phi_i = sum_j c_ij (phi_j - phi_i), one
/// coefficient per pair aligned with g.neighbours.indices. Rows sum to zero by construction
/// (difference form); the matrix is not symmetric. Fallback rows hold Morris coefficients.
struct PpeStencil {
  std::vector<double> c;
  std::size_t fallback_count = 0; ///< rows with Morris coefficients (M_i or dominance)
  std::vector<std::uint8_t> weak_row; ///< per particle: SPH(2) diagonal too weak, Morris row
};

PpeStencil ppeStencilSph2(const Geometry& g, const Sph2Geometry& s);

/// The Morris Laplacian as a stencil (for the conventional scheme's PPE).
PpeStencil ppeStencilMorris(const Geometry& g, double eta2_factor = 0.01);

/// sum_j c_ij (phi_j - phi_i) for every particle.
std::vector<double> applyStencil(const Geometry& g, const PpeStencil& stencil,
                                 std::span<const double> phi);

} // namespace isph2
