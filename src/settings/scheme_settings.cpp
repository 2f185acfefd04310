#include "settings/scheme_settings.hpp"

#include "kernels/kernels.hpp"
#include "settings/enum_names.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace isph2 {
namespace {

constexpr EnumNames<PpeLaplacian, 4> ppe_laplacians{{{PpeLaplacian::Sph2, "sph2"},
                                                     {PpeLaplacian::Morris, "morris"},
                                                     {PpeLaplacian::Composite, "composite"},
                                                     {PpeLaplacian::Exact, "exact"}}};
constexpr EnumNames<DivergenceForm, 8> divergences{
    {{DivergenceForm::Standard, "standard"},
     {DivergenceForm::Corrected, "corrected"},
     {DivergenceForm::NearSurface, "near_surface"},
     {DivergenceForm::Adjoint, "adjoint"},
     {DivergenceForm::AdjointDifference, "adjoint_difference"},
     {DivergenceForm::AdjointConsistent, "adjoint_consistent"},
     {DivergenceForm::AdjointInterior, "adjoint_interior"},
     {DivergenceForm::Compatible, "compatible"}}};
constexpr EnumNames<ProjectionForm, 3> projection_forms{{{ProjectionForm::Single, "single"},
                                                         {ProjectionForm::Quadratic, "quadratic"},
                                                         {ProjectionForm::Quartic, "quartic"}}};
constexpr EnumNames<PressureGradientForm, 2> gradient_forms{
    {{PressureGradientForm::Difference, "difference"},
     {PressureGradientForm::Symmetric, "symmetric"}}};
constexpr EnumNames<GradientKernel, 5> gradient_kernels{{{GradientKernel::Standard, "standard"},
                                                         {GradientKernel::Corrected, "corrected"},
                                                         {GradientKernel::Sph2, "sph2"},
                                                         {GradientKernel::Compatible, "compatible"},
                                                         {GradientKernel::Sbp, "sbp"}}};
constexpr EnumNames<LinearSolverKind, 7> solvers{
    {{LinearSolverKind::BicgstabIlut, "bicgstab_ilut"},
     {LinearSolverKind::BicgstabDiagonal, "bicgstab_diagonal"},
     {LinearSolverKind::Umfpack, "umfpack"},
     {LinearSolverKind::BicgstabIlu0, "bicgstab_ilu0"},
     {LinearSolverKind::Cholmod, "cholmod"},
     {LinearSolverKind::GmresAmg, "gmres_amg"},
     {LinearSolverKind::BicgstabAmg, "bicgstab_amg"}}};
constexpr EnumNames<ViscousLaplacian, 2> viscous_laplacians{
    {{ViscousLaplacian::Sph2, "sph2"}, {ViscousLaplacian::Morris, "morris"}}};
constexpr EnumNames<NoiseDampingForm, 2> noise_damping_forms{
    {{NoiseDampingForm::Viscous, "viscous"}, {NoiseDampingForm::Biharmonic, "biharmonic"}}};
constexpr EnumNames<WallExtrapolation, 2> wall_extrapolations{
    {{WallExtrapolation::Hydrostatic, "hydrostatic"},
     {WallExtrapolation::FluidGradient, "fluid_gradient"}}};
constexpr EnumNames<SurfacePressure, 2> surface_pressures{
    {{SurfacePressure::Zero, "zero"}, {SurfacePressure::Extrapolated, "extrapolated"}}};

[[noreturn]] void fail(const char* key, double value, const char* requirement) {
  throw std::invalid_argument(std::string(key) + " = " + std::to_string(value) + ": " +
                              requirement);
}

} // namespace

PpeLaplacian parsePpeLaplacian(std::string_view s) {
  return parseEnumName(s, ppe_laplacians, "PPE Laplacian");
}
DivergenceForm parseDivergenceForm(std::string_view s) {
  return parseEnumName(s, divergences, "divergence form");
}
PressureGradientForm parsePressureGradientForm(std::string_view s) {
  return parseEnumName(s, gradient_forms, "pressure gradient form");
}
ProjectionForm parseProjectionForm(std::string_view s) {
  return parseEnumName(s, projection_forms, "projection form");
}
GradientKernel parseGradientKernel(std::string_view s) {
  return parseEnumName(s, gradient_kernels, "gradient kernel");
}
LinearSolverKind parseLinearSolverKind(std::string_view s) {
  return parseEnumName(s, solvers, "linear solver");
}
ViscousLaplacian parseViscousLaplacian(std::string_view s) {
  return parseEnumName(s, viscous_laplacians, "viscous Laplacian");
}
std::string name(PpeLaplacian v) {
  return enumName(v, ppe_laplacians);
}
std::string name(DivergenceForm v) {
  return enumName(v, divergences);
}
std::string name(PressureGradientForm v) {
  return enumName(v, gradient_forms);
}
std::string name(ProjectionForm v) {
  return enumName(v, projection_forms);
}
std::string name(GradientKernel v) {
  return enumName(v, gradient_kernels);
}
std::string name(LinearSolverKind v) {
  return enumName(v, solvers);
}
std::string name(ViscousLaplacian v) {
  return enumName(v, viscous_laplacians);
}
NoiseDampingForm parseNoiseDampingForm(std::string_view s) {
  return parseEnumName(s, noise_damping_forms, "noise damping form");
}
WallExtrapolation parseWallExtrapolation(std::string_view s) {
  return parseEnumName(s, wall_extrapolations, "wall extrapolation");
}
std::string name(WallExtrapolation v) {
  return enumName(v, wall_extrapolations);
}
std::string name(NoiseDampingForm v) {
  return enumName(v, noise_damping_forms);
}
SurfacePressure parseSurfacePressure(std::string_view s) {
  return parseEnumName(s, surface_pressures, "surface pressure");
}
std::string name(SurfacePressure v) {
  return enumName(v, surface_pressures);
}

void PpeSettings::validate() const {
  if (!(near_surface_det >= 0.0 && near_surface_det <= 1.5))
    fail("scheme.near_surface_det", near_surface_det, "must be in [0, 1.5]");
  if (!(alpha >= 0.0 && alpha < 1.0))
    fail("scheme.alpha", alpha, "must be in [0, 1)");
  if (!(composite_penalty > 0.0 && composite_penalty <= 1.0))
    fail("scheme.composite_penalty", composite_penalty, "must be in (0, 1]");
  if (!(wall_extrapolation_bound > 0.0))
    fail("scheme.wall_extrapolation_bound", wall_extrapolation_bound,
         "must be positive (a multiple of rho |g|; inf: no bound)");
  if (!(wall_guard_gap >= 0.0 && wall_guard_gap <= 1.0))
    fail("scheme.wall_guard_gap", wall_guard_gap,
         "must be in [0, 1] (spacings in front of a wall particle; 0: no guard)");
}

void LinearSolverSettings::validate() const {
  if (!(tolerance > 0.0 && tolerance < 1.0))
    fail("solver.tolerance", tolerance, "must be in (0, 1)");
  if (max_iterations < 1)
    fail("solver.max_iterations", max_iterations, "must be at least 1");
  if (!(ilut_drop_tolerance >= 0.0 && ilut_drop_tolerance < 1.0))
    fail("solver.ilut_drop_tolerance", ilut_drop_tolerance, "must be in [0, 1)");
  if (ilut_fill_factor < 1)
    fail("solver.ilut_fill_factor", ilut_fill_factor, "must be at least 1");
  if (amg_setup_interval < 1)
    fail("solver.amg_setup_interval", amg_setup_interval, "must be at least 1");
  if (!(amg_strong_threshold > 0.0 && amg_strong_threshold < 1.0))
    fail("solver.amg_strong_threshold", amg_strong_threshold, "must be in (0, 1)");
  if (amg_aggressive_levels < 0)
    fail("solver.amg_aggressive_levels", amg_aggressive_levels, "must be at least 0");
#ifndef ISPH2_HAVE_HYPRE
  if (kind == LinearSolverKind::GmresAmg || kind == LinearSolverKind::BicgstabAmg)
    throw std::invalid_argument("solver.type = \"" + name(kind) +
                                "\": this isph2 was built without hypre (install libhypre-dev "
                                "and configure with -DISPH2_WITH_HYPRE=ON)");
#endif
}

void ShiftingSettings::validate() const {
  if (!(coefficient >= 0.0 && coefficient <= 100.0))
    fail("scheme.shifting.coefficient", coefficient, "must be in [0, 100]");
  if (!(max_fraction > 0.0 && max_fraction <= 0.5))
    fail("scheme.shifting.max_fraction", max_fraction, "must be in (0, 0.5]");
  if (!(reference_speed >= 0.0) || !std::isfinite(reference_speed))
    fail("scheme.shifting.reference_speed", reference_speed, "must be finite and non-negative");
}

void XsphSettings::validate() const {
  if (!(epsilon >= 0.0 && epsilon <= 1.0))
    fail("scheme.xsph", epsilon, "must be in [0, 1]");
}

void StepCheckSettings::validate() const {
  if (!(surface_jump_factor == 0.0 ||
        (surface_jump_factor > 1.0 && std::isfinite(surface_jump_factor))))
    fail("scheme.surface_jump_factor", surface_jump_factor, "must be 0 (off) or above 1");
  if (surface_jump_min < 0)
    fail("scheme.surface_jump_min", surface_jump_min, "must be zero or positive");
}

void SchemeSettings::validate() const {
  (void)makeKernel(kernel, 1.0); // throws for an unknown name
  if (!(h_over_dx >= 1.0 && h_over_dx <= 3.0))
    fail("resolution.h_over_dx", h_over_dx, "must be in [1, 3]");
  if (!(noise_damping >= 0.0 && std::isfinite(noise_damping)))
    fail("scheme.noise_damping", noise_damping, "must be finite and >= 0 [1/s]");
  // Its explicit substeps, dt / (0.125 / lambda) per step, stay few: at 1e4 and dt 0.01 s, 800.
  if (noise_damping > 1e4)
    fail("scheme.noise_damping", noise_damping,
         "must be <= 10000 [1/s] (the damping substeps at 0.125 / lambda s; measured useful "
         "values are 6-20)");
  ppe.validate();
  surface.validate();
  solver.validate();
  shifting.validate();
  xsph.validate();
  geometry.validate();
  sph2.validate();
  checks.validate();
  const bool adjoint = ppe.divergence == DivergenceForm::Adjoint ||
                       ppe.divergence == DivergenceForm::AdjointDifference ||
                       ppe.divergence == DivergenceForm::AdjointConsistent ||
                       ppe.divergence == DivergenceForm::AdjointInterior;
  if (ppe.surface_pressure == SurfacePressure::Extrapolated &&
      (ppe.laplacian == PpeLaplacian::Composite || ppe.laplacian == PpeLaplacian::Exact))
    throw std::invalid_argument("scheme.surface_pressure = \"extrapolated\" needs "
                                "scheme.ppe_laplacian = \"sph2\" or \"morris\" (it is \"" +
                                name(ppe.laplacian) +
                                "\"; the composite and exact PPEs keep "
                                "p = 0 on the surface)");
  if (ppe.laplacian == PpeLaplacian::Composite &&
      (pressure_gradient != PressureGradientForm::Difference ||
       gradient_kernel == GradientKernel::Sph2))
    throw std::invalid_argument("scheme.ppe_laplacian = \"composite\" is built from the "
                                "difference-form pressure gradient with the standard, "
                                "corrected or compatible kernel");
  if (ppe.laplacian == PpeLaplacian::Exact &&
      (pressure_gradient != PressureGradientForm::Difference ||
       gradient_kernel == GradientKernel::Sph2 || adjoint))
    throw std::invalid_argument("scheme.ppe_laplacian = \"exact\" is the divergence of the "
                                "pressure gradient as matrices: it needs scheme.pressure_gradient "
                                "= \"difference\", scheme.gradient_kernel = \"standard\", "
                                "\"corrected\" or \"compatible\" and a difference-form "
                                "divergence (standard, corrected, near_surface or compatible)");
  if (ppe.projection != ProjectionForm::Single &&
      (ppe.laplacian == PpeLaplacian::Composite || ppe.laplacian == PpeLaplacian::Exact))
    throw std::invalid_argument("scheme.projection = \"" + name(ppe.projection) +
                                "\" acts on the approximate "
                                "projection of the sph2 or morris PPE; the \"" +
                                name(ppe.laplacian) + "\" one is already idempotent");
  if (ppe.divergence == DivergenceForm::Compatible &&
      (pressure_gradient != PressureGradientForm::Difference ||
       gradient_kernel != GradientKernel::Compatible))
    throw std::invalid_argument("scheme.divergence = \"compatible\" is the divergence of the "
                                "compatible kernel: it needs scheme.pressure_gradient = "
                                "\"difference\" and scheme.gradient_kernel = \"compatible\"");
  if (adjoint && (pressure_gradient != PressureGradientForm::Difference ||
                  gradient_kernel == GradientKernel::Sph2))
    throw std::invalid_argument(
        "scheme.divergence = \"" + name(ppe.divergence) +
        "\" is the adjoint of the difference-form pressure gradient with the standard or "
        "corrected kernel (scheme.pressure_gradient = \"difference\", scheme.gradient_kernel "
        "= \"standard\" or \"corrected\")");
}

SchemeSettings SchemeSettings::isph2() {
  SchemeSettings s; // the defaults are I-SPH(2)
  s.preset = "isph2";
  return s;
}

SchemeSettings SchemeSettings::conventional() {
  SchemeSettings s;
  s.preset = "conventional";
  s.ppe.laplacian = PpeLaplacian::Morris;
  s.ppe.divergence = DivergenceForm::Standard;
  s.ppe.alpha = 0.01;
  s.pressure_gradient = PressureGradientForm::Symmetric;
  s.gradient_kernel = GradientKernel::Standard;
  s.viscous_laplacian = ViscousLaplacian::Morris;
  s.surface.method = SurfaceMethod::Marrone;
  s.noise_damping = 0.0; // conventional ISPH as the paper compares it: no stabilisation
  return s;
}

SchemeSettings SchemeSettings::preset_named(std::string_view n) {
  if (n == "isph2")
    return isph2();
  if (n == "conventional")
    return conventional();
  throw std::invalid_argument("scheme preset '" + std::string(n) +
                              "' is unknown (expected isph2 or conventional)");
}

void PhysicsSettings::validate() const {
  if (!(density > 0.0) || !std::isfinite(density))
    fail("physics.density", density, "must be positive");
  if (gravity && !gravity->allFinite())
    throw std::invalid_argument("physics.gravity: must be finite");
  if (!(kinematic_viscosity >= 0.0) || !std::isfinite(kinematic_viscosity))
    fail("physics.viscosity", kinematic_viscosity, "must be non-negative");
}

void TimeSettings::validate() const {
  if (!(dt > 0.0) || !std::isfinite(dt))
    fail(adaptive ? "time.dt_initial" : "time.dt", dt, "must be positive");
  if (!(dt_max > 0.0))
    fail("time.dt_max", dt_max, "must be positive");
  if (!(dt_growth >= 1.0 && dt_growth <= 2.0))
    fail("time.dt_growth", dt_growth, "must be in [1, 2]");
  if (!(end_time > 0.0) || !std::isfinite(end_time))
    fail("time.end", end_time, "must be positive");
  if (!(cfl > 0.0 && cfl <= 2.0))
    fail("time.cfl", cfl, "must be in (0, 2]");
  if (!(viscous > 0.0 && viscous <= 1.0))
    fail("time.viscous", viscous, "must be in (0, 1]");
  if (!(gravity > 0.0 && gravity <= 2.0))
    fail("time.gravity", gravity, "must be in (0, 2]");
}

} // namespace isph2
