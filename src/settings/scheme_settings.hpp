// Scheme settings: which operator, form, detector, solver and physics a run uses. A plain
// struct per part, with defaults and validate(). The stepper is built from them once; inner
// loops never branch on a string. The presets isph2() and conventional() are just settings
// (METHOD.md section 3, table "Scheme presets").
#pragma once

#include "operators/geometry.hpp"
#include "operators/sph2_operators.hpp"
#include "surface/free_surface.hpp"

#include <limits>
#include <optional>
#include <string>
#include <string_view>

namespace isph2 {

/// Composite: the least-squares projection of pressure/composite_ppe.hpp (G^T W G plus a
/// small Morris penalty), which cannot amplify. Exact: the step's own divergence of its own
/// gradient (pressure/exact_ppe.hpp). New values go last.
enum class PpeLaplacian { Sph2, Morris, Composite, Exact };
/// New forms go last (the ParaView filter numbers them). The adjoint forms are built from the
/// kernel gradient of the step's difference-form pressure gradient (solver/projection_parts).
enum class DivergenceForm {
  Standard,
  Corrected,
  NearSurface,
  Adjoint,
  AdjointDifference,
  AdjointConsistent,
  AdjointInterior,
  Compatible
};
enum class PressureGradientForm { Difference, Symmetric };
/// How the step applies its projection P = I - Q (Q = dt/rho G A^-1 D, scaled): Single is
/// v^{n+1} = P v*; Quadratic is v^{n+1} = (2P - P^2) v* = (I - Q^2) v*, a second solve of the
/// same PPE matrix on the residual divergence whose gradient is added back. Each eigenvalue
/// 1 - mu of P becomes 1 - mu^2: the disordered particles' modes with mu slightly below 0
/// (|1 - mu| up to 1.014 per step) decay instead of growing (docs/projection_stability.md).
/// Quartic is (I - Q^4) v*, three further solves: (I + Q + Q^2 + Q^3) P v*; 1 - mu^4 also
/// keeps the nearly imaginary mu, which 1 - mu^2 lets grow by |mu|^2, from growing.
/// New values go last.
enum class ProjectionForm { Single, Quadratic, Quartic };
/// Kernel gradient used by the difference-form pressure gradient (eq. 10).
/// New kernels go last. Compatible: operators/compatible_kernel.hpp (G and its adjoint
/// divergence both consistent, K antisymmetric); Sbp: operators/sbp_kernel.hpp (the same two
/// properties from the least change of each matrix entry, K not antisymmetric).
enum class GradientKernel { Standard, Corrected, Sph2, Compatible, Sbp };
/// New kinds go last: the ParaView filter (vtkISPH2Step) numbers them in this order.
enum class LinearSolverKind {
  BicgstabIlut,
  BicgstabDiagonal,
  Umfpack,
  BicgstabIlu0,
  Cholmod,
  GmresAmg,   ///< hypre GMRES with BoomerAMG (builds with hypre only)
  BicgstabAmg ///< hypre BiCGSTAB with BoomerAMG (builds with hypre only)
};
/// Laplacian of velocity in the viscous term.
enum class ViscousLaplacian { Sph2, Morris };
/// The noise damping's operator (physics/momentum.hpp noiseDampingAcceleration): Viscous applies
/// lambda N~ (a viscosity lambda h^2 on each pair's deviation from the local linear field),
/// Biharmonic -lambda N~ N~: N~'s eigenvalues are real and non-positive, so its square damps
/// too, but a resolved flow's small deviation only by its square (docs/projection_stability.md).
enum class NoiseDampingForm { Viscous, Biharmonic };
/// How a wall row extrapolates the fluid's pressure onto its wall particle along the wall:
/// Hydrostatic, with rho (g - a_wall) only (Adami, Hu & Adams 2012); FluidGradient, with the
/// fluid's own pressure gradient of the previous step for the tangential part (the normal
/// part stays rho (g - a_wall) . n, the wall's Neumann condition) [choice, ours].
enum class WallExtrapolation { Hydrostatic, FluidGradient };
/// The free-surface particles' pressure. Zero: the paper's (p = 0 on each of them).
/// Extrapolated [ours]: p_i = H_i G_i, H_i the particle's height under the line through it
/// and its surface neighbours, G_i the pressure's slope across that line from its fluid
/// neighbours (pressure/ppe.hpp). A surface particle off that line by delta then has the
/// pressure its neighbours' linear field gives it, where p = 0 left the corrected gradient
/// an error rho |g| delta along its own normal (docs/projection_stability.md, "2026-12-25
/// (2)").
enum class SurfacePressure { Zero, Extrapolated };

/// Parse / print the names used in case files and on the command line. parse* throw
/// std::invalid_argument naming the value and listing the accepted names.
PpeLaplacian parsePpeLaplacian(std::string_view s);
DivergenceForm parseDivergenceForm(std::string_view s);
PressureGradientForm parsePressureGradientForm(std::string_view s);
ProjectionForm parseProjectionForm(std::string_view s);
GradientKernel parseGradientKernel(std::string_view s);
LinearSolverKind parseLinearSolverKind(std::string_view s);
ViscousLaplacian parseViscousLaplacian(std::string_view s);
NoiseDampingForm parseNoiseDampingForm(std::string_view s);
WallExtrapolation parseWallExtrapolation(std::string_view s);
SurfacePressure parseSurfacePressure(std::string_view s);
std::string name(PpeLaplacian v);
std::string name(DivergenceForm v);
std::string name(PressureGradientForm v);
std::string name(ProjectionForm v);
std::string name(GradientKernel v);
std::string name(LinearSolverKind v);
std::string name(ViscousLaplacian v);
std::string name(NoiseDampingForm v);
std::string name(WallExtrapolation v);
std::string name(SurfacePressure v);

struct PpeSettings {
  PpeLaplacian laplacian = PpeLaplacian::Sph2;
  DivergenceForm divergence = DivergenceForm::NearSurface;
  double near_surface_det = 0.8; ///< det L at or below which NearSurface uses the standard form
  /// Density-invariance term alpha (rho_ref - rho*) / dt^2 added to the source (Asai 2012);
  /// 0 switches it off. rho* is the kernel-summation density, rho_ref that of a fully
  /// supported particle at t = 0. Near the surface (det L <= near_surface_det) only
  /// compression is corrected: a truncated kernel's deficit is not an expansion [choice].
  double alpha = 0.0;
  /// The wall rows' no-penetration pressure for free-surface fluid approaching a wall
  /// (rho0/dt times approach speed times depth). Off by default: the kernel gradient of an
  /// isolated splash particle does not see that pressure as a clean p / depth, and on the
  /// 5 mm dam break it threw such particles back from the far wall at 10 m/s (measured).
  /// Without it, the kinematic wall guard (physics/wall_guard) stops the approach.
  bool wall_approach_pressure = false;
  /// Hydrostatic (the default) is exact for water at rest but not for water that accelerates
  /// along the wall: at a standing wave's antinode the wall particles above and below the
  /// water line took g where the water had g + a, and the row next to the wall came apart
  /// (docs/projection_stability.md, "What breaks the standing wave").
  WallExtrapolation wall_extrapolation = WallExtrapolation::Hydrostatic;
  /// FluidGradient uses a fluid particle's gradient only where it differs from rho g by at
  /// most this many rho |g| (cases with gravity), elsewhere rho (g - a_w): a wave accelerates
  /// the water by a fraction of g, an impact by many g, and there the previous step's
  /// gradient is no extrapolation of this step's. Measured (2 cm Martin & Moyce dam break /
  /// 1 cm standing wave, docs/projection_stability.md): 0.5 -> out at 0.876 s / 6.25 s, no bound
  /// 0.805 s / 6.28 s, the hydrostatic rows 0.906 s / 2.47 s (half-spacing guard for the wave).
  double wall_extrapolation_bound = 0.5;
  /// With the SPH(2) and Morris Laplacians (the composite and exact PPEs keep p = 0).
  SurfacePressure surface_pressure = SurfacePressure::Zero;
  /// The kinematic wall guard (physics/wall_guard) stops fluid moving into a wall once it
  /// is closer than this many dx to a wall particle along its normal; 0 switches it off.
  /// At rest the first fluid column sits 1 dx from the wall layer, so the default 1 stops
  /// every approach, also the first column's oscillation in a wave; 0.5 lets fluid come up
  /// to the wall's face (half a spacing in front of its particles).
  double wall_guard_gap = 1.0;
  /// Negative pressures set to 0 after the solve [choice; the paper is silent]: for
  /// violent free-surface flows (dam break) where suction spikes in thin sheets and splash
  /// pulled particles at 6 m/s; wrong where the flow has real negative pressure (the
  /// rotating square's centre is at -0.147 rho omega^2 L^2), so it is off by default.
  bool clamp_negative_pressure = false;
  /// The composite PPE's penalty on pressure differences, relative to its G^T W G part
  /// (pressure/composite_ppe.hpp): keeps the pressure modes the gradient does not see out.
  /// It biases the smooth pressure: the rotating square's centre pressure after one step at
  /// dx 1 cm is -0.0489 / -0.1201 / -0.1431 / -0.1434 rho omega^2 L^2 (exact -0.1473) with
  /// 1e-2 / 1e-3 / 1e-5 / 1e-6, and 1e-8 gives what 1e-6 does; so 1e-6.
  double composite_penalty = 1e-6;
  /// Single: the paper's. Quadratic: see ProjectionForm [choice, measured in
  /// docs/projection_stability.md]; one more solve per step.
  ProjectionForm projection = ProjectionForm::Single;
  void validate() const;
};

struct LinearSolverSettings {
  /// ILU(0) preconditioning by default: on the 5 mm dam break it needs 34 BiCGSTAB
  /// iterations instead of the diagonal preconditioner's 174 and makes the step 1.6x faster
  /// on one thread, 1.8x on two (bench/results/perf.md). On the 40,000-particle rotating
  /// square the diagonal one is faster (1.26x): ILU(0)'s serial triangular solves cost more
  /// there than its fewer iterations save. ILUT (fill 10, drop 1e-4) needs 6 iterations but
  /// its factorisation costs more than that saves; UMFPACK is slower still (README).
  LinearSolverKind kind = LinearSolverKind::BicgstabIlu0;
  double tolerance = 1e-8; ///< relative residual |b - A x| / |b|
  int max_iterations = 2000;
  double ilut_drop_tolerance = 1e-4;
  int ilut_fill_factor = 10;
  /// gmres_amg / bicgstab_amg: the AMG hierarchy is built anew every this many matrices
  /// (1: every step; always when the number of unknowns changes) and kept in between as
  /// the preconditioner of the new matrices, each still solved to `tolerance`. 10: on the
  /// 5 mm rotating square the solve then costs 0.44x of a set-up every step at the same
  /// iteration count, on the 5 mm dam break 0.66x (docs/amg_solver.md).
  int amg_setup_interval = 10;
  /// BoomerAMG's strength threshold (0.25 is hypre's choice for 2D problems).
  double amg_strong_threshold = 0.25;
  /// BoomerAMG's aggressive coarsening on this many of the finest levels (multipass
  /// interpolation there); 0: none. 1: on PySPH's dam break (dx 0.015, adaptive dt), where
  /// the hierarchy is rebuilt at most steps, a set-up costs 2.5x less and the whole run
  /// 0.78-0.80x; on the 5 mm dam breaks the solve 0.7-0.8x; on the 5 mm rotating square,
  /// rebuilt rarely, 4.9 instead of 2.8 iterations and the solve 1.04-1.11x
  /// (docs/amg_solver.md).
  int amg_aggressive_levels = 1;
  bool warm_start = true;             ///< start from the previous step's pressure
  bool fail_on_no_convergence = true; ///< a numerical failure (exit 3) rather than a warning
  void validate() const;
};

/// Optimised particle shifting, Khayyer, Gotoh & Shimizu (2017) (METHOD.md 3.5).
struct ShiftingSettings {
  bool enabled = false;
  double coefficient = 2.0;  ///< A in D = A h |v| dt
  double max_fraction = 0.1; ///< cap on |dr| as a fraction of dx
  /// Floor U_ref on the speed in D = A h max(|v_i|, U_ref) dt [choice; 0 = OPS as published].
  /// With |v_i| alone, water that comes to rest stops being shifted and keeps whatever
  /// disorder it has: behind the solitary-wave paddle once it stops, where an oscillation then
  /// grows at the water line (cases/solitary_wave.toml sets 0.1 m/s; README has the runs).
  double reference_speed = 0.0;
  void validate() const;
};

/// XSPH velocity smoothing of the advection (paper eq. 9); epsilon = 0 switches it off.
struct XsphSettings {
  double epsilon = 0.0;
  void validate() const;
};

/// Thresholds of the per-step fault checks that are a matter of judgement (the time-step
/// limits are in TimeSettings). A jump in the free-surface particle count between two steps
/// by more than `surface_jump_factor` (up or down) and by more than `surface_jump_min`
/// particles is a "surface collapse" (the detector or the flow broke down); a factor of 0
/// switches the check off. Defaults: 2 and 20 particles, so small sets and the gradual
/// growth of a splash pass.
struct StepCheckSettings {
  double surface_jump_factor = 2.0;
  int surface_jump_min = 20;
  void validate() const;
};

struct SchemeSettings {
  std::string preset = "isph2"; ///< name of the preset the settings started from
  std::string kernel = "wendland_c2";
  double h_over_dx = 1.3;
  PpeSettings ppe;
  PressureGradientForm pressure_gradient = PressureGradientForm::Difference;
  GradientKernel gradient_kernel = GradientKernel::Corrected;
  ViscousLaplacian viscous_laplacian = ViscousLaplacian::Sph2;
  /// A dissipative stabilisation [ours]: damping of the velocity's deviation from its local
  /// linear field (physics/momentum.hpp noiseDampingAcceleration), which leaves uniform
  /// flow, rigid rotation and every linear field alone and damps particle-scale noise: on
  /// disordered particles the projection pumps energy into such modes near the free surface
  /// (docs/projection_stability.md). The I-SPH(2) default is the biharmonic form at 4 1/s
  /// (a = -4 N~(N~ v), N~ the dimensionless pair operator: noise damped at up to 200-350 1/s, a
  /// resolved flow by the square of its small residual); 0 is the paper's scheme and the
  /// conventional preset's. The viscous form is a viscosity noise_damping h^2 on the same
  /// deviation. Explicit, substepped where dt is above its own limit
  /// (physics/momentum.hpp noiseDampingLimit).
  double noise_damping = 4.0;
  NoiseDampingForm noise_damping_form = NoiseDampingForm::Biharmonic;
  SurfaceSettings surface;
  LinearSolverSettings solver;
  ShiftingSettings shifting;
  XsphSettings xsph;
  GeometrySettings geometry;
  Sph2Settings sph2;
  StepCheckSettings checks;
  void validate() const;

  /// I-SPH(2): SPH(2) PPE Laplacian, rho0/dt div v* with the near-surface divergence,
  /// difference-form pressure gradient with corrected kernel gradients, Marrone + det L.
  static SchemeSettings isph2();
  /// Conventional ISPH: Morris Laplacian, stabilised source (alpha = 0.01), standard
  /// divergence, symmetric pressure gradient, Marrone only.
  static SchemeSettings conventional();
  /// "isph2" or "conventional"; throws std::invalid_argument otherwise.
  static SchemeSettings preset_named(std::string_view name);
};

/// Physics a case declares. Absent parts are not built (no gravity object without gravity).
struct PhysicsSettings {
  double density = 1000.0;          ///< rho0 [kg/m^3]
  std::optional<Vec2> gravity;      ///< [m/s^2]; none: no gravity
  double kinematic_viscosity = 0.0; ///< nu [m^2/s]; 0: inviscid
  bool no_slip = true;              ///< walls: no-slip (true) or free-slip (false)
  void validate() const;
};

/// The time step and its limits. A fixed dt is checked against the limits every step; an
/// adaptive one (time.dt = "adaptive") is chosen from them every step (solver/time_step.hpp).
struct TimeSettings {
  /// Fixed: the step [s]. Adaptive: the first step's upper bound (time.dt_initial, by
  /// default the smaller of the viscous and gravity limits and dt_max: adaptiveStartDt), a
  /// single dt for tools that need one (tolerances, analyse).
  double dt = 1e-4;
  bool adaptive = false;
  double dt_max = std::numeric_limits<double>::infinity(); ///< adaptive: dt <= dt_max [s]
  /// Adaptive: dt_n <= dt_growth dt_{n-1}, so a flow that slows down does not jump to a dt
  /// the pressure solve and the shifting have never seen (1: never above the first step).
  double dt_growth = 1.1;
  double end_time = 1.0;
  double cfl = 0.5;       ///< dt <= cfl h / v_max
  double viscous = 0.125; ///< dt <= viscous h^2 / nu
  double gravity = 0.25;  ///< dt <= gravity sqrt(h / |g|)
  void validate() const;
};

} // namespace isph2
