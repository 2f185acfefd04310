// First-order SPH operators of METHOD.md section 1 (items 1, 3, 8, 9): each a per-particle
// linear combination of neighbour differences phi_ij = phi_j - phi_i.
#pragma once

#include "operators/geometry.hpp"

#include <span>
#include <vector>

namespace isph2 {

/// sum_j V_j phi_ij K_ij with a per-pair kernel gradient K (aligned with the neighbours).
std::vector<Vec2> gradientWithKernel(const Geometry& g, std::span<const double> phi,
                                     std::span<const Vec2> kernel_gradient);
/// sum_j V_j v_ij . K_ij with a per-pair kernel gradient K.
std::vector<double> divergenceWithKernel(const Geometry& g, std::span<const Vec2> v,
                                         std::span<const Vec2> kernel_gradient);

/// Standard SPH gradient: sum_j V_j phi_ij grad w_ij. Zeroth order on disordered particles.
std::vector<Vec2> gradientStandard(const Geometry& g, std::span<const double> phi);

/// Corrected gradient: sum_j V_j phi_ij L_i^-1 grad w_ij. Exact for linear fields (where
/// L_i was invertible; elsewhere it is the standard gradient, see GeometrySettings).
std::vector<Vec2> gradientCorrected(const Geometry& g, std::span<const double> phi);

/// Morris / Shao-Lo Laplacian: sum_j 2 V_j phi_ij (r_ij . grad w_ij) / (|r_ij|^2 + eta^2),
/// eta^2 = eta2_factor h^2.
std::vector<double> laplacianMorris(const Geometry& g, std::span<const double> phi,
                                    double eta2_factor = 0.01);

/// Standard divergence: sum_j V_j v_ij . grad w_ij.
std::vector<double> divergenceStandard(const Geometry& g, std::span<const Vec2> v);

/// Corrected divergence: sum_j V_j v_ij . L_i^-1 grad w_ij.
std::vector<double> divergenceCorrected(const Geometry& g, std::span<const Vec2> v);

/// The paper's eq. 8: corrected divergence, but the standard one where det L_i <= threshold
/// (near the free surface, where the air is taken to move with particle i).
std::vector<double> divergenceNearSurface(const Geometry& g, std::span<const Vec2> v,
                                          double det_threshold = 0.8);

/// Checks that a field has one value per particle of g; throws std::invalid_argument.
void checkFieldSize(const Geometry& g, std::size_t size, const char* what);

} // namespace isph2
