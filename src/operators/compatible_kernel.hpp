// A pair kernel gradient for which the difference-form gradient and divergence are both exact
// for linear fields AND exactly adjoint (summation by parts) on the pressure unknowns:
//   K_kj = (A_k + A_j) grad w_kj + (beta_k - beta_j) w_kj,
// correction, antisymmetric (K_jk = -K_kj) by construction, such that
// at every fluid particle k
//   sum_j V_j K_kj r_kj^T = I           (first-order consistency of G and D)
//   sum_j V_j K_kj = 0                  (at pressure unknowns; beta_k = 0 on the surface)
// With K antisymmetric and these sums zero, -G^* = G's own difference-form divergence
// D_k v = sum_j V_j (v_j - v_k) . K_kj, so the projection I - G A^-1 D cannot amplify
// when the PPE operator's symmetric part dominates G^* G / 2 (docs/projection_stability.md).
// On a full lattice A = I/2, beta = 0 and K is the standard kernel gradient.
// Wall and dummy particles keep A = I/2, beta = 0.
#pragma once

#include "operators/geometry.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace isph2 {

struct CompatibleKernel {
  std::vector<Vec2> K;          ///< per pair, aligned with the neighbour list
  double consistency_error = 0; ///< max_k |sum_j V_j K_kj r_kj^T - I| (Frobenius), fluid
  double sum_error = 0;         ///< max_k h |sum_j V_j K_kj| over the pressure unknowns
};

/// Solves for the corrections (one sparse system, 6 rows per pressure unknown, 4 per surface
/// particle) and fills K. `free_surface` marks the fluid particles whose pressure is not
/// solved for. The corrections sit on the pairs closer than `reach` supports (all pairs
/// when that system is singular).
void buildCompatibleKernel(const Geometry& g, std::span<const Kind> kind,
                           std::span<const std::uint8_t> free_surface, CompatibleKernel& out,
                           double reach = 0.6);

} // namespace isph2
