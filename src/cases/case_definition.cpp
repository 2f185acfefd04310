// CaseDefinition::validate, the default domain, and the case-file names of the enums in
// case_definition.hpp. Messages name the case-file key ("resolution.dx = -1: ...") so the
// loader only has to prefix the file name.
#include "cases/case_definition.hpp"
#include "cases/case_loader.hpp"
#include "cases/wavemaker_loader.hpp"
#include "settings/enum_names.hpp"

#include "kernels/kernels.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace isph2 {
namespace {

std::string num(double v) { return shortestNumber(v); }

/// Four significant digits, for derived numbers such as limits.
std::string approx(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 4);
  return std::string(buf, res.ptr);
}

std::string vec(const Vec2& v) {
  std::string out = "["; // appended piecewise: "[" + std::string&& trips GCC 12's -Wrestrict
  out += num(v.x());
  out += ", ";
  out += num(v.y());
  return out + "]";
}

[[noreturn]] void fail(const std::string& key, const std::string& value, const std::string& why) {
  throw std::invalid_argument(key + " = " + value + ": " + why);
}

void positive(const std::string& key, double v) {
  if (!(v > 0.0) || !std::isfinite(v))
    fail(key, num(v), "must be positive");
}

void nonNegative(const std::string& key, double v) {
  if (!(v >= 0.0) || !std::isfinite(v))
    fail(key, num(v), "must be zero or positive");
}

/// Sub-dx tolerance for "inside" tests, so blocks that end exactly on a wall pass.
constexpr double kInsideTolerance = 1e-9;

bool inside(const FluidBlock& b, const Vec2& lo, const Vec2& hi, double dx) {
  const double tol = kInsideTolerance * std::max(1.0, dx);
  return (b.origin.array() >= lo.array() - tol).all() &&
         ((b.origin + b.size).array() <= hi.array() + tol).all();
}

std::string blockKey(std::size_t i) { return "geometry.fluid[" + std::to_string(i) + "]"; }

std::string blockText(const FluidBlock& b) {
  return "{ origin = " + vec(b.origin) + ", size = " + vec(b.size) + " }";
}

/// More particles than any run on one machine can hold: a mistyped dx (1e-6 for 1e-2)
/// would otherwise exhaust memory, or overflow the builder's int lattice counts.
constexpr double kMaxParticles = 1e8;

/// Particles per side as the scene builder fills a block (cells of dx, rounded).
double cellsAlong(double length, double dx) {
  return std::round(length / dx);
}

/// Blocks overlapping by more than the tolerance would place particles twice; blocks that
/// only touch (one's edge on the other's) are fine.
bool overlap(const FluidBlock& a, const FluidBlock& b, double dx) {
  const double tol = kInsideTolerance * std::max(1.0, dx);
  const Vec2 lo = a.origin.cwiseMax(b.origin);
  const Vec2 hi = (a.origin + a.size).cwiseMin(b.origin + b.size);
  return ((hi - lo).array() > tol).all();
}

/// Each block holds at least one particle, all of them together at most kMaxParticles,
/// and no two blocks overlap.
void validateFluidCounts(const CaseDefinition& d) {
  double total = 0.0;
  for (std::size_t i = 0; i < d.fluid.size(); ++i) {
    const FluidBlock& b = d.fluid[i];
    const double n = cellsAlong(b.size.x(), d.dx) * cellsAlong(b.size.y(), d.dx);
    if (!(n >= 1.0))
      fail(blockKey(i) + ".size", vec(b.size),
           "holds no particle at resolution.dx = " + num(d.dx) +
               " (each side needs at least dx / 2)");
    total += n;
    for (std::size_t j = 0; j < i; ++j)
      if (overlap(d.fluid[j], b, d.dx))
        fail(blockKey(i), blockText(b),
             "overlaps " + blockKey(j) + " = " + blockText(d.fluid[j]) +
                 " (its particles would be placed twice)");
  }
  if (d.tank) // wall and dummy layers, a few per dx of wall
    total += 8.0 * (d.tank->width + 2.0 * d.tank->height) / d.dx;
  if (!(total <= kMaxParticles))
    fail("resolution.dx", num(d.dx),
         "gives about " + approx(total) + " particles, more than the limit of " +
             approx(kMaxParticles));
}

void validateFluid(const CaseDefinition& d) {
  if (d.fluid.empty())
    fail("geometry.fluid", "[]", "needs at least one fluid block {origin, size}");
  for (std::size_t i = 0; i < d.fluid.size(); ++i) {
    const FluidBlock& b = d.fluid[i];
    if (!b.origin.allFinite())
      fail(blockKey(i) + ".origin", vec(b.origin), "must be finite");
    if (!(b.size.array() > 0.0).all() || !b.size.allFinite())
      fail(blockKey(i) + ".size", vec(b.size), "both sides must be positive");
    if (d.tank && !inside(b, Vec2::Zero(), Vec2(d.tank->width, d.tank->height), d.dx))
      fail(blockKey(i), blockText(b),
           "lies outside the tank [0, " + num(d.tank->width) + "] x [0, " + num(d.tank->height) +
               "]");
  }
}

void validatePeriodic(const CaseDefinition& d) {
  const Periodicity& p = d.periodic;
  if (!p.any())
    return;
  for (int axis = 0; axis < 2; ++axis) {
    if (!(axis == 0 ? p.x : p.y))
      continue;
    const char* name = axis == 0 ? "x" : "y";
    const double length = p.hi[axis] - p.lo[axis];
    if (!(length > 0.0))
      fail("geometry.periodic.hi", vec(p.hi),
           std::string("must exceed geometry.periodic.lo = ") + vec(p.lo) + " in " + name);
    // The lattice must close on itself, else the seam has a gap or an overlap.
    const double cells = length / d.dx;
    if (std::abs(cells - std::round(cells)) > 1e-6 * cells)
      fail("geometry.periodic", "{ lo = " + vec(p.lo) + ", hi = " + vec(p.hi) + " }",
           std::string("length in ") + name + " (" + num(length) +
               ") is not a multiple of resolution.dx = " + num(d.dx));
    if (d.tank && axis == 1)
      fail("geometry.periodic.y", "true",
           "a tank has a floor in y; with a tank only x may be periodic (a periodic flume)");
    // A periodic flume: the tank's floor without its side walls, whose seam is the box's.
    if (d.tank && (std::abs(p.lo.x()) > 1e-9 * d.tank->width ||
                   std::abs(p.hi.x() - d.tank->width) > 1e-9 * d.tank->width))
      fail("geometry.periodic", "{ lo = " + vec(p.lo) + ", hi = " + vec(p.hi) + " }",
           "with a tank, the periodic x range must be the tank's, lo.x = 0 and hi.x = "
           "geometry.tank.width = " +
               num(d.tank->width));
  }
  const Vec2 lo(p.x ? p.lo.x() : -INFINITY, p.y ? p.lo.y() : -INFINITY);
  const Vec2 hi(p.x ? p.hi.x() : INFINITY, p.y ? p.hi.y() : INFINITY);
  for (std::size_t i = 0; i < d.fluid.size(); ++i)
    if (!inside(d.fluid[i], lo, hi, d.dx))
      fail(blockKey(i), "{ origin = " + vec(d.fluid[i].origin) + ", size = " +
                            vec(d.fluid[i].size) + " }",
           "lies outside the periodic box " + vec(p.lo) + " - " + vec(p.hi));
}

void validateResolution(const CaseDefinition& d) {
  positive("resolution.dx", d.dx);
  if (!(d.scheme.h_over_dx >= 1.0 && d.scheme.h_over_dx <= 3.0))
    fail("resolution.h_over_dx", num(d.scheme.h_over_dx), "must be in [1, 3]");
  try {
    (void)makeKernel(d.scheme.kernel, d.scheme.h_over_dx * d.dx);
  } catch (const std::invalid_argument& e) {
    fail("resolution.kernel", "\"" + d.scheme.kernel + "\"", e.what());
  }
}

/// Limits known before the run (the CFL limit needs the flow speed, checked per step). An
/// adaptive dt is chosen within them, so only its bounds are checked.
void validateTimeStep(const CaseDefinition& d) {
  positive(d.time.adaptive ? "time.dt_initial" : "time.dt", d.time.dt);
  positive("time.end", d.time.end_time);
  positive("time.cfl", d.time.cfl);
  positive("time.viscous", d.time.viscous);
  positive("time.gravity", d.time.gravity);
  if (d.time.adaptive)
    return;
  const DtLimits l = dtLimits(d, 0.0);
  if (d.time.dt > l.viscous)
    fail("time.dt", num(d.time.dt),
         "exceeds the viscous limit time.viscous h^2 / nu = " + approx(l.viscous) + " s");
  if (d.time.dt > l.gravity)
    fail("time.dt", num(d.time.dt),
         "exceeds the gravity limit time.gravity sqrt(h / |g|) = " + approx(l.gravity) + " s");
}

/// The standing wave's field is the tank's: walls (or the periodic seam) at x = 0 and the
/// width, floor at y = 0.
void validateStandingWave(const CaseDefinition& d) {
  if (d.initial.velocity != InitialVelocity::StandingWave) {
    if (d.initial.mode != 0)
      fail("initial.mode", std::to_string(d.initial.mode),
           "is used only with initial.velocity = \"standing_wave\"");
    return;
  }
  if (!d.tank)
    fail("initial.velocity", "\"standing_wave\"", "needs a tank (geometry.tank)");
  if (d.initial.mode < 1)
    fail("initial.mode", std::to_string(d.initial.mode),
         "must be 1 or more (half wavelengths across the tank)");
  // cos(n pi x / W) repeats over W only for even n.
  if (d.periodic.x && d.initial.mode % 2 != 0)
    fail("initial.mode", std::to_string(d.initial.mode),
         "must be even in a periodic flume (geometry.periodic.x): an odd mode does not repeat "
         "over the tank's width");
}

void validatePhysicsAndInitial(const CaseDefinition& d) {
  positive("physics.density", d.physics.density);
  nonNegative("physics.viscosity", d.physics.kinematic_viscosity);
  if (d.physics.gravity && !d.physics.gravity->allFinite())
    fail("physics.gravity", vec(*d.physics.gravity), "must be finite");
  if (!std::isfinite(d.initial.omega))
    fail("initial.omega", num(d.initial.omega), "must be finite");
  nonNegative("initial.speed", d.initial.speed);
  // Half a spacing would let neighbours swap places or coincide.
  if (!(d.initial.disorder >= 0.0 && d.initial.disorder < 0.5))
    fail("initial.disorder", num(d.initial.disorder), "must be in [0, 0.5) (a fraction of dx)");
  if (d.initial.seed < 0)
    fail("initial.seed", std::to_string(d.initial.seed), "must be zero or positive");
  const bool tg = d.initial.velocity == InitialVelocity::TaylorGreen ||
                  d.initial.pressure == InitialPressure::TaylorGreen;
  if (tg && !(d.periodic.x && d.periodic.y))
    fail(d.initial.velocity == InitialVelocity::TaylorGreen ? "initial.velocity" : "initial.pressure",
         "\"taylor_green\"", "needs a periodic box in x and y (geometry.periodic)");
  if (d.initial.pressure == InitialPressure::Hydrostatic && !d.physics.gravity)
    fail("initial.pressure", "\"hydrostatic\"", "needs physics.gravity");
  validateStandingWave(d);
}

void validateDomainAndOutput(const CaseDefinition& d) {
  if (!(d.domain_hi.array() > d.domain_lo.array()).all())
    fail("geometry.domain", "{ lo = " + vec(d.domain_lo) + ", hi = " + vec(d.domain_hi) + " }",
         "hi must exceed lo in x and y");
  for (std::size_t i = 0; i < d.fluid.size(); ++i)
    if (!inside(d.fluid[i], d.domain_lo, d.domain_hi, d.dx))
      fail(blockKey(i), "{ origin = " + vec(d.fluid[i].origin) + ", size = " +
                            vec(d.fluid[i].size) + " }",
           "lies outside geometry.domain " + vec(d.domain_lo) + " - " + vec(d.domain_hi));
  positive("output.interval", d.output.interval);
  nonNegative("output.diagnostics_interval", d.output.diagnostics_interval);
  nonNegative("output.checkpoint_interval", d.output.checkpoint_interval);
}

/// Wraps the scheme's own validate() so its message says which part of the case it is.
template <class S> void validatePart(const char* section, const S& settings) {
  try {
    settings.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(section) + ": " + e.what());
  }
}

} // namespace

DtLimits dtLimits(const CaseDefinition& def, double max_speed) {
  const double inf = std::numeric_limits<double>::infinity();
  const double h = def.scheme.h_over_dx * def.dx;
  // The physical viscosity only: the noise damping substeps itself within its own limit
  // (Simulation's noiseDampingRate).
  const double nu = def.physics.kinematic_viscosity;
  DtLimits l;
  l.cfl = max_speed > 0.0 ? def.time.cfl * h / max_speed : inf;
  l.viscous = nu > 0.0 ? def.time.viscous * h * h / nu : inf;
  l.gravity = def.physics.gravity && def.physics.gravity->norm() > 0.0
                  ? def.time.gravity * std::sqrt(h / def.physics.gravity->norm())
                  : inf;
  return l;
}

double adaptiveStartDt(const CaseDefinition& def) {
  // A dt_max that is not positive is validate()'s to report, by its own key.
  const double cap = def.time.dt_max > 0.0 ? def.time.dt_max : INFINITY;
  return std::min(dtLimits(def, 0.0).smallest(), cap);
}

void CaseDefinition::validate() const {
  validateResolution(*this);
  if (tank) {
    positive("geometry.tank.width", tank->width);
    positive("geometry.tank.height", tank->height);
  }
  validateFluid(*this);
  validateFluidCounts(*this);
  validatePeriodic(*this);
  validatePhysicsAndInitial(*this);
  validatePart("scheme", scheme); // before the time step
  validateTimeStep(*this);
  validateDomainAndOutput(*this);
  validatePart("physics", physics);
  validatePart("time", time);
  validateWaveSections(*this);
}

void setDefaultDomain(CaseDefinition& d) {
  const double h = d.scheme.h_over_dx * d.dx;
  double support = 3.0 * h; // the widest kernel's, should the name be invalid (validate says so)
  try {
    support = kernelSupport(makeKernel(d.scheme.kernel, h));
  } catch (const std::invalid_argument&) {
  }
  // Wall and dummy layers fill one support behind each wall; a few dx more before a fluid
  // particle counts as having left.
  const double margin = support + 3.0 * d.dx;
  Vec2 lo = Vec2::Constant(INFINITY), hi = Vec2::Constant(-INFINITY);
  if (d.tank) {
    lo = Vec2::Zero();
    hi = Vec2(d.tank->width, 1.5 * d.tank->height); // splashes rise above the walls
  } else {
    for (const auto& b : d.fluid) {
      lo = lo.cwiseMin(b.origin);
      hi = hi.cwiseMax(b.origin + b.size);
    }
    if (d.fluid.empty())
      lo = hi = Vec2::Zero();
    const Vec2 extent = hi - lo; // free jets and arms: room of one extent on each side
    lo -= extent;
    hi += extent;
  }
  if (d.periodic.x) {
    lo.x() = d.periodic.lo.x();
    hi.x() = d.periodic.hi.x();
  }
  if (d.periodic.y) {
    lo.y() = d.periodic.lo.y();
    hi.y() = d.periodic.hi.y();
  }
  d.domain_lo = lo - Vec2::Constant(margin);
  d.domain_hi = hi + Vec2::Constant(margin);
}

// ---- names ---------------------------------------------------------------------------------
namespace {

constexpr EnumNames<InitialVelocity, 4> kVelocityNames{{
    {InitialVelocity::Rest, "rest"},
    {InitialVelocity::RigidRotation, "rigid_rotation"},
    {InitialVelocity::TaylorGreen, "taylor_green"},
    {InitialVelocity::StandingWave, "standing_wave"},
}};
constexpr EnumNames<InitialPressure, 4> kPressureNames{{
    {InitialPressure::Zero, "zero"},
    {InitialPressure::Hydrostatic, "hydrostatic"},
    {InitialPressure::RotatingSquareSeries, "rotating_square_series"},
    {InitialPressure::TaylorGreen, "taylor_green"},
}};
constexpr EnumNames<ObservableSet, 6> kObservableNames{{
    {ObservableSet::None, "none"},
    {ObservableSet::Hydrostatic, "hydrostatic"},
    {ObservableSet::DamBreak, "dam_break"},
    {ObservableSet::RotatingSquare, "rotating_square"},
    {ObservableSet::TaylorGreen, "taylor_green"},
    {ObservableSet::SolitaryWave, "solitary_wave"},
}};

} // namespace

std::string name(InitialVelocity v) { return enumName(v, kVelocityNames); }
std::string name(InitialPressure v) { return enumName(v, kPressureNames); }
std::string name(ObservableSet v) { return enumName(v, kObservableNames); }
InitialVelocity parseInitialVelocity(std::string_view s) {
  return parseEnumName(s, kVelocityNames, "initial velocity");
}
InitialPressure parseInitialPressure(std::string_view s) {
  return parseEnumName(s, kPressureNames, "initial pressure");
}
ObservableSet parseObservableSet(std::string_view s) {
  return parseEnumName(s, kObservableNames, "observable set");
}

} // namespace isph2
