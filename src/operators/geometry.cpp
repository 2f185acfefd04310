#include "operators/geometry.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace isph2 {

void GeometrySettings::validate() const {
  if (!(min_L_condition >= 0.0 && min_L_condition < 1.0))
    throw std::invalid_argument("geometry: min_L_condition = " + std::to_string(min_L_condition) +
                                " must be in [0, 1)");
}

Eigen::Vector2d symmetricEigenvalues(const Eigen::Matrix2d& m) {
  const double a = m(0, 0), d = m(1, 1), b = 0.5 * (m(0, 1) + m(1, 0));
  const double mean = 0.5 * (a + d);
  const double radius = std::hypot(0.5 * (a - d), b);
  return {mean - radius, mean + radius};
}

namespace {

void checkInputs(std::span<const Vec2> positions, std::span<const double> volume,
                 const NeighbourList& neighbours) {
  if (volume.size() != positions.size())
    throw std::invalid_argument("geometry: " + std::to_string(volume.size()) + " volumes for " +
                                std::to_string(positions.size()) + " particles");
  if (neighbours.particleCount() != positions.size())
    throw std::invalid_argument("geometry: neighbour list is for " +
                                std::to_string(neighbours.particleCount()) + " particles, not " +
                                std::to_string(positions.size()));
  for (std::size_t i = 0; i < volume.size(); ++i)
    if (!(volume[i] > 0.0) || !std::isfinite(volume[i]))
      throw std::invalid_argument("geometry: particle " + std::to_string(i) + " has volume " +
                                  std::to_string(volume[i]) + " (must be positive and finite)");
}

/// w, grad w of pairs [from, to) from their r_ij, one pair at a time.
template <class K>
void kernelOfPairs(const K& kernel, Geometry& g, std::size_t from, std::size_t to) {
  for (std::size_t k = from; k < to; ++k) {
    const Vec2& rij = g.r_ij[k];
    const double r = rij.norm();
    g.w_ij[k] = kernel.w(r);
    // Coincident points: the direction is undefined and the kernel slope is zero there.
    g.grad_w[k] = r > 0.0 ? Vec2(-kernel.dwdr(r) / r * rij) : Vec2::Zero();
  }
}

#if defined(__SSE2__)
/// The same for the Wendland C2 kernel, two pairs at a time (WendlandC2::wAndSlope2): the
/// same bits as kernelOfPairs.
void kernelOfPairs(const WendlandC2& kernel, Geometry& g, std::size_t from, std::size_t to) {
  const double* rij = g.r_ij.data()->data(); // x0 y0 x1 y1 ...
  double* grad = g.grad_w.data()->data();
  const __m128d zero = _mm_setzero_pd(), sign = _mm_set1_pd(-0.0);
  std::size_t k = from;
  for (; k + 1 < to; k += 2) {
    const __m128d p0 = _mm_loadu_pd(rij + 2 * k), p1 = _mm_loadu_pd(rij + 2 * k + 2);
    const __m128d x = _mm_unpacklo_pd(p0, p1), y = _mm_unpackhi_pd(p0, p1);
    const __m128d r = _mm_sqrt_pd(_mm_add_pd(_mm_mul_pd(x, x), _mm_mul_pd(y, y)));
    __m128d w, dwdr;
    kernel.wAndSlope2(r, w, dwdr);
    _mm_storeu_pd(g.w_ij.data() + k, w);
    const __m128d slope = _mm_div_pd(_mm_xor_pd(dwdr, sign), r); // -dwdr / r
    const __m128d apart = _mm_cmpgt_pd(r, zero);
    const __m128d gx = _mm_and_pd(apart, _mm_mul_pd(slope, x));
    const __m128d gy = _mm_and_pd(apart, _mm_mul_pd(slope, y));
    _mm_storeu_pd(grad + 2 * k, _mm_unpacklo_pd(gx, gy));
    _mm_storeu_pd(grad + 2 * k + 2, _mm_unpackhi_pd(gx, gy));
  }
  kernelOfPairs<WendlandC2>(kernel, g, k, to);
}
#endif

/// Per-pair kernel values and gradients; the kernel type is fixed for the whole loop. The
/// pair vectors row by row (a gather of positions), then the kernel over the pairs as one
/// flat range, which the Wendland C2 kernel evaluates two pairs at a time.
template <class K>
void computePairs(std::span<const Vec2> positions, const K& kernel, Geometry& g) {
  const auto n = static_cast<std::ptrdiff_t>(g.particleCount());
  const std::size_t pairs = g.neighbours.pairCount();
#pragma omp parallel
  {
#pragma omp for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      const auto& nl = g.neighbours;
      for (std::size_t k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k)
        g.r_ij[k] = g.periodic.minimumImage(positions[nl.indices[k]] - positions[i]);
    }
    // (the implicit barrier: every r_ij is written)
    int threads = 1, t = 0;
#ifdef _OPENMP
    threads = omp_get_num_threads();
    t = omp_get_thread_num();
#endif
    kernelOfPairs(kernel, g, pairs * static_cast<std::size_t>(t) / threads,
                  pairs * static_cast<std::size_t>(t + 1) / threads);
  }
}

/// L_i, its inverse (or the documented fallback), det L_i, lambda_min, corrected gradients.
void computeMomentMatrices(const GeometrySettings& settings, Geometry& g) {
  const auto n = static_cast<std::ptrdiff_t>(g.particleCount());
  std::size_t fallbacks = 0;
#pragma omp parallel for schedule(static) reduction(+ : fallbacks)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const auto& nl = g.neighbours;
    Eigen::Matrix2d L = Eigen::Matrix2d::Zero();
    for (std::size_t k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k)
      L += g.volume[nl.indices[k]] * g.grad_w[k] * g.r_ij[k].transpose();
    const Eigen::Vector2d eig = symmetricEigenvalues(L);
    const bool singular = !(eig[1] > 1e-12) || eig[0] <= settings.min_L_condition * eig[1];
    g.L[i] = L;
    g.det_L[i] = L.determinant();
    g.lambda_min[i] = eig[0];
    g.L_inv[i] = singular ? Eigen::Matrix2d::Identity() : Eigen::Matrix2d(L.inverse());
    g.L_fallback[i] = singular ? 1 : 0;
    fallbacks += singular ? 1 : 0;
    for (std::size_t k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k)
      g.grad_w_corrected[k] = g.L_inv[i] * g.grad_w[k];
  }
  g.L_fallback_count = fallbacks;
}

} // namespace

void rebuildGeometry(Geometry& g, std::span<const Vec2> positions, std::span<const double> volume,
                     NeighbourList neighbours, const Kernel& kernel,
                     const GeometrySettings& settings, const Periodicity& periodic) {
  settings.validate();
  checkInputs(positions, volume, neighbours);
  g.neighbours = std::move(neighbours);
  g.periodic = periodic;
  g.h = std::visit([](const auto& k) { return k.h(); }, kernel);
  g.support = kernelSupport(kernel);
  const std::size_t n = positions.size(), pairs = g.neighbours.pairCount();
  g.volume.assign(volume.begin(), volume.end());
  g.r_ij.resize(pairs);
  g.w_ij.resize(pairs);
  g.grad_w.resize(pairs);
  g.grad_w_corrected.resize(pairs);
  g.L.resize(n);
  g.L_inv.resize(n);
  g.det_L.resize(n);
  g.lambda_min.resize(n);
  g.L_fallback.resize(n);
  std::visit([&](const auto& k) { computePairs(positions, k, g); }, kernel);
  computeMomentMatrices(settings, g);
}

Geometry buildGeometry(std::span<const Vec2> positions, std::span<const double> volume,
                       NeighbourList neighbours, const Kernel& kernel,
                       const GeometrySettings& settings) {
  Geometry g;
  rebuildGeometry(g, positions, volume, std::move(neighbours), kernel, settings);
  return g;
}

Geometry buildGeometry(std::span<const Vec2> positions, std::span<const double> volume,
                       const Kernel& kernel, const GeometrySettings& settings) {
  return buildGeometry(positions, volume, findNeighbours(positions, kernelSupport(kernel)), kernel,
                       settings);
}

} // namespace isph2
