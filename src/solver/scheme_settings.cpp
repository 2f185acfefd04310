#include "solver/scheme_settings.hpp"

#include "kernels/kernels.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace isph2 {
namespace {

/// One table per enum: the names used in files and on the command line.
template <class E, std::size_t N>
E parseName(std::string_view s, const std::array<std::pair<const char*, E>, N>& table,
            const char* what) {
  for (const auto& [n, v] : table)
    if (s == n)
      return v;
  std::string expected;
  for (const auto& [n, v] : table)
    expected += (expected.empty() ? "" : ", ") + std::string(n);
  throw std::invalid_argument(std::string(what) + " '" + std::string(s) + "' is unknown (expected " +
                              expected + ")");
}

template <class E, std::size_t N>
std::string nameOf(E e, const std::array<std::pair<const char*, E>, N>& table) {
  for (const auto& [n, v] : table)
    if (v == e)
      return n;
  return "unknown";
}

constexpr std::array<std::pair<const char*, PpeLaplacian>, 2> ppe_laplacians{
    {{"sph2", PpeLaplacian::Sph2}, {"morris", PpeLaplacian::Morris}}};
constexpr std::array<std::pair<const char*, DivergenceForm>, 3> divergences{
    {{"standard", DivergenceForm::Standard},
     {"corrected", DivergenceForm::Corrected},
     {"near_surface", DivergenceForm::NearSurface}}};
constexpr std::array<std::pair<const char*, PressureGradientForm>, 2> gradient_forms{
    {{"difference", PressureGradientForm::Difference},
     {"symmetric", PressureGradientForm::Symmetric}}};
constexpr std::array<std::pair<const char*, GradientKernel>, 3> gradient_kernels{
    {{"standard", GradientKernel::Standard},
     {"corrected", GradientKernel::Corrected},
     {"sph2", GradientKernel::Sph2}}};
constexpr std::array<std::pair<const char*, LinearSolverKind>, 3> solvers{
    {{"bicgstab_ilut", LinearSolverKind::BicgstabIlut},
     {"bicgstab_diagonal", LinearSolverKind::BicgstabDiagonal},
     {"umfpack", LinearSolverKind::Umfpack}}};
constexpr std::array<std::pair<const char*, ViscousLaplacian>, 2> viscous_laplacians{
    {{"sph2", ViscousLaplacian::Sph2}, {"morris", ViscousLaplacian::Morris}}};

[[noreturn]] void fail(const char* key, double value, const char* requirement) {
  throw std::invalid_argument(std::string(key) + " = " + std::to_string(value) + ": " +
                              requirement);
}

} // namespace

PpeLaplacian parsePpeLaplacian(std::string_view s) {
  return parseName(s, ppe_laplacians, "PPE Laplacian");
}
DivergenceForm parseDivergenceForm(std::string_view s) {
  return parseName(s, divergences, "divergence form");
}
PressureGradientForm parsePressureGradientForm(std::string_view s) {
  return parseName(s, gradient_forms, "pressure gradient form");
}
GradientKernel parseGradientKernel(std::string_view s) {
  return parseName(s, gradient_kernels, "gradient kernel");
}
LinearSolverKind parseLinearSolverKind(std::string_view s) {
  return parseName(s, solvers, "linear solver");
}
ViscousLaplacian parseViscousLaplacian(std::string_view s) {
  return parseName(s, viscous_laplacians, "viscous Laplacian");
}
std::string name(PpeLaplacian v) { return nameOf(v, ppe_laplacians); }
std::string name(DivergenceForm v) { return nameOf(v, divergences); }
std::string name(PressureGradientForm v) { return nameOf(v, gradient_forms); }
std::string name(GradientKernel v) { return nameOf(v, gradient_kernels); }
std::string name(LinearSolverKind v) { return nameOf(v, solvers); }
std::string name(ViscousLaplacian v) { return nameOf(v, viscous_laplacians); }

void PpeSettings::validate() const {
  if (!(near_surface_det >= 0.0 && near_surface_det <= 1.5))
    fail("scheme.near_surface_det", near_surface_det, "must be in [0, 1.5]");
  if (!(alpha >= 0.0 && alpha < 1.0))
    fail("scheme.alpha", alpha, "must be in [0, 1)");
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
}

void ShiftingSettings::validate() const {
  if (!(coefficient >= 0.0 && coefficient <= 100.0))
    fail("scheme.shifting.coefficient", coefficient, "must be in [0, 100]");
  if (!(max_fraction > 0.0 && max_fraction <= 0.5))
    fail("scheme.shifting.max_fraction", max_fraction, "must be in (0, 0.5]");
}

void XsphSettings::validate() const {
  if (!(epsilon >= 0.0 && epsilon <= 1.0))
    fail("scheme.xsph", epsilon, "must be in [0, 1]");
}

void SchemeSettings::validate() const {
  (void)makeKernel(kernel, 1.0); // throws for an unknown name
  if (!(h_over_dx >= 1.0 && h_over_dx <= 3.0))
    fail("resolution.h_over_dx", h_over_dx, "must be in [1, 3]");
  ppe.validate();
  surface.validate();
  solver.validate();
  shifting.validate();
  xsph.validate();
  geometry.validate();
  sph2.validate();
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
    fail("time.dt", dt, "must be positive");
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
