// Assembly of the pressure Poisson equation lap p = s (METHOD.md 3.3) from a Laplacian
// stencil. Fluid particles: the PPE, with Dirichlet p = 0 on free-surface particles. Wall
// particles are unknowns too; their rows extrapolate the fluid pressure with the weight of
// the water, p_w = sum_f w_wf (p_f + rho0 g . (r_w - r_f)) / sum_f w_wf (Adami, Hu & Adams
// 2012), which is exact for a hydrostatic field, also at the water line where a Laplace row
// would not be. Fluid approaching a wall adds the Neumann part of the projection,
// (rho0 / dt) max(0, (v_f - v_w) . n) (r_w - r_f) . n, v_f without its dt g (that part is
// the weight term), so that the wall stops it. Dummy particles are eliminated:
// p_dummy = p_wall + rho0 g . (r_dummy - r_wall).
#pragma once

#include <limits>

#include "operators/sph2_operators.hpp"
#include "pressure/linear_solver.hpp"
#include "surface/surface_plane.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace isph2 {

/// Role of a particle in the PPE.
enum class PpeRole : std::uint8_t {
  Unknown,   ///< a row of the system (interior fluid, wall with fluid neighbours)
  Dirichlet, ///< p = 0 (free-surface fluid, wall with no fluid neighbour)
  Mirrored,  ///< dummy particle: its wall particle's pressure plus the hydrostatic part
};

struct PpeInputs {
  std::span<const Kind> kind;
  std::span<const std::uint8_t> free_surface;
  std::span<const std::int64_t> mirror; ///< per particle: wall particle of a dummy, else -1
  std::span<const Vec2> position;
  std::optional<Vec2> gravity;
  double density = 1000.0;
  /// The predicted velocity v* (walls: their own velocity), for the no-penetration term and
  /// a moving wall's acceleration (below).
  std::span<const Vec2> velocity;
  /// For the wall rows' no-penetration term: the outward unit normal of each wall particle
  /// (0 elsewhere); empty (or `velocity` empty) switches the term off.
  std::span<const Vec2> wall_normal;
  double dt = 0.0;
  /// Velocities at the start of the step: a moving wall's (piston's) acceleration
  /// a_w = (v_w - v_w,prev) / dt enters its row as rho (g - a_w) . (r_w - r_f) (Adami, Hu &
  /// Adams 2012), so the fluid follows a decelerating paddle instead of parting from it.
  /// Empty: walls at rest.
  std::span<const Vec2> previous_velocity;
  /// WallExtrapolation::FluidGradient: per particle, the wall particles' outward normals
  /// and the fluid's pressure gradient of the previous step. A wall row then extrapolates
  /// fluid particle f's pressure with rho (g - a_w) . n along the normal n and with f's own
  /// gradient along the wall. Empty (the default, and before the first step): rho (g - a_w).
  std::span<const Vec2> extrapolation_normal;
  std::span<const Vec2> fluid_pressure_gradient;
  /// The fluid's gradient counts only where |grad p - rho g| <= this times rho |g| (with
  /// gravity; without it, always).
  double extrapolation_bound = std::numeric_limits<double>::infinity();
  /// SurfacePressure::Extrapolated: per particle, the local surface line of each free-surface
  /// fluid particle (surface/surface_plane.hpp). Empty (the paper's choice): p = 0 on every
  /// free-surface particle. Otherwise a surface particle whose line is valid and whose fluid
  /// neighbours reach below it gets a row p_i = H_i G_i instead: its height H_i under the
  /// line times the pressure's slope G_i across the line, a weighted least-squares fit
  /// through zero on the line of its fluid neighbours' pressures against their depths.
  std::span<const SurfacePlane> surface_plane{};
  double dx = 0.0; ///< the particle spacing (the fit's depth test)
};

struct PpeSystem {
  SparseMatrix A;    ///< -lap (positive diagonal), unknowns only
  Eigen::VectorXd b; ///< -source plus the dummy particles' hydrostatic parts
  std::vector<PpeRole> role;
  std::vector<std::int64_t> row_of;       ///< per particle: its row, or -1
  std::vector<std::uint32_t> particle_of; ///< per row: its particle
  /// per row: 1 for a free-surface particle's extrapolation row (PpeInputs::surface_plane),
  /// whose right-hand side is 0 whatever the source (no divergence condition there)
  std::vector<std::uint8_t> surface_row;
  /// No Dirichlet condition anywhere (periodic box): zero-mean source, a 1e-6 diagonal
  /// shift, and a zero-mean pressure.
  bool pinned = false;
  // Scratch of the assembly, kept so that a time-stepping loop does not reallocate: per row
  // its first slot (one per neighbour plus the diagonal), per slot a column and a value,
  // per row its entry count after merging duplicate columns.
  std::vector<std::size_t> scratch_slot;
  std::vector<int> scratch_column;
  std::vector<double> scratch_value;
  std::vector<std::size_t> scratch_count;
};

/// The pressure gradient with which the row of wall particle w extrapolates fluid particle
/// f's pressure onto w: rho (g - a_w) (a_w the wall's acceleration), or, with
/// PpeInputs::fluid_pressure_gradient, f's own gradient along the wall and rho (g - a_w) . n n
/// across it (n = extrapolation_normal[w]; a non-finite fluid gradient, or one farther from
/// rho g than extrapolation_bound rho |g|, falls back).
Vec2 wallExtrapolationGradient(const PpeInputs& in, std::size_t w, std::size_t f,
                               const Vec2& wall_acceleration);

/// Assembles A p = b for lap p = source (source per particle). Reuses `system`'s storage.
void assemblePpe(const Geometry& g, const PpeStencil& stencil, const PpeInputs& in,
                 std::span<const double> source, PpeSystem& system);

/// With no Dirichlet condition anywhere (periodic box) the pressure is defined up to a
/// constant and A is singular: b made zero-mean and A's diagonal shifted by 1e-6 of its mean
/// (the standard and the composite systems both).
void regulariseConstantMode(SparseMatrix& A, Eigen::VectorXd& b);

/// Pressures of all particles from the solution x: unknowns from x, Dirichlet 0, dummies
/// from their wall particle. A system without Dirichlet condition is shifted to zero mean.
void scatterPressure(const PpeSystem& system, const PpeInputs& in, const Eigen::VectorXd& x,
                     std::span<double> pressure);

/// The initial guess for the unknowns from the current pressures (warm start).
Eigen::VectorXd gatherPressure(const PpeSystem& system, std::span<const double> pressure);

} // namespace isph2
