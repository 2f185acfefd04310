#include "solver/wave_gauges.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace isph2 {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double kernelValue(const Kernel& kernel, double r) {
  return std::visit([r](const auto& k) { return k.w(r); }, kernel);
}

} // namespace

SurfaceProbe::SurfaceProbe(const ParticleSet& particles, const Kernel& kernel, double spacing)
    : p_(particles), kernel_(kernel), support_(kernelSupport(kernel)), spacing_(spacing) {
  double lo = std::numeric_limits<double>::max(), hi = -lo;
  for (std::size_t i = 0; i < p_.size(); ++i)
    if (p_.kind[i] == Kind::Fluid) {
      lo = std::min(lo, p_.position[i].x());
      hi = std::max(hi, p_.position[i].x());
    }
  if (hi < lo)
    return; // no fluid: every query finds nothing
  x0_ = lo;
  columns_.resize(static_cast<std::size_t>((hi - lo) / support_) + 1);
  for (std::size_t i = 0; i < p_.size(); ++i)
    if (p_.kind[i] == Kind::Fluid)
      columns_[static_cast<std::size_t>((p_.position[i].x() - x0_) / support_)].push_back(
          static_cast<std::uint32_t>(i));
}

/// Calls f(j) for the fluid particles in the columns that can reach r.x() within a support.
template <class F>
void SurfaceProbe::forNear(const Vec2& r, F&& f) const {
  if (columns_.empty())
    return;
  const double c = std::floor((r.x() - x0_) / support_);
  for (double k = c - 1; k <= c + 1; ++k)
    if (k >= 0 && k < static_cast<double>(columns_.size()))
      for (std::uint32_t j : columns_[static_cast<std::size_t>(k)])
        f(j);
}

double SurfaceProbe::fluidFraction(const Vec2& r) const {
  double phi = 0.0;
  forNear(r, [&](std::uint32_t j) {
    phi += p_.volume[j] * kernelValue(kernel_, (p_.position[j] - r).norm());
  });
  return phi;
}

double SurfaceProbe::surfaceHeight(double x) const {
  // The particles that can contribute on the vertical line through x.
  std::vector<std::uint32_t> near;
  double top = -std::numeric_limits<double>::max(), bottom = -top;
  forNear(Vec2(x, 0.0), [&](std::uint32_t j) {
    if (std::abs(p_.position[j].x() - x) < support_) {
      near.push_back(j);
      top = std::max(top, p_.position[j].y());
      bottom = std::min(bottom, p_.position[j].y());
    }
  });
  if (near.empty())
    return kNaN;
  auto phi = [&](double y) {
    double sum = 0.0;
    for (std::uint32_t j : near)
      sum += p_.volume[j] * kernelValue(kernel_, (p_.position[j] - Vec2(x, y)).norm());
    return sum;
  };
  // Scan down from a support above the top particle (phi = 0 there) in half spacings to the
  // first point inside the water, then bisect the crossing.
  double above = top + support_, below = above;
  for (;;) {
    below -= 0.5 * spacing_;
    if (below < bottom - support_)
      return kNaN; // a film too thin to fill half the kernel anywhere
    if (phi(below) >= 0.5)
      break;
    above = below;
  }
  while (above - below > 1e-6 * spacing_) {
    const double mid = 0.5 * (above + below);
    (phi(mid) >= 0.5 ? below : above) = mid;
  }
  return 0.5 * (above + below);
}

Vec2 SurfaceProbe::velocity(const Vec2& r) const {
  double phi = 0.0;
  Vec2 sum = Vec2::Zero();
  forNear(r, [&](std::uint32_t j) {
    const double vw = p_.volume[j] * kernelValue(kernel_, (p_.position[j] - r).norm());
    phi += vw;
    sum += vw * p_.velocity[j];
  });
  if (phi < 0.5)
    return Vec2::Constant(kNaN);
  return sum / phi;
}

Crest findCrest(const SurfaceProbe& probe, double x_from, double x_to, double step) {
  std::vector<double> y;
  for (double x = x_from; x <= x_to + 1e-9 * step; x += step)
    y.push_back(probe.surfaceHeight(x));
  std::size_t best = y.size();
  for (std::size_t k = 0; k < y.size(); ++k)
    if (std::isfinite(y[k]) && (best == y.size() || y[k] > y[best]))
      best = k;
  if (best == y.size())
    return {kNaN, kNaN};
  Crest crest{x_from + static_cast<double>(best) * step, y[best]};
  if (best == 0 || best + 1 == y.size() || !std::isfinite(y[best - 1]) ||
      !std::isfinite(y[best + 1]))
    return crest;
  // Vertex of the parabola through the three samples around the best one.
  const double a = y[best - 1], b = y[best], c = y[best + 1], curvature = a - 2.0 * b + c;
  if (curvature < 0.0) {
    const double offset = 0.5 * (a - c) / curvature;
    crest.x += offset * step;
    crest.height = b - 0.25 * (a - c) * offset;
  }
  return crest;
}

} // namespace isph2
