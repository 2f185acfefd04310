#include "solver/step_checks.hpp"

#include "particles/fields.hpp"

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

namespace {

[[noreturn]] void fail(const char* check, const StepDiagnostics& d, const ParticleSet& p,
                       std::int64_t i, const std::string& detail) {
  const Vec2 r = i >= 0 ? p.position[static_cast<std::size_t>(i)] : Vec2::Zero();
  throw NumericalFailure(check, d.step, d.time, i, r, detail);
}

/// The first non-finite value of any per-particle field (every field, not only the ones a
/// step integrates: a NaN in density or det_L poisons the next step as surely).
void checkFinite(const ParticleSet& p, const StepDiagnostics& d) {
  auto scalar = [&](const std::vector<double>& f, const char* name) {
    for (std::size_t i = 0; i < f.size(); ++i)
      if (!std::isfinite(f[i]))
        fail("NaN", d, p, static_cast<std::int64_t>(i),
             std::string("non-finite ") + name + " (" + std::to_string(f[i]) + ")");
  };
  auto vector = [&](const std::vector<Vec2>& f, const char* name) {
    for (std::size_t i = 0; i < f.size(); ++i)
      if (!f[i].allFinite())
        fail("NaN", d, p, static_cast<std::int64_t>(i),
             std::string("non-finite ") + name + " (" + std::to_string(f[i].x()) + ", " +
                 std::to_string(f[i].y()) + ")");
  };
  vector(p.position, field::position);
  vector(p.velocity, field::velocity);
  scalar(p.pressure, field::pressure);
  scalar(p.density, field::density);
  scalar(p.volume, field::volume);
  scalar(p.mass, field::mass);
  scalar(p.det_L, field::det_L);
  scalar(p.lambda_min, field::lambda_min);
  vector(p.surface_normal, field::surface_normal);
}

void checkPlace(const CaseDefinition& def, const ParticleSet& p, const StepDiagnostics& d) {
  const bool has_domain = (def.domain_hi.array() > def.domain_lo.array()).all();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Fluid)
      continue;
    const Vec2& r = p.position[i];
    if (has_domain &&
        ((r.array() < def.domain_lo.array()).any() || (r.array() > def.domain_hi.array()).any()))
      fail("left domain", d, p, static_cast<std::int64_t>(i), "fluid particle left the domain");
    // Behind the centre line of the wall layer: through the wall, not merely close to it.
    // Above the wall tops fluid may leave sideways (a splash over the wall): it is not in a
    // wall, and the domain check catches it further out.
    const double half = 0.5 * def.dx;
    if (def.tank && (r.y() < -half || ((r.x() < -half || r.x() > def.tank->width + half) &&
                                       r.y() < def.tank->height)))
      fail("through wall", d, p, static_cast<std::int64_t>(i),
           "fluid particle passed through a tank wall");
  }
}

/// A jump by more than the factor and by more than the minimum: either alone is ordinary
/// (a small set doubles with a few particles; a large one gains many as a jet forms).
void checkSurfaceCount(const CaseDefinition& def, const StepDiagnostics& d, const ParticleSet& p,
                       std::optional<std::size_t> previous) {
  const StepCheckSettings& c = def.scheme.checks;
  if (!previous || c.surface_jump_factor <= 0.0)
    return;
  const double before = static_cast<double>(*previous);
  const double now = static_cast<double>(d.surface_particles);
  const bool big = std::abs(now - before) > static_cast<double>(c.surface_jump_min);
  const bool sudden = now > c.surface_jump_factor * before || before > c.surface_jump_factor * now;
  if (big && sudden) {
    std::ostringstream m;
    m << "free-surface particles went from " << *previous << " to " << d.surface_particles
      << " in one step (limits: a factor of " << c.surface_jump_factor << " and more than "
      << c.surface_jump_min << " particles, scheme.surface_jump_factor / surface_jump_min)";
    fail("surface collapse", d, p, -1, m.str());
  }
}

/// An adaptive dt was chosen from the speed at the step's start, and an accelerating flow
/// ends every step a little faster: it fails the CFL check only when that speed more than
/// doubled within the step (the start of a blow-up), not for the ordinary growth.
constexpr double kAdaptiveCflSlack = 2.0;

void checkDt(const CaseDefinition& def, const ParticleSet& p, const StepDiagnostics& d,
             const Energies& e) {
  const DtLimits l = dtLimits(def, e.max_speed);
  const double dt = d.dt;
  const double cfl_limit = def.time.adaptive ? kAdaptiveCflSlack * l.cfl : l.cfl;
  auto describe = [dt](const char* what, double limit) {
    std::ostringstream m;
    m << "dt = " << dt << " s exceeds the " << what << " limit " << limit << " s";
    return m.str();
  };
  if (dt > l.viscous)
    fail("viscous", d, p, -1, describe("viscous", l.viscous));
  if (dt > l.gravity)
    fail("gravity", d, p, -1, describe("gravity", l.gravity));
  if (dt > cfl_limit)
    fail("CFL", d, p, e.fastest,
         describe(def.time.adaptive ? "CFL (x2 for an adaptive dt)" : "CFL", cfl_limit) +
             " (speed " + std::to_string(e.max_speed) + " m/s)");
}

} // namespace

void checkStep(const CaseDefinition& def, const ParticleSet& p, const StepDiagnostics& d,
               const Energies& e, std::optional<std::size_t> previous_surface_particles) {
  // A broken time-step limit is the cause of what follows from it (a particle flung through
  // a wall), so it is reported first.
  checkFinite(p, d);
  checkDt(def, p, d, e);
  checkPlace(def, p, d);
  checkSurfaceCount(def, d, p, previous_surface_particles);
}

std::optional<std::size_t> previousSurfaceCount(const ParticleSet& state) {
  if (state.step == 0)
    return std::nullopt;
  std::size_t n = 0;
  for (std::size_t i = 0; i < state.size(); ++i)
    n += state.free_surface[i] != 0 && state.kind[i] == Kind::Fluid;
  return n;
}

std::vector<std::string> diagnosticsColumns() {
  return {"step",
          "time",
          "dt",
          "kinetic_energy",
          "potential_energy",
          "total_energy",
          "max_speed",
          "dE_forces",
          "dE_advection",
          "dE_pressure",
          "dE_shift",
          "surface_particles",
          "detached_surface",
          "close_particles",
          "ppe_iterations",
          "ppe_residual",
          "ppe_converged",
          "ppe_retries",
          "L_fallbacks",
          "M_fallbacks",
          "weak_ppe_rows",
          "damping_substeps",
          "s_neighbours",
          "s_geometry",
          "s_predict",
          "s_surface",
          "s_assemble",
          "s_solve",
          "s_correct",
          "s_shift",
          "s_diagnostics",
          "s_total"};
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
          d.energy_change.forces,
          d.energy_change.advection,
          d.energy_change.pressure,
          d.energy_change.shift,
          static_cast<double>(d.surface_particles),
          static_cast<double>(d.detached_surface),
          static_cast<double>(d.close_particles),
          static_cast<double>(d.ppe_iterations),
          d.ppe_residual,
          d.ppe_converged ? 1.0 : 0.0,
          static_cast<double>(d.ppe_retries),
          static_cast<double>(d.L_fallbacks),
          static_cast<double>(d.M_fallbacks),
          static_cast<double>(d.weak_ppe_rows),
          static_cast<double>(d.damping_substeps),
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
