// Case files (TOML) -> CaseDefinition. Strict: unknown sections and keys, wrong types and
// invalid values are errors (CaseError) naming the file, the dotted key and the value.
//
// Schema (every key optional unless marked; absent keys keep the structs' defaults):
//   [case]        name (default: file stem), description,
//                 observables = none|hydrostatic|dam_break|rotating_square|taylor_green|
//                 solitary_wave
//   [geometry]    tank = {width, height}; fluid = [{origin = [x, y], size = [w, h]}, ...]
//                 (required); periodic = {x = bool, y = bool, lo = [..], hi = [..]};
//                 domain = {lo = [..], hi = [..]} (default: see defaultDomain below)
//   [resolution]  dx (required), h_over_dx, kernel
//   [physics]     density, gravity = [gx, gy], viscosity, wall = no_slip|free_slip
//   [initial]     velocity = rest|rigid_rotation|taylor_green|standing_wave, omega, speed,
//                 mode (standing wave: half wavelengths across the tank),
//                 pressure = zero|hydrostatic|rotating_square_series|taylor_green,
//                 disorder (fraction of dx, [0, 0.5)), seed (integer >= 0)
//   [time]        dt, end, cfl, viscous, gravity
//   [scheme]      preset = isph2|conventional, then overrides of the preset:
//                 ppe_laplacian, divergence, near_surface_det, alpha, pressure_gradient,
//                 gradient_kernel, viscous_laplacian, xsph (epsilon), min_L_condition,
//                 min_M_rcond, min_stencil_dominance, eta2_factor, wall_approach_pressure,
//                 wall_extrapolation = hydrostatic|fluid_gradient, wall_extrapolation_bound,
//                 wall_guard_gap,
//                 clamp_negative_pressure, surface_jump_factor, surface_jump_min
//   [scheme.surface]  method, lambda_surface, lambda_interior, det_surface,
//                     scan_radius_factor
//   [scheme.shifting] enabled, coefficient, max_fraction
//   [solver]      type = bicgstab_ilu0|bicgstab_ilut|bicgstab_diagonal|umfpack|cholmod|
//                 gmres_amg|bicgstab_amg, tolerance, max_iterations, ilut_drop_tolerance,
//                 ilut_fill_factor, amg_setup_interval, amg_strong_threshold,
//                 amg_aggressive_levels, warm_start, fail_on_no_convergence
//   [wave_maker]  motion = goring|table, wave_height, depth, k_lambda, table, start
//   [gauges]      elevation = [x, ...], velocity = [[x, y], ...]  (see wavemaker_loader.hpp)
//   [output]      interval, diagnostics_interval, checkpoint_interval
#pragma once

#include "cases/case_definition.hpp"

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace isph2 {

/// A case file that cannot be run: "<file>: <key> = <value>: <why>", or for TOML syntax
/// errors "<file>:<line>:<column>: <why>".
class CaseError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Changes to a case file made on the command line, applied to the TOML document before it
/// is read, so they are checked exactly like keys in the file.
struct CaseOverrides {
  /// --scheme: replaces scheme.preset; the file's explicit [scheme] keys still apply on top.
  std::optional<std::string> scheme_preset;
  /// --set "section.key=value": value is a TOML value (number, bool, string, array, inline
  /// table); anything that does not parse as one is taken as a bare string.
  std::vector<std::string> sets;
  /// --until T: replaces time.end.
  std::optional<double> until;
};

/// A loaded case: the definition and the effective TOML document (after overrides), the
/// "copy of the case file as it was run".
struct LoadedCase {
  CaseDefinition definition;
  std::string effective_toml;
};

/// Reads, overrides, converts and validates a case file. Throws CaseError.
LoadedCase loadCaseFile(const std::string& path, const CaseOverrides& overrides = {});
/// Same as loadCaseFile(path, overrides).definition.
CaseDefinition loadCase(const std::string& path, const CaseOverrides& overrides = {});
/// Same as loadCaseFile(path, overrides).effective_toml.
std::string effectiveCaseToml(const std::string& path, const CaseOverrides& overrides = {});
/// As loadCaseFile, from TOML text; source_name stands for the file in messages.
LoadedCase loadCaseText(std::string_view toml_text, const std::string& source_name,
                        const CaseOverrides& overrides = {});

/// The domain used when [geometry] domain is absent: the tank box with its height grown
/// by half (splashes), or the fluid's bounding box grown by its extent on each side (free
/// jets, the rotating square's arms); periodic directions use the periodic box. A margin
/// of the kernel support plus a few dx covers wall and dummy layers.
void setDefaultDomain(CaseDefinition& definition);

/// Names used in case files.
std::string name(InitialVelocity v);
std::string name(InitialPressure v);
std::string name(ObservableSet v);
InitialVelocity parseInitialVelocity(std::string_view s);
InitialPressure parseInitialPressure(std::string_view s);
ObservableSet parseObservableSet(std::string_view s);

} // namespace isph2
