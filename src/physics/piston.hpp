// A piston wave maker: a vertical paddle whose particles (Kind::Piston) are moved rigidly in x
// by a prescribed motion X(t). The particles take part in the pressure equation like wall
// particles (ppe.hpp); their velocity X'(t) enters the PPE divergence as the wall velocity.
//
// Motions:
//   - Goring (1978): the paddle law U = c eta / (h + eta) for the solitary wave
//     eta = H sech^2(k (c t - X - lambda)); it integrates exactly to
//     X(t) = (H / (k h)) [tanh(chi) + tanh(k lambda)], chi = k (c t - X(t) - lambda),
//     k = sqrt(3 H / (4 h^3)), c = sqrt(g (h + H)) (METHOD.md section 4). X(0) = 0; the
//     motion lasts until chi = +k lambda, t_end = (2 lambda + S tanh(k lambda)) / c, and the
//     paddle then stands at its stroke S tanh(k lambda), S = 2 H / (k h).
//   - A table of (t, X): linear interpolation, velocity the slope of the segment.
// Before its start and after its end a motion stands still.
#pragma once

#include "particles/particle_set.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

namespace isph2 {

/// The Goring solitary-wave paddle motion.
struct GoringMotion {
  double wave_height = 0.0; ///< H [m]
  double depth = 0.0;       ///< still-water depth h [m]
  double gravity = 9.81;    ///< |g| [m/s^2]
  double k_lambda = 3.8;    ///< k lambda: where on the sech^2 tail the paddle starts

  double k() const;        ///< wave number sqrt(3 H / (4 h^3)) [1/m]
  double celerity() const; ///< c = sqrt(g (h + H)) [m/s]
  double lambda() const;   ///< k_lambda / k [m]
  double stroke() const;   ///< S = 2 H / (k h) [m] (the limit of k_lambda -> infinity)
  double duration() const; ///< t_end = (2 lambda + S tanh(k lambda)) / c [s]
  /// X(t) for 0 <= t <= duration(), the root of the implicit equation (bracketed Newton).
  double position(double t) const;
  /// U = c eta / (h + eta), eta = H sech^2(chi) (0 outside the motion).
  double velocity(double t) const;
  /// The wave the paddle makes, travelling in +x from the paddle's rest position x = 0:
  /// eta(x, t) = H sech^2(k (x - c t + lambda)).
  double elevation(double x, double t) const;
};

/// A prescribed motion from a table of (t, X), t strictly increasing.
struct TableMotion {
  std::vector<double> time, position;
  std::string source; ///< the file it came from, for messages
  double positionAt(double t) const;
  double velocityAt(double t) const;
};

/// The wave maker of a case: its motion and the time it starts.
struct WaveMaker {
  std::variant<GoringMotion, TableMotion> motion;
  double start = 0.0; ///< simulated time at which the motion starts [s]
  /// Paddle displacement X(t) from the rest position and velocity X'(t).
  double position(double t) const;
  double velocity(double t) const;
  /// The Goring motion, or nullptr for a table.
  const GoringMotion* goring() const { return std::get_if<GoringMotion>(&motion); }
};

/// The one hook of the time step: moves the piston particles of `next` (a copy of the state
/// at next.time), and the dummy particles that mirror them (`mirror`: per particle the wall
/// or piston particle a dummy takes its pressure from, else -1), rigidly to the paddle
/// position at next.time + dt and gives them the paddle velocity there. Does nothing without
/// a wave maker.
void movePiston(const std::optional<WaveMaker>& wave_maker, double dt,
                std::span<const std::int64_t> mirror, ParticleSet& next);

} // namespace isph2
