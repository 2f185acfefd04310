#include "physics/momentum.hpp"

#include "operators/basic_operators.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace isph2 {
namespace {

std::vector<double> component(std::span<const Vec2> v, int c) {
  std::vector<double> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    out[i] = v[i][c];
  return out;
}

/// The Morris Laplacian's weight of pair k = (i, j), 2 V_j r_ij . grad w_ij / (r_ij^2 + eta^2)
/// over fluid neighbours: the free-slip viscosity, the noise damping and its spectral bound.
double morrisPairWeight(const Geometry& g, std::size_t k, double eta2) {
  return 2.0 * g.volume[g.neighbours.indices[k]] * g.r_ij[k].dot(g.grad_w[k]) /
         (g.r_ij[k].squaredNorm() + eta2);
}

/// Morris Laplacian of v over fluid neighbours only (free-slip walls).
Vec2 fluidOnlyMorris(const Geometry& g, std::span<const Vec2> v, std::span<const Kind> kind,
                     std::size_t i, double eta2) {
  Vec2 sum = Vec2::Zero();
  for (std::size_t k = g.neighbours.offsets[i]; k < g.neighbours.offsets[i + 1]; ++k) {
    const std::uint32_t j = g.neighbours.indices[k];
    if (kind[j] == Kind::Fluid)
      sum += morrisPairWeight(g, k, eta2) * (v[j] - v[i]);
  }
  return sum;
}

/// The inverses L_f^-1, L_f = sum_j V_j r_ij grad w_ij^T over fluid j, of the corrected velocity
/// gradient below: they depend on the geometry alone, so the biharmonic form's two passes share
/// them. Where L_f is near singular (a particle with too few fluid neighbours around it) the
/// inverse is left 0, so its gradient is 0 and the pair differences are damped as they are.
std::vector<Eigen::Matrix2d> fluidGradientInverses(const Geometry& g, std::span<const Kind> kind) {
  const std::size_t n = g.particleCount();
  std::vector<Eigen::Matrix2d> inverse(n, Eigen::Matrix2d::Zero());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t s = 0; s < static_cast<std::ptrdiff_t>(n); ++s) {
    const auto i = static_cast<std::size_t>(s);
    if (kind[i] != Kind::Fluid)
      continue;
    Eigen::Matrix2d L = Eigen::Matrix2d::Zero();
    for (std::size_t k = g.neighbours.offsets[i]; k < g.neighbours.offsets[i + 1]; ++k)
      if (kind[g.neighbours.indices[k]] == Kind::Fluid)
        L += g.volume[g.neighbours.indices[k]] * g.r_ij[k] * g.grad_w[k].transpose();
    if (std::abs(L.determinant()) > 1e-3 * L.squaredNorm())
      inverse[i] = L.inverse();
  }
  return inverse;
}

/// grad v at fluid particles from their fluid neighbours alone, corrected to be exact for
/// linear fields: (sum_j V_j (v_j - v_i) grad w_ij^T) L_f^-1 (fluidGradientInverses). Walls are
/// left out so that a wall's own velocity (0 beside a free-slip flow) does not read as shear.
std::vector<Eigen::Matrix2d> fluidVelocityGradients(const Geometry& g, std::span<const Vec2> v,
                                                    std::span<const Kind> kind,
                                                    std::span<const Eigen::Matrix2d> inverse) {
  const std::size_t n = g.particleCount();
  std::vector<Eigen::Matrix2d> grad(n, Eigen::Matrix2d::Zero());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t s = 0; s < static_cast<std::ptrdiff_t>(n); ++s) {
    const auto i = static_cast<std::size_t>(s);
    if (kind[i] != Kind::Fluid)
      continue;
    Eigen::Matrix2d S = Eigen::Matrix2d::Zero();
    for (std::size_t k = g.neighbours.offsets[i]; k < g.neighbours.offsets[i + 1]; ++k) {
      const std::uint32_t j = g.neighbours.indices[k];
      if (kind[j] == Kind::Fluid)
        S += g.volume[j] * (v[j] - v[i]) * g.grad_w[k].transpose();
    }
    grad[i] = S * inverse[i];
  }
  return grad;
}

/// noiseViscousAcceleration with the gradient inverses given.
std::vector<Vec2> noiseViscous(const Geometry& g, double nu, std::span<const Vec2> v,
                               std::span<const Kind> kind,
                               std::span<const Eigen::Matrix2d> inverse) {
  const std::size_t n = g.particleCount();
  const std::vector<Eigen::Matrix2d> grad = fluidVelocityGradients(g, v, kind, inverse);
  const double eta2 = 0.01 * g.h * g.h;
  std::vector<Vec2> a(n, Vec2::Zero());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t s = 0; s < static_cast<std::ptrdiff_t>(n); ++s) {
    const auto i = static_cast<std::size_t>(s);
    if (kind[i] != Kind::Fluid)
      continue;
    Vec2 sum = Vec2::Zero();
    for (std::size_t k = g.neighbours.offsets[i]; k < g.neighbours.offsets[i + 1]; ++k) {
      const std::uint32_t j = g.neighbours.indices[k];
      if (kind[j] != Kind::Fluid)
        continue;
      const Vec2& r = g.r_ij[k];
      const Vec2 linear = 0.5 * (grad[i] + grad[j]) * r;
      sum += morrisPairWeight(g, k, eta2) * (v[j] - v[i] - linear);
    }
    a[i] = nu * sum;
  }
  return a;
}

} // namespace

std::vector<Vec2> viscousAcceleration(const Geometry& g, const Sph2Geometry* sph2,
                                      ViscousLaplacian laplacian, double nu, bool no_slip,
                                      std::span<const Vec2> v, std::span<const Kind> kind) {
  const std::size_t n = g.particleCount();
  std::vector<Vec2> a(n, Vec2::Zero());
  if (!no_slip) {
    const double eta2 = 0.01 * g.h * g.h;
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i)
      if (kind[i] == Kind::Fluid)
        a[i] = nu * fluidOnlyMorris(g, v, kind, static_cast<std::size_t>(i), eta2);
    return a;
  }
  // The SPH(2) Laplacian as its stencil: the same values, except that rows with a weak
  // diagonal (sparse splash, near-singular M_i) take Morris weights, as in the PPE. Applied
  // directly, nu lap v gave a splash particle of the 5 mm dam break a 13 m/s kick in one step
  // (2.7e4 m/s^2, measured at t = 1.85 s).
  PpeStencil stencil;
  if (laplacian == ViscousLaplacian::Sph2) {
    if (!sph2)
      throw std::logic_error("viscousAcceleration: SPH(2) Laplacian without SPH(2) geometry");
    stencil = ppeStencilSph2(g, *sph2);
  }
  for (int c = 0; c < 2; ++c) {
    const std::vector<double> vc = component(v, c);
    const std::vector<double> lap = laplacian == ViscousLaplacian::Sph2
                                        ? applyStencil(g, stencil, vc)
                                        : laplacianMorris(g, vc);
    for (std::size_t i = 0; i < n; ++i)
      if (kind[i] == Kind::Fluid)
        a[i][c] = nu * lap[i];
  }
  return a;
}

std::vector<Vec2> noiseViscousAcceleration(const Geometry& g, double nu, std::span<const Vec2> v,
                                           std::span<const Kind> kind) {
  return noiseViscous(g, nu, v, kind, fluidGradientInverses(g, kind));
}

double noiseDampingSpectralBound(const Geometry& g, std::span<const Kind> kind) {
  const std::size_t n = g.particleCount();
  const double h2 = g.h * g.h, eta2 = 0.01 * h2;
  double bound = 0.0;
#pragma omp parallel for schedule(static) reduction(max : bound)
  for (std::ptrdiff_t s = 0; s < static_cast<std::ptrdiff_t>(n); ++s) {
    const auto i = static_cast<std::size_t>(s);
    if (kind[i] != Kind::Fluid)
      continue;
    double diagonal = 0.0;
    for (std::size_t k = g.neighbours.offsets[i]; k < g.neighbours.offsets[i + 1]; ++k) {
      if (kind[g.neighbours.indices[k]] == Kind::Fluid)
        diagonal += std::abs(morrisPairWeight(g, k, eta2));
    }
    bound = std::max(bound, 2.0 * h2 * diagonal);
  }
  return bound;
}

double noiseDampingLimit(NoiseDampingForm form, double lambda, double mu) {
  const double rate = lambda * (form == NoiseDampingForm::Viscous ? mu : mu * mu);
  return rate > 0.0 ? 2.0 / rate : std::numeric_limits<double>::infinity();
}

int noiseDampingSubsteps(NoiseDampingForm form, double lambda, double mu, double dt) {
  const double limit = noiseDampingLimit(form, lambda, mu);
  return static_cast<int>(std::max(1.0, std::ceil(dt / limit)));
}

std::vector<Vec2> noiseDampingAcceleration(const Geometry& g, NoiseDampingForm form, double lambda,
                                           double h, std::span<const Vec2> v,
                                           std::span<const Kind> kind) {
  const double h2 = h * h;
  const std::vector<Eigen::Matrix2d> inverse = fluidGradientInverses(g, kind);
  if (form == NoiseDampingForm::Viscous)
    return noiseViscous(g, lambda * h2, v, kind, inverse);
  const std::vector<Vec2> once = noiseViscous(g, h2, v, kind, inverse);
  return noiseViscous(g, -lambda * h2, once, kind, inverse);
}

std::vector<Vec2> pressureGradient(const Geometry& g, const Sph2Geometry* sph2,
                                   PressureGradientForm form, GradientKernel kernel,
                                   std::span<const double> p, std::span<const double> mass,
                                   std::span<const double> density,
                                   std::span<const Vec2> compatible_kernel) {
  if (form == PressureGradientForm::Difference) {
    switch (kernel) {
    case GradientKernel::Standard: return gradientStandard(g, p);
    case GradientKernel::Corrected: return gradientCorrected(g, p);
    case GradientKernel::Compatible:
    case GradientKernel::Sbp:
      if (compatible_kernel.size() != g.neighbours.pairCount())
        throw std::logic_error("pressureGradient: per-pair kernel missing");
      return gradientWithKernel(g, p, compatible_kernel);
    case GradientKernel::Sph2:
      if (!sph2)
        throw std::logic_error("pressureGradient: SPH(2) gradient without SPH(2) geometry");
      return sph2Derivatives(g, *sph2, p).gradient;
    }
  }
  const std::size_t n = g.particleCount();
  std::vector<Vec2> out(n);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i) {
    Vec2 sum = Vec2::Zero();
    const double pi_term = p[i] / (density[i] * density[i]);
    for (std::size_t k = g.neighbours.offsets[i]; k < g.neighbours.offsets[i + 1]; ++k) {
      const std::uint32_t j = g.neighbours.indices[k];
      sum += mass[j] * (pi_term + p[j] / (density[j] * density[j])) * g.grad_w[k];
    }
    out[i] = density[i] * sum;
  }
  return out;
}

std::vector<Vec2> xsphCorrection(const Geometry& g, double epsilon, std::span<const Vec2> v,
                                 std::span<const double> mass, std::span<const double> density,
                                 std::span<const Kind> kind) {
  const std::size_t n = g.particleCount();
  std::vector<Vec2> out(n, Vec2::Zero());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i) {
    if (kind[i] != Kind::Fluid)
      continue;
    Vec2 sum = Vec2::Zero();
    for (std::size_t k = g.neighbours.offsets[i]; k < g.neighbours.offsets[i + 1]; ++k) {
      const std::uint32_t j = g.neighbours.indices[k];
      if (kind[j] == Kind::Fluid)
        sum += 2.0 * mass[j] / (density[i] + density[j]) * g.w_ij[k] * (v[j] - v[i]);
    }
    out[i] = epsilon * sum;
  }
  return out;
}

} // namespace isph2
