#include "operators/basic_operators.hpp"

#include <stdexcept>
#include <string>

namespace isph2 {

void checkFieldSize(const Geometry& g, std::size_t size, const char* what) {
  if (size != g.particleCount())
    throw std::invalid_argument(std::string(what) + ": field has " + std::to_string(size) +
                                " values for " + std::to_string(g.particleCount()) + " particles");
}

namespace {

/// sum_j V_j phi_ij kernelGradient[k] over the neighbours of every particle.
std::vector<Vec2> gradientWith(const Geometry& g, std::span<const double> phi,
                               std::span<const Vec2> kernel_gradient) {
  const auto n = static_cast<std::ptrdiff_t>(g.particleCount());
  const auto& nl = g.neighbours;
  std::vector<Vec2> out(g.particleCount());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    Vec2 sum = Vec2::Zero();
    for (std::size_t k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k) {
      const std::uint32_t j = nl.indices[k];
      sum += g.volume[j] * (phi[j] - phi[i]) * kernel_gradient[k];
    }
    out[i] = sum;
  }
  return out;
}

double divergenceAt(const Geometry& g, std::span<const Vec2> v, std::size_t i,
                    std::span<const Vec2> kernel_gradient) {
  const auto& nl = g.neighbours;
  double sum = 0.0;
  for (std::size_t k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k) {
    const std::uint32_t j = nl.indices[k];
    sum += g.volume[j] * (v[j] - v[i]).dot(kernel_gradient[k]);
  }
  return sum;
}

} // namespace

std::vector<Vec2> gradientWithKernel(const Geometry& g, std::span<const double> phi,
                                     std::span<const Vec2> kernel_gradient) {
  checkFieldSize(g, phi.size(), "gradientWithKernel");
  return gradientWith(g, phi, kernel_gradient);
}

std::vector<double> divergenceWithKernel(const Geometry& g, std::span<const Vec2> v,
                                         std::span<const Vec2> kernel_gradient) {
  checkFieldSize(g, v.size(), "divergenceWithKernel");
  std::vector<double> out(g.particleCount());
  const auto n = static_cast<std::ptrdiff_t>(g.particleCount());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i)
    out[i] = divergenceAt(g, v, i, kernel_gradient);
  return out;
}

std::vector<Vec2> gradientStandard(const Geometry& g, std::span<const double> phi) {
  checkFieldSize(g, phi.size(), "gradientStandard");
  return gradientWith(g, phi, g.grad_w);
}

std::vector<Vec2> gradientCorrected(const Geometry& g, std::span<const double> phi) {
  checkFieldSize(g, phi.size(), "gradientCorrected");
  return gradientWith(g, phi, g.grad_w_corrected);
}

std::vector<double> laplacianMorris(const Geometry& g, std::span<const double> phi,
                                    double eta2_factor) {
  checkFieldSize(g, phi.size(), "laplacianMorris");
  const double eta2 = eta2_factor * g.h * g.h;
  const auto n = static_cast<std::ptrdiff_t>(g.particleCount());
  const auto& nl = g.neighbours;
  std::vector<double> out(g.particleCount());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    double sum = 0.0;
    for (std::size_t k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k) {
      const std::uint32_t j = nl.indices[k];
      sum += 2.0 * g.volume[j] * (phi[j] - phi[i]) * g.r_ij[k].dot(g.grad_w[k]) /
             (g.r_ij[k].squaredNorm() + eta2);
    }
    out[i] = sum;
  }
  return out;
}

std::vector<double> divergenceStandard(const Geometry& g, std::span<const Vec2> v) {
  checkFieldSize(g, v.size(), "divergenceStandard");
  std::vector<double> out(g.particleCount());
  const auto n = static_cast<std::ptrdiff_t>(g.particleCount());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i)
    out[i] = divergenceAt(g, v, i, g.grad_w);
  return out;
}

std::vector<double> divergenceCorrected(const Geometry& g, std::span<const Vec2> v) {
  checkFieldSize(g, v.size(), "divergenceCorrected");
  std::vector<double> out(g.particleCount());
  const auto n = static_cast<std::ptrdiff_t>(g.particleCount());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i)
    out[i] = divergenceAt(g, v, i, g.grad_w_corrected);
  return out;
}

std::vector<double> divergenceNearSurface(const Geometry& g, std::span<const Vec2> v,
                                          double det_threshold) {
  checkFieldSize(g, v.size(), "divergenceNearSurface");
  std::vector<double> out(g.particleCount());
  const auto n = static_cast<std::ptrdiff_t>(g.particleCount());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i)
    out[i] = divergenceAt(g, v, i, g.det_L[i] <= det_threshold ? g.grad_w : g.grad_w_corrected);
  return out;
}

} // namespace isph2
