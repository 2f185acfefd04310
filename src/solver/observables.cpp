#include "solver/observables.hpp"

#include "cases/initial_fields.hpp"
#include "solver/solitary_wave.hpp"
#include "solver/step_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace isph2 {

std::vector<std::string> observableColumns(ObservableSet set) {
  switch (set) {
  case ObservableSet::None: return {"time"};
  case ObservableSet::Hydrostatic:
    return {"time", "p_bottom", "p_bottom_exact", "max_speed", "speed_limit", "through_wall"};
  case ObservableSet::DamBreak: return {"time", "T", "front_x", "Z", "column_height", "H"};
  case ObservableSet::RotatingSquare:
    return {"time", "p_centre", "p_centre_exact_t0", "kinetic_energy", "angular_momentum"};
  case ObservableSet::TaylorGreen:
    return {"time", "velocity_error", "kinetic_energy", "kinetic_energy_exact"};
  case ObservableSet::SolitaryWave: return solitaryWaveColumns(WaveProbes{});
  }
  return {"time"};
}

std::vector<std::string> observableColumns(const CaseDefinition& def) {
  if (def.observables == ObservableSet::SolitaryWave)
    return solitaryWaveColumns(def.probes);
  return observableColumns(def.observables);
}

double probePressure(const ParticleSet& p, const Vec2& at, double dx) {
  double sum = 0.0, weight = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Fluid)
      continue;
    const double r = (p.position[i] - at).norm() / (1.5 * dx);
    if (r >= 1.0)
      continue;
    const double w = (1.0 - r) * (1.0 - r);
    sum += w * p.pressure[i];
    weight += w;
  }
  return weight > 0.0 ? sum / weight : std::numeric_limits<double>::quiet_NaN();
}

namespace {

/// The extent a block's particles actually fill: a whole number of spacings.
Vec2 filledSize(const FluidBlock& b, double dx) {
  return dx * Vec2(std::lround(b.size.x() / dx), std::lround(b.size.y() / dx));
}

double gravityMagnitude(const CaseDefinition& def) {
  return def.physics.gravity ? def.physics.gravity->norm() : 0.0;
}

std::vector<double> hydrostatic(const CaseDefinition& def, const ParticleSet& p) {
  // Bottom pressure: the mean pressure of the floor's wall particles in the middle half of
  // the tank (away from the corners), against rho g H. The wall row lies dx/2 below the
  // floor and the p = 0 surface row dx/2 below the still-water level, so rho g H is the
  // discrete solution's target there.
  const FluidBlock& b = def.fluid.front();
  const double g = gravityMagnitude(def), H = filledSize(b, def.dx).y();
  const double x0 = b.origin.x() + 0.25 * b.size.x(), x1 = b.origin.x() + 0.75 * b.size.x();
  double sum = 0.0, count = 0.0;
  std::size_t through = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2& r = p.position[i];
    if (p.kind[i] == Kind::Wall && std::abs(r.y() - (b.origin.y() - 0.5 * def.dx)) < 0.25 * def.dx &&
        r.x() > x0 && r.x() < x1) {
      sum += p.pressure[i];
      count += 1;
    }
    if (p.kind[i] == Kind::Fluid && def.tank &&
        (r.x() < -0.5 * def.dx || r.x() > def.tank->width + 0.5 * def.dx || r.y() < -0.5 * def.dx))
      ++through;
  }
  const Energies e = energies(p, def.physics.gravity);
  return {p.time,         count > 0 ? sum / count : 0.0,   def.physics.density * g * H,
          e.max_speed,    0.01 * std::sqrt(g * H),        static_cast<double>(through)};
}

std::vector<double> damBreak(const CaseDefinition& def, const ParticleSet& p) {
  // Martin & Moyce measure from the wall behind the column: the column's left edge.
  const FluidBlock& b = def.fluid.front();
  const Vec2 size = filledSize(b, def.dx);
  const double a = size.x(), g = gravityMagnitude(def), x0 = b.origin.x();
  double front = 0.0, column = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Fluid)
      continue;
    const Vec2 r = p.position[i] - Vec2(x0, b.origin.y());
    if (r.y() < 3.0 * def.dx) // the surge front runs along the floor
      front = std::max(front, r.x() + 0.5 * def.dx);
    if (r.x() < 2.0 * def.dx) // the residual column against the back wall
      column = std::max(column, r.y() + 0.5 * def.dx);
  }
  return {p.time, p.time * std::sqrt(2.0 * g / a), front, front / a, column, column / size.y()};
}

std::vector<double> rotatingSquare(const CaseDefinition& def, const ParticleSet& p) {
  const Vec2 c = fluidCentroid(p);
  double ke = 0.0, L = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Fluid)
      continue;
    const Vec2 r = p.position[i] - c;
    ke += 0.5 * p.mass[i] * p.velocity[i].squaredNorm();
    L += p.mass[i] * (r.x() * p.velocity[i].y() - r.y() * p.velocity[i].x());
  }
  const double side = filledSize(def.fluid.front(), def.dx).maxCoeff();
  return {p.time, probePressure(p, c, def.dx),
          rotatingSquarePressure(c, c, side, def.initial.omega, def.physics.density), ke, L};
}

std::vector<double> taylorGreen(const CaseDefinition& def, const ParticleSet& p) {
  const double U = def.initial.speed, nu = def.physics.kinematic_viscosity;
  double err = 0.0, ke = 0.0, ke_exact = 0.0, count = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Fluid)
      continue;
    const Vec2 exact = taylorGreenVelocity(p.position[i], def.periodic, U, nu, p.time);
    err += (p.velocity[i] - exact).squaredNorm();
    ke += 0.5 * p.mass[i] * p.velocity[i].squaredNorm();
    ke_exact += 0.5 * p.mass[i] * exact.squaredNorm();
    count += 1;
  }
  return {p.time, count > 0 ? std::sqrt(err / count) / U : 0.0, ke, ke_exact};
}

} // namespace

std::vector<double> observe(const CaseDefinition& def, const ParticleSet& p) {
  switch (def.observables) {
  case ObservableSet::None: return {p.time};
  case ObservableSet::Hydrostatic: return hydrostatic(def, p);
  case ObservableSet::DamBreak: return damBreak(def, p);
  case ObservableSet::RotatingSquare: return rotatingSquare(def, p);
  case ObservableSet::TaylorGreen: return taylorGreen(def, p);
  case ObservableSet::SolitaryWave: return observeSolitaryWave(def, p);
  }
  return {p.time};
}

} // namespace isph2
