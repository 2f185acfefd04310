#include "physics/piston.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace isph2 {

double GoringMotion::k() const {
  return std::sqrt(3.0 * wave_height / (4.0 * std::pow(depth, 3)));
}
double GoringMotion::celerity() const {
  return std::sqrt(gravity * (depth + wave_height));
}
double GoringMotion::lambda() const {
  return k_lambda / k();
}
double GoringMotion::stroke() const {
  return 2.0 * wave_height / (k() * depth);
}
double GoringMotion::duration() const {
  return (2.0 * lambda() + stroke() * std::tanh(k_lambda)) / celerity();
}

double GoringMotion::position(double t) const {
  t = std::clamp(t, 0.0, duration());
  const double kk = k(), c = celerity(), a = 0.5 * stroke(), lam = lambda();
  // F(X) = X - a [tanh(k (c t - X - lambda)) + tanh(k lambda)] rises strictly with X
  // (F' = 1 + a k sech^2 >= 1), and F(0) <= 0 <= F(2a) since the bracket lies in (0, 2):
  // one root in [0, 2a]. Newton steps that leave the shrinking bracket become bisections.
  auto F = [&](double X) {
    return X - a * (std::tanh(kk * (c * t - X - lam)) + std::tanh(k_lambda));
  };
  double lo = 0.0, hi = 2.0 * a, X = std::min(a, c * t); // X <= c t: the paddle is slower than c
  for (int it = 0; it < 200; ++it) {
    const double f = F(X);
    if (f == 0.0)
      return X;
    (f < 0.0 ? lo : hi) = X;
    const double s = 1.0 / std::cosh(kk * (c * t - X - lam));
    double next = X - f / (1.0 + a * kk * s * s);
    if (!(next > lo && next < hi))
      next = 0.5 * (lo + hi);
    if (std::abs(next - X) <= 1e-15 * (1.0 + std::abs(X)) || hi - lo <= 1e-16)
      return next;
    X = next;
  }
  return X;
}

double GoringMotion::velocity(double t) const {
  if (t <= 0.0 || t >= duration())
    return 0.0;
  const double s = 1.0 / std::cosh(k() * (celerity() * t - position(t) - lambda()));
  const double eta = wave_height * s * s;
  return celerity() * eta / (depth + eta);
}

double GoringMotion::elevation(double x, double t) const {
  const double s = 1.0 / std::cosh(k() * (x - celerity() * t + lambda()));
  return wave_height * s * s;
}

namespace {

/// Index of the segment [time[i], time[i + 1]) holding t, for t inside the table.
std::size_t segment(const std::vector<double>& time, double t) {
  const auto it = std::upper_bound(time.begin(), time.end(), t);
  return static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(
      it - time.begin() - 1, 0, static_cast<std::ptrdiff_t>(time.size()) - 2));
}

} // namespace

double TableMotion::positionAt(double t) const {
  if (time.size() < 2)
    throw std::logic_error("TableMotion: fewer than two rows");
  if (t <= time.front())
    return position.front();
  if (t >= time.back())
    return position.back();
  const std::size_t i = segment(time, t);
  const double f = (t - time[i]) / (time[i + 1] - time[i]);
  return position[i] + f * (position[i + 1] - position[i]);
}

double TableMotion::velocityAt(double t) const {
  if (time.size() < 2)
    throw std::logic_error("TableMotion: fewer than two rows");
  if (t < time.front() || t >= time.back())
    return 0.0;
  const std::size_t i = segment(time, t);
  return (position[i + 1] - position[i]) / (time[i + 1] - time[i]);
}

double WaveMaker::position(double t) const {
  if (const GoringMotion* g = goring())
    return g->position(t - start);
  const TableMotion& table = std::get<TableMotion>(motion);
  // A table is an absolute record: before its start time the paddle stands at its first X.
  return table.positionAt(t - start) - table.position.front();
}

double WaveMaker::velocity(double t) const {
  if (const GoringMotion* g = goring())
    return g->velocity(t - start);
  return std::get<TableMotion>(motion).velocityAt(t - start);
}

void movePiston(const std::optional<WaveMaker>& wave_maker, double dt,
                std::span<const std::int64_t> mirror, ParticleSet& next) {
  if (!wave_maker)
    return;
  auto onPiston = [&](std::size_t i) {
    if (next.kind[i] == Kind::Piston)
      return true;
    return next.kind[i] == Kind::Dummy && i < mirror.size() && mirror[i] >= 0 &&
           next.kind[static_cast<std::size_t>(mirror[i])] == Kind::Piston;
  };
  // Moved by the increment rather than set from a stored rest position, so a run continued
  // from any saved state moves the paddle on from where it stands.
  const double shift = wave_maker->position(next.time + dt) - wave_maker->position(next.time);
  const Vec2 v(wave_maker->velocity(next.time + dt), 0.0);
  for (std::size_t i = 0; i < next.size(); ++i)
    if (onPiston(i)) {
      next.position[i].x() += shift;
      next.velocity[i] = v;
    }
}

} // namespace isph2
