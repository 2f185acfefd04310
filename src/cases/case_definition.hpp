// A scene as the solver sees it, independent of the file format it came from. The TOML
// loader (case_loader.hpp) fills it; buildParticles (scene_builder.hpp) makes particles.
#pragma once

#include "neighbours/periodicity.hpp"
#include "physics/piston.hpp"
#include "settings/scheme_settings.hpp"

#include <algorithm>
#include <charconv>
#include <optional>
#include <string>
#include <vector>

namespace isph2 {

/// The shortest text that reads back as `v` (for messages and column names).
inline std::string shortestNumber(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

/// A rectangle of fluid particles [origin, origin + size], filled on a dx lattice.
struct FluidBlock {
  Vec2 origin = Vec2::Zero();
  Vec2 size = Vec2::Zero();
};

/// An open-topped tank: walls at x = 0 and x = width, floor at y = 0, walls up to height.
/// Each wall is one layer of wall particles (PPE unknowns) and dummy layers behind it,
/// enough to cover the kernel support.
struct Tank {
  double width = 0.0;
  double height = 0.0;
};

/// StandingWave: a tank's linear standing wave (initial_fields.hpp standingWaveVelocity).
enum class InitialVelocity { Rest, RigidRotation, TaylorGreen, StandingWave };
enum class InitialPressure { Zero, Hydrostatic, RotatingSquareSeries, TaylorGreen };
/// Which observables the case records (observables.csv).
enum class ObservableSet { None, Hydrostatic, DamBreak, RotatingSquare, TaylorGreen, SolitaryWave };

struct InitialConditions {
  InitialVelocity velocity = InitialVelocity::Rest;
  InitialPressure pressure = InitialPressure::Zero;
  double omega = 0.0;  ///< rigid rotation [rad/s], about the centroid of the fluid
  double speed = 0.0;  ///< Taylor-Green or standing-wave velocity amplitude U [m/s]
  /// Standing wave: half wavelengths across the tank (k = mode pi / width); 0 when unused.
  int mode = 0;
  /// Fluid particles start off the lattice by up to +-disorder dx in x and y (uniform,
  /// independent), drawn from a generator seeded with `seed`: the same case gives the same
  /// particles. Walls stay on their lattice. 0: a perfect lattice.
  double disorder = 0.0;
  int seed = 1;
};

struct OutputSettings {
  double interval = 0.01; ///< simulated seconds between particle outputs
  double diagnostics_interval = 0.0; ///< 0: every step
  /// Simulated seconds between checkpoints (isph2 run also writes one at the start and at
  /// exit); 0: only those. 0.1 s is 100-1,000 steps of the paper's cases: little work is lost
  /// and a checkpoint (one particle frame) costs far less than the steps between.
  double checkpoint_interval = 0.1;
};

/// Where a wave case measures (observables solitary_wave; see wave_gauges.hpp).
struct WaveProbes {
  std::vector<double> gauges; ///< x of the free-surface gauges [m]
  std::vector<Vec2> velocity; ///< points (x, y) of the horizontal-velocity probes [m]
};

struct CaseDefinition {
  std::string name;        ///< case name (file stem by default)
  std::string source_file; ///< the file it was read from, for messages
  double dx = 0.0;         ///< particle spacing [m]
  std::optional<Tank> tank;
  std::vector<FluidBlock> fluid;
  Periodicity periodic;
  /// Particles outside [domain_lo, domain_hi] have left the domain (a numerical failure).
  Vec2 domain_lo = Vec2::Zero();
  Vec2 domain_hi = Vec2::Zero();
  InitialConditions initial;
  PhysicsSettings physics;
  SchemeSettings scheme;
  TimeSettings time;
  OutputSettings output;
  ObservableSet observables = ObservableSet::None;
  /// A piston wave maker in place of the tank's left wall (only when the case declares one).
  std::optional<WaveMaker> wave_maker;
  WaveProbes probes;
  /// Throws std::invalid_argument naming the key and value (e.g. "resolution.dx = -1").
  void validate() const;
};

/// The time-step limits of a case for a given maximum fluid speed: cfl h / v, viscous h^2 / nu,
/// gravity sqrt(h / |g|) (infinite where the speed or the physics is absent). The one place
/// these formulas live: the per-step checks, the adaptive dt and isph2 info use them.
struct DtLimits {
  double cfl = 0, viscous = 0, gravity = 0;
  double smallest() const { return std::min({cfl, viscous, gravity}); }
};
DtLimits dtLimits(const CaseDefinition& def, double max_speed);

/// The first adaptive step's upper bound when the case gives no time.dt_initial: the
/// smaller of the viscous and gravity limits and time.dt_max (the CFL limit needs a speed,
/// which the solver takes from the initial particles). Infinite when none applies.
double adaptiveStartDt(const CaseDefinition& def);

} // namespace isph2
