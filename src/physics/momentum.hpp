// Momentum-equation terms: viscous acceleration, pressure gradient (both forms of METHOD.md
// 1.10) and the XSPH advection correction (paper eq. 9).
#pragma once

#include "operators/sph2_operators.hpp"
#include "settings/scheme_settings.hpp"

#include <span>
#include <vector>

namespace isph2 {

/// nu lap v at fluid particles (0 elsewhere). No-slip: wall and dummy velocities (zero for
/// fixed walls) enter the chosen Laplacian. Free-slip: a Morris Laplacian over fluid
/// neighbours only, so walls exert no shear. `sph2` is needed for ViscousLaplacian::Sph2.
std::vector<Vec2> viscousAcceleration(const Geometry& g, const Sph2Geometry* sph2,
                                      ViscousLaplacian laplacian, double nu, bool no_slip,
                                      std::span<const Vec2> v, std::span<const Kind> kind);

/// The noise damping's acceleration at fluid particles (0 elsewhere): a Morris-form viscosity
/// nu over fluid neighbours applied to each pair's velocity difference less its linear part,
///   a_i = nu sum_j 2 V_j r_ij . grad w_ij / (r_ij^2 + eta^2) (v_j - v_i - Gbar_ij r_ij),
/// Gbar_ij = (grad v_i + grad v_j) / 2, each a corrected gradient over fluid neighbours
/// (walls excluded, as in the pairs). A linear field (the corrected gradient is exact for it)
/// has no deviation, so uniform flow, rigid rotation and shear are untouched; a pair's term
/// is antisymmetric, so momentum is conserved. What it damps is what a linear fit over the
/// kernel support cannot carry: particle-scale noise.
std::vector<Vec2> noiseViscousAcceleration(const Geometry& g, double nu, std::span<const Vec2> v,
                                           std::span<const Kind> kind);

/// The noise damping of scheme.noise_damping = lambda [1/s] in the chosen form, with
/// N~ = h^2 N (N: noiseViscousAcceleration per unit nu, so N~ is dimensionless):
///   Viscous:    a = lambda N~ v          (nu_n = lambda h^2);
///   Biharmonic: a = -lambda N~ (N~ v).
/// N~ is symmetric to 0.15 % on disordered particles with real eigenvalues in about [-7.3, 0]
/// (docs/projection_stability.md), so -N~^2 damps as well: at eigenvalue mu the rates are
/// lambda |mu| and lambda mu^2. Particle-scale noise has |mu| of a few, a resolved flow's
/// residual (its third-order content) about 1e-3, so the biharmonic form removes the second
/// like its square: Taylor-Green's cost goes from a doubled error to none measurable.
std::vector<Vec2> noiseDampingAcceleration(const Geometry& g, NoiseDampingForm form, double lambda,
                                           double h, std::span<const Vec2> v,
                                           std::span<const Kind> kind);

/// An upper bound mu_G on |mu| over the spectrum of N~ (noiseDampingAcceleration) for the
/// geometry g: Gershgorin's bound on its pair (Morris) part,
///   mu_G = max_i 2 h^2 sum_j 2 V_j |r_ij . grad w_ij| / (r_ij^2 + eta^2)  (fluid i and j).
/// That bound is rigorous for the pair part alone; with the linear part subtracted the
/// largest |mu| measured was 0.62-0.69 of it on patches and tanks at disorder 0-0.4 dx and
/// 0.52-0.54 on patches crowded to 0.35-0.5 dx (dense spectra, docs/projection_stability.md;
/// tests/core/test_noise_damping.cpp checks it). 0 without fluid pairs.
double noiseDampingSpectralBound(const Geometry& g, std::span<const Kind> kind);

/// The explicit (forward Euler) limit of noiseDampingAcceleration [s] for a spectrum within
/// [-mu, 0] (mu: noiseDampingSpectralBound of the step's geometry): 2 / (lambda mu) for the
/// viscous form, 2 / (lambda mu^2) for the biharmonic one; infinite for mu = 0. A step above it
/// substeps (solver/simulation.cpp), so it never limits dt.
double noiseDampingLimit(NoiseDampingForm form, double lambda, double mu);
/// The substeps a step of dt takes for it: ceil(dt / noiseDampingLimit), at least 1.
int noiseDampingSubsteps(NoiseDampingForm form, double lambda, double mu, double dt);

/// grad p at every particle.
/// Difference (eq. 10): sum_j V_j (p_j - p_i) K_ij with K the standard or corrected kernel
/// gradient, or the SPH(2) gradient (which needs `sph2`), or the compatible kernel
/// (operators/compatible_kernel.hpp, per pair in `compatible_kernel`).
/// Symmetric (eqs. 11-12): rho_i sum_j m_j (p_i / rho_i^2 + p_j / rho_j^2) grad w_ij.
std::vector<Vec2> pressureGradient(const Geometry& g, const Sph2Geometry* sph2,
                                   PressureGradientForm form, GradientKernel kernel,
                                   std::span<const double> p, std::span<const double> mass,
                                   std::span<const double> density,
                                   std::span<const Vec2> compatible_kernel = {});

/// XSPH: eps sum_j 2 m_j / (rho_i + rho_j) (v_j - v_i) w_ij over fluid neighbours, at fluid
/// particles (added to the advection velocity).
std::vector<Vec2> xsphCorrection(const Geometry& g, double epsilon, std::span<const Vec2> v,
                                 std::span<const double> mass, std::span<const double> density,
                                 std::span<const Kind> kind);

} // namespace isph2
