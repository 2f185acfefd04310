// The observables of a case (observables.csv): what a validation compares with theory or
// experiment. One row per call, first column the time.
#pragma once

#include "cases/case_definition.hpp"
#include "particles/particle_set.hpp"

#include <string>
#include <vector>

namespace isph2 {

/// Column names for a set of observables:
///   hydrostatic:     time, p_bottom, p_bottom_exact, max_speed, speed_limit (1% sqrt(gH)),
///                    through_wall (fluid particles behind a wall's centre line)
///   dam_break:       time, T = t sqrt(2g/a), front_x, Z = front_x / a, column_height,
///                    H = column_height / (initial height)
///   rotating_square: time, p_centre, p_centre_exact_t0, kinetic_energy, angular_momentum
///   taylor_green:    time, velocity_error (RMS |v - v_exact| / U), kinetic_energy,
///                    kinetic_energy_exact
///   solitary_wave:   time, paddle_X, paddle_U, then per gauge at x: eta_x<x>,
///                    eta_theory_x<x>; crest_x, crest_eta, crest_x_theory; per velocity
///                    probe at (x, y): u_x<x>_y<y>, u_theory_x<x>_y<y> (solitary_wave.hpp)
/// The solitary-wave columns depend on the case's gauges: use the CaseDefinition overload.
std::vector<std::string> observableColumns(ObservableSet set);
std::vector<std::string> observableColumns(const CaseDefinition& def);

/// One row of observables for the state.
std::vector<double> observe(const CaseDefinition& def, const ParticleSet& p);

/// Pressure at a point by Shepard interpolation of the fluid particles within 1.5 dx
/// (NaN if there are none).
double probePressure(const ParticleSet& p, const Vec2& at, double dx);

} // namespace isph2
