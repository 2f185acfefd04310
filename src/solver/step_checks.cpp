#include "solver/step_checks.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace isph2 {

Energies energies(const ParticleSet& p, const std::optional<Vec2>& gravity) {
  Energies e;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Fluid)
      continue;
    const double v2 = p.velocity[i].squaredNorm();
    e.kinetic += 0.5 * p.mass[i] * v2;
    if (gravity)
      e.potential -= p.mass[i] * gravity->dot(p.position[i]);
    if (std::sqrt(v2) > e.max_speed || e.fastest < 0) {
      e.max_speed = std::sqrt(v2);
      e.fastest = static_cast<std::int64_t>(i);
    }
  }
  return e;
}

DtLimits dtLimits(const CaseDefinition& def, double max_speed) {
  const double inf = std::numeric_limits<double>::infinity();
  const double h = def.scheme.h_over_dx * def.dx, nu = def.physics.kinematic_viscosity;
  DtLimits l;
  l.cfl = max_speed > 0.0 ? def.time.cfl * h / max_speed : inf;
  l.viscous = nu > 0.0 ? def.time.viscous * h * h / nu : inf;
  l.gravity = def.physics.gravity && def.physics.gravity->norm() > 0.0
                  ? def.time.gravity * std::sqrt(h / def.physics.gravity->norm())
                  : inf;
  return l;
}

namespace {

[[noreturn]] void fail(const char* check, const StepDiagnostics& d, const ParticleSet& p,
                       std::int64_t i, const std::string& detail) {
  const Vec2 r = i >= 0 ? p.position[static_cast<std::size_t>(i)] : Vec2::Zero();
  throw NumericalFailure(check, d.step, d.time, i, r, detail);
}

void checkFinite(const ParticleSet& p, const StepDiagnostics& d) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.position[i].allFinite() || !p.velocity[i].allFinite() || !std::isfinite(p.pressure[i]))
      fail("NaN", d, p, static_cast<std::int64_t>(i), "non-finite position, velocity or pressure");
}

void checkPlace(const CaseDefinition& def, const ParticleSet& p, const StepDiagnostics& d) {
  const bool has_domain = (def.domain_hi.array() > def.domain_lo.array()).all();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Fluid)
      continue;
    const Vec2& r = p.position[i];
    if (has_domain && ((r.array() < def.domain_lo.array()).any() ||
                       (r.array() > def.domain_hi.array()).any()))
      fail("left domain", d, p, static_cast<std::int64_t>(i), "fluid particle left the domain");
    // Behind the centre line of the wall layer: through the wall, not merely close to it.
    const double half = 0.5 * def.dx;
    if (def.tank && (r.x() < -half || r.x() > def.tank->width + half || r.y() < -half))
      fail("through wall", d, p, static_cast<std::int64_t>(i),
           "fluid particle passed through a tank wall");
  }
}

void checkDt(const CaseDefinition& def, const ParticleSet& p, const StepDiagnostics& d,
             const Energies& e) {
  const DtLimits l = dtLimits(def, e.max_speed);
  const double dt = def.time.dt;
  auto describe = [dt](const char* what, double limit) {
    std::ostringstream m;
    m << "dt = " << dt << " s exceeds the " << what << " limit " << limit << " s";
    return m.str();
  };
  if (dt > l.viscous)
    fail("viscous", d, p, -1, describe("viscous", l.viscous));
  if (dt > l.gravity)
    fail("gravity", d, p, -1, describe("gravity", l.gravity));
  if (dt > l.cfl)
    fail("CFL", d, p, e.fastest, describe("CFL", l.cfl) + " (speed " + std::to_string(e.max_speed) +
                                     " m/s)");
}

} // namespace

void checkStep(const CaseDefinition& def, const ParticleSet& p, const StepDiagnostics& d,
               const Energies& e) {
  // A broken time-step limit is the cause of what follows from it (a particle flung through
  // a wall), so it is reported first.
  checkFinite(p, d);
  checkDt(def, p, d, e);
  checkPlace(def, p, d);
}

std::vector<std::string> diagnosticsColumns() {
  return {"step",        "time",          "dt",           "kinetic_energy", "potential_energy",
          "total_energy", "max_speed",    "surface_particles", "ppe_iterations", "ppe_residual",
          "ppe_converged", "L_fallbacks", "M_fallbacks", "weak_ppe_rows",  "s_neighbours",   "s_geometry",
          "s_predict",   "s_surface",     "s_assemble",   "s_solve",        "s_correct",
          "s_shift",     "s_diagnostics", "s_total"};
}

std::vector<double> diagnosticsRow(const StepDiagnostics& d) {
  const PhaseTimes& s = d.seconds;
  return {static_cast<double>(d.step),
          d.time,
          d.dt,
          d.kinetic_energy,
          d.potential_energy,
          d.total_energy,
          d.max_speed,
          static_cast<double>(d.surface_particles),
          static_cast<double>(d.ppe_iterations),
          d.ppe_residual,
          d.ppe_converged ? 1.0 : 0.0,
          static_cast<double>(d.L_fallbacks),
          static_cast<double>(d.M_fallbacks),
          static_cast<double>(d.weak_ppe_rows),
          s.neighbours,
          s.geometry,
          s.predict,
          s.surface,
          s.assemble,
          s.solve,
          s.correct,
          s.shift,
          s.diagnostics,
          s.total()};
}

} // namespace isph2
