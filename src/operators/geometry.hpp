// Geometry-only quantities of a particle arrangement (ARCHITECTURE.md: "operators are
// data"): per-pair kernel values and gradients, the moment matrix L_i and its inverse,
// det L_i and lambda_min. Computed once per neighbour update, reused by every operator.
#pragma once

#include "kernels/kernels.hpp"
#include "neighbours/neighbour_list.hpp"
#include "neighbours/periodicity.hpp"
#include "particles/particle_set.hpp"

#include <Eigen/Core>
#include <Eigen/LU>

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace isph2 {

/// When the moment matrix L_i is too ill-conditioned to invert, the corrected kernel
/// gradient of particle i falls back to the standard one (L_i^-1 replaced by I).
struct GeometrySettings {
  /// Fallback when lambda_min(L_i) <= this times lambda_max(L_i), or when L_i vanishes
  /// (no neighbours). L_i is symmetric positive semi-definite, so this is 1/condition.
  double min_L_condition = 1e-3;
  void validate() const;
};

struct Geometry {
  NeighbourList neighbours;
  double h = 0.0;       ///< smoothing length [m]
  double support = 0.0; ///< kernel support radius [m]
  Periodicity periodic; ///< pair vectors use the minimum image in periodic directions

  // Per pair, aligned with neighbours.indices (pair k of row i is (i, indices[k])).
  std::vector<Vec2> r_ij;             ///< r_j - r_i
  std::vector<double> w_ij;           ///< w(|r_ij|)
  std::vector<Vec2> grad_w;           ///< grad_i w_ij = -w'(r) r_ij / r
  std::vector<Vec2> grad_w_corrected; ///< L_i^-1 grad_i w_ij

  // Per particle.
  std::vector<double> volume;             ///< V_i
  std::vector<Eigen::Matrix2d> L;         ///< sum_j V_j grad w_ij (x) r_ij
  std::vector<Eigen::Matrix2d> L_inv;     ///< inverse of L_i, or I on fallback
  std::vector<double> det_L;              ///< det L_i
  std::vector<double> lambda_min;         ///< smallest eigenvalue of L_i
  std::vector<std::uint8_t> L_fallback;   ///< 1 where L_inv is I (standard gradient)
  std::size_t L_fallback_count = 0;

  std::size_t particleCount() const { return volume.size(); }
};

/// Builds the geometry. `volume` has one entry per point (V = m / rho). Takes ownership of
/// the neighbour list, which must have been searched with radius kernelSupport(kernel).
/// Throws std::invalid_argument on size mismatch or a non-positive / non-finite volume.
Geometry buildGeometry(std::span<const Vec2> positions, std::span<const double> volume,
                       NeighbourList neighbours, const Kernel& kernel,
                       const GeometrySettings& settings = {});

/// Same as buildGeometry, but reuses the storage of an existing geometry (no reallocation
/// when the particle and pair counts do not grow): the form for a time-stepping loop.
void rebuildGeometry(Geometry& g, std::span<const Vec2> positions, std::span<const double> volume,
                     NeighbourList neighbours, const Kernel& kernel,
                     const GeometrySettings& settings = {}, const Periodicity& periodic = {});

/// Convenience: neighbour search with the kernel's support, then buildGeometry.
Geometry buildGeometry(std::span<const Vec2> positions, std::span<const double> volume,
                       const Kernel& kernel, const GeometrySettings& settings = {});

/// Eigenvalues (ascending) of a symmetric 2x2 matrix (the symmetric part of m is used).
Eigen::Vector2d symmetricEigenvalues(const Eigen::Matrix2d& m);

} // namespace isph2
