// The projection as the step applies it, frozen at one particle configuration, for the
// stability analysis of `isph2 analyse` (docs/projection_stability.md). At positions r* (after
// predict and advect) the velocity map v* -> v^{n+1} is affine: the PPE matrix, surface flags,
// stencils and gradients depend on positions only. Its linear part
//   P dv = guard(dv - dt/rho G A^-1 b(dv)),  b(dv) = -(rho/dt) D dv (fluid rows, walls at rest)
// is what amplifies or damps a velocity perturbation from one step to the next. The wall
// guard enters as its linearisation about the step's own state (the components it removed
// there); the pressure clamps (clamp_negative_pressure, the symmetric form's wall clamp) are
// left out; the positions' coupling (r^{n+1} depends on v^{n+1}) is left out and is measured
// by the twin-run growth test instead. With scheme.projection = "quadratic" the map is
// 2P - P^2 (the guard of the first projection in both; the step's second guard may remove
// components at other particles: a small difference, left out).
#pragma once

#include "cases/case_definition.hpp"
#include "operators/sph2_operators.hpp"
#include "pressure/composite_ppe.hpp"
#include "pressure/ppe.hpp"

#include <Eigen/Core>

#include <complex>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace isph2 {

/// Everything the next step's projection uses, frozen (Simulation::freezeProjection()).
struct FrozenProjection {
  CaseDefinition def;
  ParticleSet state; ///< at r*, velocity v*, with the step's free-surface flags and det L
  Geometry geometry;
  Sph2Geometry sph2;
  bool sph2_needed = false;
  PpeSystem ppe;
  std::vector<std::int64_t> mirror;
  std::vector<Vec2> wall_normal;
  double near_surface_det = 0.8;
  /// The (particle, normal) components the wall guard removed in the step: its linearisation.
  std::vector<std::pair<std::uint32_t, Vec2>> guard;
  std::vector<Vec2> compatible_kernel; ///< per pair, when the scheme uses it
  CompositePpe composite;              ///< when the scheme uses the composite or exact PPE
};

/// The linear velocity map P on the fluid particles' velocities (2 per fluid particle,
/// x then y), with the PPE matrix factorised once (UMFPACK) so that P is exact.
class ProjectionProbe {
public:
  explicit ProjectionProbe(FrozenProjection frozen);
  ~ProjectionProbe();
  ProjectionProbe(ProjectionProbe&&) noexcept;

  std::size_t dimension() const { return 2 * fluid_.size(); }
  const FrozenProjection& frozen() const { return f_; }
  const std::vector<std::uint32_t>& fluidParticles() const { return fluid_; }

  /// out = P v.
  void apply(const Eigen::VectorXd& v, Eigen::VectorXd& out) const;
  /// The step's divergence of v (fluid velocities, walls at rest) on the PPE's fluid rows.
  Eigen::VectorXd divergence(const Eigen::VectorXd& v) const;
  /// Fluid velocities of a field given per particle (all particles).
  Eigen::VectorXd gather(const std::vector<Vec2>& field) const;

private:
  void applyOnce(const Eigen::VectorXd& v, Eigen::VectorXd& out) const;
  /// W v: each fluid velocity times its particle's volume.
  Eigen::VectorXd volumeWeighted(const Eigen::VectorXd& v) const;
  /// The wall guard's linearisation applied to per-particle velocities, gathered.
  Eigen::VectorXd guarded(std::vector<Vec2> w) const;

  FrozenProjection f_;
  std::vector<std::uint32_t> fluid_;
  struct Factor;
  std::unique_ptr<Factor> factor_;
  bool composite_ = false;
  bool exact_ = false; ///< the exact PPE (pressure/exact_ppe.hpp), in `composite`'s layout
};

/// Where a velocity mode lives: shares of its squared norm over particle classes.
struct ModeLocation {
  double surface = 0;     ///< free-surface particles (p = 0)
  double det_band = 0;    ///< other fluid with det L in (0.6, 0.8]
  double near_wall = 0;   ///< other fluid within 1.5 dx of a wall or piston particle
  double interior = 0;    ///< the rest
  std::uint32_t peak = 0; ///< the particle with the largest share
};
ModeLocation locateMode(const ProjectionProbe& probe, const Eigen::VectorXcd& mode);

struct SpectrumReport {
  std::string method;                        ///< "arnoldi" or "dense + arnoldi"
  double radius = 0;                         ///< largest |lambda| found
  std::size_t above_one = 0;                 ///< eigenvalues with |lambda| > 1 + 1e-6 (Arnoldi: of
                                             ///< those it found)
  double norm2 = -1;                         ///< |P|_2 (dense only; -1 otherwise)
  /// Arnoldi searches (of the two) that did not converge: their eigenvalues are missing,
  /// so `radius` is then only a lower bound (the dense part, when run, is exact).
  int unconverged = 0;
  std::vector<std::complex<double>> leading; ///< largest |lambda| first
  std::vector<Eigen::VectorXcd> modes;       ///< their eigenvectors
};

/// Eigenvalues of P of largest modulus with their modes by Arnoldi (Spectra), on P - I for
/// the largest real part (growth by a little more than 1 hides in the cluster at 1) and on
/// P for the largest modulus; up to `dense_limit` unknowns also every eigenvalue of the
/// dense matrix (exact radius and count above 1) and |P|_2.
/// With `modes` 0 and the dense matrix within the limit, only the dense part (no modes).
SpectrumReport projectionSpectrum(const ProjectionProbe& probe, int modes,
                                  std::size_t dense_limit = 0);

struct ProjectionQuality {
  double idempotence = 0;      ///< |P(Pv) - Pv| / |Pv| for a random v
  double divergence_left = 0;  ///< |D P v| / |D v|
  double divergence_left2 = 0; ///< |D P P v| / |D P v|
  double uniform_change = 0;   ///< |P c - c| / |c| for a uniform velocity c (walls: only
                               ///< meaningful without walls)
  double rotation_change = 0;  ///< |P u - u| / |u| for a rigid rotation about the centroid
};
ProjectionQuality projectionQuality(const ProjectionProbe& probe, unsigned seed = 1);

} // namespace isph2
