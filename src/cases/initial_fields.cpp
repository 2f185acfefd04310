#include "cases/initial_fields.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace isph2 {

double rotatingSquarePressure(const Vec2& r, const Vec2& centre, double side, double omega,
                              double density, int terms) {
  const double pi = std::numbers::pi, L = side;
  const Vec2 s = r - centre + Vec2::Constant(0.5 * L); // x*, y* in [0, L]
  // The double series factorises but for the denominator: tabulate the sines once.
  std::vector<double> sx, sy;
  for (int m = 1; m <= terms; m += 2) {
    sx.push_back(std::sin(m * pi * s.x() / L));
    sy.push_back(std::sin(m * pi * s.y() / L));
  }
  double p = 0.0;
  for (std::size_t a = 0; a < sx.size(); ++a)
    for (std::size_t b = 0; b < sy.size(); ++b) {
      const double m = 2.0 * a + 1.0, n = 2.0 * b + 1.0;
      p += sx[a] * sy[b] / (m * n * (m * m + n * n));
    }
  // -32 rho omega^2 / (m n pi^2 [(m pi/L)^2 + (n pi/L)^2]) = -32 rho omega^2 L^2 /
  // (pi^4 m n (m^2 + n^2)).
  return -32.0 * density * omega * omega * L * L / (pi * pi * pi * pi) * p;
}

Vec2 taylorGreenVelocity(const Vec2& r, const Periodicity& box, double speed, double nu,
                         double t) {
  const double L = box.hi.x() - box.lo.x(), k = 2.0 * std::numbers::pi / L;
  const Vec2 s = r - box.lo;
  const double decay = std::exp(-2.0 * k * k * nu * t);
  return speed * decay *
         Vec2(-std::cos(k * s.x()) * std::sin(k * s.y()), std::sin(k * s.x()) * std::cos(k * s.y()));
}

double taylorGreenPressure(const Vec2& r, const Periodicity& box, double speed, double nu,
                           double t, double density) {
  const double L = box.hi.x() - box.lo.x(), k = 2.0 * std::numbers::pi / L;
  const Vec2 s = r - box.lo;
  const double decay = std::exp(-2.0 * k * k * nu * t);
  return -0.25 * density * speed * speed * decay * decay *
         (std::cos(2.0 * k * s.x()) + std::cos(2.0 * k * s.y()));
}

Vec2 standingWaveVelocity(const Vec2& r, double width, double depth, int mode, double speed) {
  const double k = mode * std::numbers::pi / width;
  // cosh(k y) / cosh(k depth) and sinh(k y) / cosh(k depth) without overflow for short waves.
  const double decay = std::exp(k * (r.y() - depth)) / (1.0 + std::exp(-2.0 * k * depth));
  const double e = std::exp(-2.0 * k * r.y());
  return speed * decay * Vec2(-std::sin(k * r.x()) * (1.0 + e), std::cos(k * r.x()) * (1.0 - e));
}

Vec2 fluidCentroid(const ParticleSet& p) {
  Vec2 sum = Vec2::Zero();
  double count = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Fluid) {
      sum += p.position[i];
      count += 1;
    }
  return count > 0 ? Vec2(sum / count) : Vec2::Zero();
}

namespace {

/// Still-water depth above a point: the top of the highest fluid block over its x (walls
/// take the x of the nearest point inside the tank).
double hydrostaticPressure(const CaseDefinition& def, const Vec2& r) {
  if (!def.physics.gravity)
    return 0.0;
  double x = r.x();
  if (def.tank)
    x = std::clamp(x, 0.0, def.tank->width);
  double top = -1e300;
  for (const FluidBlock& b : def.fluid)
    if (x >= b.origin.x() - 1e-12 && x <= b.origin.x() + b.size.x() + 1e-12)
      top = std::max(top, b.origin.y() + b.size.y());
  const double g = def.physics.gravity->norm();
  return top > r.y() ? def.physics.density * g * (top - r.y()) : 0.0;
}

/// Still-water depth of a tank case: the top of its highest fluid block above the floor.
double fluidTop(const CaseDefinition& def) {
  double top = 0.0;
  for (const FluidBlock& b : def.fluid)
    top = std::max(top, b.origin.y() + b.size.y());
  return top;
}

/// Side of the rotating square: the larger extent of the first fluid block.
double squareSide(const CaseDefinition& def) {
  return def.fluid.empty() ? 0.0 : def.fluid.front().size.maxCoeff();
}

} // namespace

void setInitialFields(const CaseDefinition& def, ParticleSet& p) {
  const Vec2 centre = fluidCentroid(p);
  const InitialConditions& ic = def.initial;
  const double rho = def.physics.density, nu = def.physics.kinematic_viscosity;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Fluid) {
      p.velocity[i] = Vec2::Zero();
      p.pressure[i] = ic.pressure == InitialPressure::Hydrostatic
                          ? hydrostaticPressure(def, p.position[i])
                          : 0.0;
      continue;
    }
    const Vec2& r = p.position[i];
    switch (ic.velocity) {
    case InitialVelocity::Rest: p.velocity[i] = Vec2::Zero(); break;
    case InitialVelocity::RigidRotation:
      p.velocity[i] = ic.omega * Vec2(-(r.y() - centre.y()), r.x() - centre.x());
      break;
    case InitialVelocity::TaylorGreen:
      p.velocity[i] = taylorGreenVelocity(r, def.periodic, ic.speed, nu, 0.0);
      break;
    case InitialVelocity::StandingWave:
      p.velocity[i] = standingWaveVelocity(r, def.tank->width, fluidTop(def), ic.mode, ic.speed);
      break;
    }
    switch (ic.pressure) {
    case InitialPressure::Zero: p.pressure[i] = 0.0; break;
    case InitialPressure::Hydrostatic: p.pressure[i] = hydrostaticPressure(def, r); break;
    case InitialPressure::RotatingSquareSeries:
      p.pressure[i] = rotatingSquarePressure(r, centre, squareSide(def), ic.omega, rho);
      break;
    case InitialPressure::TaylorGreen:
      p.pressure[i] = taylorGreenPressure(r, def.periodic, ic.speed, nu, 0.0, rho);
      break;
    }
  }
}

} // namespace isph2
