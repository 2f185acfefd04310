#include "pointcloud/point_cloud.hpp"

#include "operators/basic_operators.hpp"

#include <cmath>
#include <stdexcept>

namespace isph2 {

void PointCloudSettings::validate() const {
  if (!(spacing >= 0.0) || !std::isfinite(spacing))
    throw std::invalid_argument("spacing = " + std::to_string(spacing) +
                                " must be non-negative and finite");
  if (!(smoothing_length >= 0.0) || !std::isfinite(smoothing_length))
    throw std::invalid_argument("smoothing_length = " + std::to_string(smoothing_length) +
                                " must be non-negative and finite");
  if (!(h_over_dx > 0.0) || !std::isfinite(h_over_dx))
    throw std::invalid_argument("h_over_dx = " + std::to_string(h_over_dx) +
                                " must be positive");
  if (!(h() > 0.0))
    throw std::invalid_argument("neither a spacing nor a smoothing length was given (both 0)");
  geometry.validate();
  sph2.validate();
}

std::vector<double> pointVolumes(std::size_t count, std::span<const double> given,
                                 const PointCloudSettings& settings) {
  if (!given.empty()) {
    if (given.size() != count)
      throw std::invalid_argument("volume array has " + std::to_string(given.size()) +
                                  " values for " + std::to_string(count) + " points");
    return {given.begin(), given.end()};
  }
  if (!(settings.spacing > 0.0))
    throw std::invalid_argument("no volume array and spacing = " +
                                std::to_string(settings.spacing) +
                                ": give a volume array or a positive spacing");
  return std::vector<double>(count, settings.spacing * settings.spacing);
}

namespace {

Geometry cloudGeometry(std::span<const Vec2> positions, std::span<const double> volume,
                       const PointCloudSettings& cloud) {
  cloud.validate();
  if (positions.empty())
    throw std::invalid_argument("the point cloud has no points");
  const std::vector<double> v = pointVolumes(positions.size(), volume, cloud);
  return buildGeometry(positions, v, makeKernel(cloud.kernel, cloud.h()), cloud.geometry);
}

/// Hessian as the gradient (by `gradient`) of each component of a gradient, symmetrised.
template <class GradientFn>
std::vector<Eigen::Vector3d> hessianOfGradient(const std::vector<Vec2>& grad,
                                               GradientFn gradient) {
  std::vector<double> gx(grad.size()), gy(grad.size());
  for (std::size_t i = 0; i < grad.size(); ++i) {
    gx[i] = grad[i].x();
    gy[i] = grad[i].y();
  }
  const std::vector<Vec2> dgx = gradient(gx), dgy = gradient(gy);
  std::vector<Eigen::Vector3d> hess(grad.size());
  for (std::size_t i = 0; i < grad.size(); ++i)
    hess[i] = {dgx[i].x(), dgy[i].y(), 0.5 * (dgx[i].y() + dgy[i].x())};
  return hess;
}

} // namespace

FreeSurfaceAnalysis analyseFreeSurface(std::span<const Vec2> positions,
                                       std::span<const double> volume,
                                       const PointCloudSettings& cloud,
                                       const SurfaceSettings& surface) {
  surface.validate();
  Geometry g = cloudGeometry(positions, volume, cloud);
  FreeSurfaceAnalysis a;
  a.surface = detectFreeSurface(g, surface);
  a.det_L = std::move(g.det_L);
  a.lambda_min = std::move(g.lambda_min);
  a.L_fallback_count = g.L_fallback_count;
  return a;
}

DerivativeOperator parseDerivativeOperator(std::string_view name) {
  if (name == "standard")
    return DerivativeOperator::Standard;
  if (name == "corrected")
    return DerivativeOperator::Corrected;
  if (name == "sph2")
    return DerivativeOperator::Sph2;
  throw std::invalid_argument("unknown operator '" + std::string(name) +
                              "' (expected standard, corrected or sph2)");
}

std::string derivativeOperatorName(DerivativeOperator op) {
  switch (op) {
  case DerivativeOperator::Standard: return "standard";
  case DerivativeOperator::Corrected: return "corrected";
  case DerivativeOperator::Sph2: return "sph2";
  }
  return "unknown";
}

FieldDerivatives computeDerivatives(std::span<const Vec2> positions,
                                    std::span<const double> volume,
                                    const PointCloudSettings& cloud, DerivativeOperator op,
                                    std::span<const double> phi) {
  if (phi.size() != positions.size())
    throw std::invalid_argument("field has " + std::to_string(phi.size()) + " values for " +
                                std::to_string(positions.size()) + " points");
  const Geometry g = cloudGeometry(positions, volume, cloud);
  FieldDerivatives d;
  switch (op) {
  case DerivativeOperator::Standard: {
    auto grad = [&g](const std::vector<double>& f) { return gradientStandard(g, f); };
    d.gradient = gradientStandard(g, phi);
    d.hessian = hessianOfGradient(d.gradient, grad);
    d.laplacian = laplacianMorris(g, phi, cloud.sph2.eta2_factor);
    break;
  }
  case DerivativeOperator::Corrected: {
    auto grad = [&g](const std::vector<double>& f) { return gradientCorrected(g, f); };
    d.gradient = gradientCorrected(g, phi);
    d.hessian = hessianOfGradient(d.gradient, grad);
    d.laplacian.resize(phi.size());
    for (std::size_t i = 0; i < phi.size(); ++i)
      d.laplacian[i] = d.hessian[i][0] + d.hessian[i][1];
    d.fallback_count = g.L_fallback_count;
    break;
  }
  case DerivativeOperator::Sph2: {
    const Sph2Geometry s = buildSph2Geometry(g, cloud.sph2);
    Sph2Derivatives r = sph2Derivatives(g, s, phi);
    d.gradient = std::move(r.gradient);
    d.hessian = std::move(r.hessian);
    d.laplacian = std::move(r.laplacian);
    d.fallback_count = r.fallback_count + g.L_fallback_count;
    break;
  }
  }
  return d;
}

} // namespace isph2
