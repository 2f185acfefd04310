// A per-pair kernel for which the difference-form gradient and its adjoint divergence are
// both exact for linear fields: a summation-by-parts (SBP) pair without antisymmetry.
//   (G p)_i = sum_j V_j (p_j - p_i) K_ij,      (D v)_k = -(1/V_k) sum_i V_i G_ik . v_i
// (D = -W^-1 G^T W, W the volumes: the composite PPE's divergence), with K the least
// Euclidean change of the corrected kernel L_i^-1 grad w_ij, entry by entry of the matrix G
// (the pair entries V_j K_ij and the diagonal -sum_j V_j K_ij), such that
//   at every fluid row i:          sum_j V_j K_ij r_ij^T = I   (G exact for linear p)
//   at every pressure unknown k:   sum_i V_i G_ik = 0,  sum_i V_i G_ik (x_i - x_k)^T = -V_k I
//                                  (D exact for constant and linear v).
// Unlike the compatible kernel (operators/compatible_kernel.hpp), K_ij and K_ji are free
// apart: each matrix entry moves on its own, so the change stays of the size of the kernel
// and local (measured in docs/projection_stability.md). Surface columns carry no condition
// (their pressure is 0); wall and dummy rows keep the corrected kernel. Rows whose moment
// matrix fell back to the standard kernel (too few neighbours to be exact for linear
// fields) keep their row free.
#pragma once

#include "operators/compatible_kernel.hpp"
#include "operators/geometry.hpp"

#include <cstdint>
#include <span>

namespace isph2 {

/// Solves the least-change problem (one sparse SPD system of 3 rows per fluid particle and
/// 3 per pressure unknown, shared by both gradient components) and fills `out` (its K per
/// pair; consistency_error: the rows' largest moment error; sum_error: the columns'
/// largest error, both dimensionless). Throws std::runtime_error when the conditions
/// cannot be met.
void buildSbpKernel(const Geometry& g, std::span<const Kind> kind,
                    std::span<const std::uint8_t> free_surface, CompatibleKernel& out);

} // namespace isph2
