#include "solver/simulation.hpp"

#include "cases/scene_builder.hpp"
#include "neighbours/neighbour_cache.hpp"
#include "operators/basic_operators.hpp"
#include "operators/compatible_kernel.hpp"
#include "operators/sbp_kernel.hpp"
#include "physics/momentum.hpp"
#include "physics/piston.hpp"
#include "physics/shifting.hpp"
#include "physics/wall_guard.hpp"
#include "pressure/composite_ppe.hpp"
#include "pressure/exact_ppe.hpp"
#include "pressure/ppe.hpp"
#include "solver/projection_parts.hpp"
#include "solver/projection_probe.hpp"
#include "solver/step_checks.hpp"
#include "solver/time_step.hpp"
#include "surface/surface_plane.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace isph2 {

NumericalFailure::NumericalFailure(std::string check_, std::int64_t step_, double time_,
                                   std::int64_t particle_, Vec2 position_,
                                   const std::string& detail)
    : std::runtime_error([&] {
        std::ostringstream m;
        m << "numerical failure (" << check_ << ") at step " << step_ << ", t = " << time_ << " s";
        if (particle_ >= 0)
          m << ", particle " << particle_ << " at (" << position_.x() << ", " << position_.y()
            << ")";
        m << ": " << detail;
        return m.str();
      }()),
      check(std::move(check_)), step(step_), time(time_), particle(particle_), position(position_) {
}

namespace {

/// Adds the wall-clock time of a scope to one phase counter.
class PhaseTimer {
public:
  explicit PhaseTimer(double& seconds)
      : seconds_(seconds), start_(std::chrono::steady_clock::now()) {}
  ~PhaseTimer() {
    seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;

private:
  double& seconds_;
  std::chrono::steady_clock::time_point start_;
};

bool needsSph2(const SchemeSettings& s, bool viscous) {
  return s.ppe.laplacian == PpeLaplacian::Sph2 || s.gradient_kernel == GradientKernel::Sph2 ||
         (viscous && s.viscous_laplacian == ViscousLaplacian::Sph2);
}

} // namespace

struct Simulation::Impl {
  CaseDefinition def;
  ParticleSet state; ///< the last good state
  ParticleSet next;  ///< the state being computed
  StepDiagnostics diag;
  Kernel kernel;
  double w_dx, rho_ref = 0.0;
  bool viscous, sph2_needed;
  bool noise_damping; ///< scheme.noise_damping > 0
  std::vector<std::int64_t> mirror;
  std::vector<Vec2> wall_normal;
  std::vector<SurfacePlane> surface_planes; ///< this step's, with the extrapolated surface pressure
  std::unique_ptr<LinearSolver> solver;
  /// det L at or below which a particle is near the free surface; -1 when the case has no
  /// free surface (surface method none), where a low det L only means disorder.
  double near_surface_det;
  NeighbourCache neighbour_cache; ///< one cell-list search serves several phases and steps
  Geometry geometry;              ///< geometry of the positions the current phase works on
  Sph2Geometry sph2;
  PpeSystem ppe;
  CompositePpe composite;      ///< the least-squares PPE, when the scheme uses it
  CompatibleKernel compatible; ///< built after the surface detection when the scheme uses it
  std::vector<Vec2> start_position;
  /// WallExtrapolation::FluidGradient: grad p of the last committed step (empty before the
  /// first, and after a restart: that step's wall rows are hydrostatic) and of this one.
  std::vector<Vec2> last_pressure_gradient, pending_pressure_gradient;
  /// Energies at the last account() of this step (after the last one: the step's own).
  Energies budget_mark;
  /// This step's size, chosen once at its start (planStep): every phase integrates over
  /// plan.dt, never over the case's time.dt (which an adaptive case only starts from).
  StepPlan plan;

  Impl(const CaseDefinition& d, ParticleSet initial, std::optional<double> reference)
      : def(d), state(std::move(initial)),
        kernel(makeKernel(d.scheme.kernel, d.scheme.h_over_dx * d.dx)),
        w_dx(std::visit([&](const auto& k) { return k.w(d.dx); }, kernel)),
        viscous(d.physics.kinematic_viscosity > 0.0), sph2_needed(needsSph2(d.scheme, viscous)),
        noise_damping(d.scheme.noise_damping > 0.0), mirror(dummyMirrors(state, d.periodic)),
        wall_normal(wallNormals(state, kernelSupport(kernel), d.periodic)),
        solver(makeLinearSolver(d.scheme.solver)),
        near_surface_det(
            d.scheme.surface.method == SurfaceMethod::None ? -1.0 : d.scheme.ppe.near_surface_det) {
    def.validate();
    state.checkConsistent();
    rho_ref = reference ? *reference : referenceDensity();
  }

  // --- the phases of one step -------------------------------------------------------------
  /// The step's dt (fixed, or adaptive from the state), then the paddle to its place at the
  /// step's end.
  void beginStep() {
    plan = planStep(def, state);
    next = state;
    diag = StepDiagnostics{};
    movePiston(def.wave_maker, plan.dt, mirror, next);
    budget_mark = energies(next, def.physics.gravity);
  }

  /// Neighbours and geometry at `positions`; the SPH(2) geometry too where the scheme needs it
  /// and `with_sph2` (the predictor's damping and Morris viscosity do not).
  void updateNeighbours(std::span<const Vec2> positions, bool with_sph2 = true) {
    NeighbourList list = std::move(geometry.neighbours); // its storage, refilled
    geometry.neighbours = NeighbourList{};               // valid (empty) should find throw
    {
      PhaseTimer t(diag.seconds.neighbours);
      neighbour_cache.find(positions, kernelSupport(kernel), def.periodic, list);
    }
    PhaseTimer t(diag.seconds.geometry);
    rebuildGeometry(geometry, positions, next.volume, std::move(list), kernel, def.scheme.geometry,
                    def.periodic);
    if (sph2_needed && with_sph2)
      rebuildSph2Geometry(sph2, geometry, def.scheme.sph2);
    diag.L_fallbacks = geometry.L_fallback_count;
    diag.M_fallbacks = sph2_needed ? sph2.fallback_count : 0;
  }

  /// v* = v^n + dt (nu lap v^n + noise damping + g), fluid only; the viscous terms on the
  /// geometry at r^n.
  void predictVelocity() {
    std::vector<Vec2> accel;
    if (viscous || noise_damping)
      updateNeighbours(next.position,
                       viscous && def.scheme.viscous_laplacian == ViscousLaplacian::Sph2);
    PhaseTimer t(diag.seconds.predict);
    if (viscous)
      accel = viscousAcceleration(geometry, sph2_needed ? &sph2 : nullptr,
                                  def.scheme.viscous_laplacian, def.physics.kinematic_viscosity,
                                  def.physics.no_slip, next.velocity, next.kind);
    if (noise_damping) {
      const std::vector<Vec2> noise = noiseDampingRate();
      if (accel.empty())
        accel = noise;
      else
        for (std::size_t i = 0; i < accel.size(); ++i)
          accel[i] += noise[i];
    }
    const double dt = plan.dt;
    for (std::size_t i = 0; i < next.size(); ++i) {
      if (next.kind[i] != Kind::Fluid)
        continue;
      if (!accel.empty())
        next.velocity[i] += dt * accel[i];
      if (def.physics.gravity)
        next.velocity[i] += dt * *def.physics.gravity;
    }
  }

  /// The noise damping's acceleration on velocities w, geometry at r^n.
  std::vector<Vec2> noiseRate(std::span<const Vec2> w) const {
    return noiseDampingAcceleration(geometry, def.scheme.noise_damping_form,
                                    def.scheme.noise_damping, def.scheme.h_over_dx * def.dx, w,
                                    next.kind);
  }

  /// The noise damping's acceleration at v^n, or where dt is above its own explicit limit
  /// (physics/momentum.hpp noiseDampingLimit, from this step's spectral bound: 3-4 ms for the
  /// biharmonic form at lambda 4 on water disordered by 0.25 dx, 6.2 ms on a lattice, 20-90
  /// times less where particles crowd to 0.35-0.5 dx) the mean rate of n = ceil(dt / limit)
  /// substeps of dt / n,
  /// each within the limit, on the geometry at r^n: the damping is a stabiliser, and its
  /// limit must not stop a run whose physics allows a larger step (the rotating square's dt
  /// 0.01-0.1 s were rejected before). n goes to diagnostics.csv (damping_substeps).
  std::vector<Vec2> noiseDampingRate() {
    const double dt = plan.dt;
    const int substeps =
        noiseDampingSubsteps(def.scheme.noise_damping_form, def.scheme.noise_damping,
                             noiseDampingSpectralBound(geometry, next.kind), dt);
    diag.damping_substeps = substeps;
    std::vector<Vec2> rate = noiseRate(next.velocity);
    if (substeps == 1)
      return rate;
    const double sub = dt / substeps;
    std::vector<Vec2> w = next.velocity;
    for (int k = 1; k <= substeps; ++k) {
      for (std::size_t i = 0; i < w.size(); ++i)
        w[i] += sub * rate[i]; // rate is 0 off the fluid
      if (k < substeps)
        rate = noiseRate(w);
    }
    for (std::size_t i = 0; i < w.size(); ++i)
      rate[i] = (w[i] - next.velocity[i]) / dt;
    return rate;
  }

  /// r* = r^n + dt v*.
  void advect() {
    PhaseTimer t(diag.seconds.predict);
    start_position = next.position;
    for (std::size_t i = 0; i < next.size(); ++i)
      if (next.kind[i] == Kind::Fluid)
        next.position[i] = def.periodic.wrap(next.position[i] + plan.dt * next.velocity[i]);
  }

  void detectFreeSurface() {
    PhaseTimer t(diag.seconds.surface);
    std::vector<std::uint8_t> candidate(next.size());
    for (std::size_t i = 0; i < next.size(); ++i)
      candidate[i] = next.kind[i] == Kind::Fluid;
    SurfaceResult r = isph2::detectFreeSurface(geometry, def.scheme.surface, candidate);
    next.free_surface = std::move(r.free_surface);
    next.surface_normal = std::move(r.normal);
    next.det_L = geometry.det_L;
    next.lambda_min = geometry.lambda_min;
    diag.surface_particles = r.surface_count;
    diag.detached_surface =
        isph2::detachedSurfaceCount(geometry, next.free_surface, candidate, 1.5 * def.dx);
    diag.close_particles = isph2::closeParticleCount(geometry, next.kind, 0.5 * def.dx);
    if (def.scheme.ppe.surface_pressure == SurfacePressure::Extrapolated)
      surface_planes =
          localSurfacePlanes(geometry, kernel, next.kind, next.free_surface, next.surface_normal);
    if (def.scheme.gradient_kernel == GradientKernel::Compatible)
      buildCompatibleKernel(geometry, next.kind, next.free_surface, compatible);
    else if (def.scheme.gradient_kernel == GradientKernel::Sbp)
      buildSbpKernel(geometry, next.kind, next.free_surface, compatible);
  }

  PpeInputs ppeInputs() const {
    PpeInputs in;
    in.kind = next.kind;
    in.free_surface = next.free_surface;
    in.mirror = mirror;
    in.position = next.position;
    in.gravity = def.physics.gravity;
    in.density = def.physics.density;
    in.velocity = next.velocity;
    if (def.scheme.ppe.wall_approach_pressure) // an empty span switches the term off
      in.wall_normal = wall_normal;
    in.dt = plan.dt;
    in.dx = def.dx;
    in.surface_plane = surface_planes;     // empty unless scheme.surface_pressure = extrapolated
    in.previous_velocity = state.velocity; // a moving piston's acceleration
    if (def.scheme.ppe.wall_extrapolation == WallExtrapolation::FluidGradient &&
        last_pressure_gradient.size() == next.size()) {
      in.extrapolation_normal = wall_normal;
      in.fluid_pressure_gradient = last_pressure_gradient;
      in.extrapolation_bound = def.scheme.ppe.wall_extrapolation_bound;
    }
    return in;
  }

  void assemblePressure() {
    PhaseTimer t(diag.seconds.assemble);
    // The composite PPE takes only the wall rows of this system: Morris rows are the cheaper.
    const PpeStencil stencil = def.scheme.ppe.laplacian == PpeLaplacian::Sph2
                                   ? ppeStencilSph2(geometry, sph2)
                                   : ppeStencilMorris(geometry, def.scheme.sph2.eta2_factor);
    diag.weak_ppe_rows = 0;
    for (std::size_t i = 0; i < next.size(); ++i)
      diag.weak_ppe_rows +=
          stencil.weak_row[i] && next.kind[i] == Kind::Fluid && !next.free_surface[i];
    assemblePpe(geometry, stencil, ppeInputs(), pressureSource(), ppe);
    if (def.scheme.ppe.laplacian == PpeLaplacian::Composite)
      assembleCompositePpe(
          geometry, gradientKernel(geometry, def.scheme.gradient_kernel, compatible.K), ppe,
          ppeInputs(), next.velocity, densitySource(), def.scheme.ppe.composite_penalty, composite);
    if (def.scheme.ppe.laplacian == PpeLaplacian::Exact)
      assembleExactPpe(geometry, divergenceKernel(geometry, def.scheme, divergenceInputs()),
                       gradientKernel(geometry, def.scheme.gradient_kernel, compatible.K), ppe,
                       ppeInputs(), next.density, pressureSource(), composite);
  }

  /// A x = b from the guess in x (row r: particle particle_of[r]), reported in the
  /// diagnostics; a failure to converge is a numerical failure unless the settings say
  /// otherwise.
  void solveSystem(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                   std::span<const std::uint32_t> particle_of) {
    solver->computeForRows(A, particle_of);
    const SolveReport report = solver->solve(b, x);
    diag.ppe_iterations = report.iterations;
    diag.ppe_residual = report.residual;
    diag.ppe_converged = report.converged;
    diag.ppe_retries = report.retries;
    failUnlessConverged(report, "");
  }

  void failUnlessConverged(const SolveReport& report, const std::string& which) const {
    if (!report.converged && def.scheme.solver.fail_on_no_convergence)
      throw NumericalFailure("PPE", next.step + 1, plan.end_time, -1, Vec2::Zero(),
                             solver->name() + which + ": " + report.message);
  }

  /// The composite PPE: solve for the fluid unknowns, then every pressure from them.
  void solveCompositePressure() {
    Eigen::VectorXd x(composite.A.rows());
    std::vector<std::uint32_t> particle_of(static_cast<std::size_t>(x.size()));
    for (std::size_t i = 0; i < next.size(); ++i)
      if (const std::int64_t u = composite.unknown_of[i]; u >= 0) {
        x[u] = next.pressure[i];
        particle_of[static_cast<std::size_t>(u)] = static_cast<std::uint32_t>(i);
      }
    solveSystem(composite.A, composite.b, x, particle_of);
    compositePressure(composite, x, next.pressure);
  }

  void solvePressure() {
    PhaseTimer t(diag.seconds.solve);
    if (def.scheme.ppe.laplacian == PpeLaplacian::Composite ||
        def.scheme.ppe.laplacian == PpeLaplacian::Exact) {
      solveCompositePressure();
      return;
    }
    Eigen::VectorXd x = gatherPressure(ppe, next.pressure);
    solveSystem(ppe.A, ppe.b, x, ppe.particle_of);
    scatterPressure(ppe, ppeInputs(), x, next.pressure);
    // The quadratic and quartic projections clamp the pressure they combine from several
    // solves instead (correctVelocity): the further solves must see the first one's linear
    // residual.
    if (def.scheme.ppe.projection == ProjectionForm::Single)
      clampPressure();
  }

  bool clampsPressure() const {
    return def.scheme.ppe.clamp_negative_pressure ||
           def.scheme.pressure_gradient == PressureGradientForm::Symmetric;
  }

  void clampPressure() {
    if (def.scheme.ppe.clamp_negative_pressure)
      for (double& p : next.pressure)
        p = std::max(p, 0.0);
    else if (def.scheme.pressure_gradient == PressureGradientForm::Symmetric)
      clampWallSuction();
  }

  /// The symmetric pressure gradient sums pressures rather than differences, so the
  /// negative pressures extrapolated onto wall particles above the water line would pull
  /// fluid into the wall: with that form, wall and dummy pressures are clamped at 0.
  void clampWallSuction() {
    for (std::size_t i = 0; i < next.size(); ++i)
      if (next.kind[i] != Kind::Fluid && next.pressure[i] < 0.0)
        next.pressure[i] = 0.0;
  }

  /// v^{n+1} = v* - dt / rho grad p; r^{n+1} = r^n + dt (v^{n+1} + XSPH).
  void correctVelocity(std::vector<std::pair<std::uint32_t, Vec2>>* guard = nullptr) {
    PhaseTimer t(diag.seconds.correct);
    const bool polynomial = def.scheme.ppe.projection != ProjectionForm::Single;
    std::vector<Vec2> predicted;
    if (polynomial)
      predicted = next.velocity;
    subtractPressureGradient();
    stopAtWalls(guard);
    // Quadratic and quartic (timed as s_correct): v^{n+1} = v* - dt/rho G (p - p_0 - ...),
    // the p_k from the residual of v* - dt/rho G p; the clamps act on the combined pressure
    // (a clamped p would leave a residual the linear map has not). With p unchanged and no
    // clamp, v^{n+1} is already there.
    if (polynomial && (subtractResidualPressures() || clampsPressure())) {
      clampPressure();
      next.velocity = std::move(predicted);
      subtractPressureGradient();
      stopAtWalls();
    }
    const double dt = plan.dt;
    std::vector<Vec2> xsph;
    if (def.scheme.xsph.epsilon > 0.0)
      xsph = xsphCorrection(geometry, def.scheme.xsph.epsilon, next.velocity, next.mass,
                            next.density, next.kind);
    for (std::size_t i = 0; i < next.size(); ++i) {
      if (next.kind[i] != Kind::Fluid)
        continue;
      const Vec2 advection = xsph.empty() ? next.velocity[i] : Vec2(next.velocity[i] + xsph[i]);
      next.position[i] = def.periodic.wrap(start_position[i] + dt * advection);
    }
  }

  /// v -= dt/rho G p at fluid particles.
  void subtractPressureGradient() {
    std::vector<Vec2> grad = pressureGradientOf(next.pressure);
    for (std::size_t i = 0; i < next.size(); ++i)
      if (next.kind[i] == Kind::Fluid)
        next.velocity[i] -= plan.dt / next.density[i] * grad[i];
    if (def.scheme.ppe.wall_extrapolation == WallExtrapolation::FluidGradient)
      pending_pressure_gradient = std::move(grad); // the next step's wall rows, if it commits
  }

  /// The step's pressure gradient G p of a pressure field (per particle).
  std::vector<Vec2> pressureGradientOf(std::span<const double> pressure) const {
    return pressureGradient(geometry, sph2_needed ? &sph2 : nullptr, def.scheme.pressure_gradient,
                            def.scheme.gradient_kernel, pressure, next.mass, next.density,
                            compatible.K);
  }

  /// The quadratic and quartic projections' further solves. With Q = dt/rho G A^-1 (rho/dt) D
  /// (the homogeneous part of one solve and its gradient: gravity, wall and density terms were
  /// the first solve's) and z_0 = P v* the projected velocity, z_k = Q z_{k-1}: each solve
  /// A p_k = -(rho0/dt) D z_k with the same matrix and homogeneous wall, dummy and surface rows
  /// gives z_{k+1} = dt/rho G p_k, and p becomes p - p_0 - ... - p_{m-2}, so that
  /// v* - dt/rho G p = z_0 + ... + z_{m-1} = (I + Q + ... + Q^{m-1}) P v* = (I - Q^m) v*
  /// (m = 2 quadratic, 4 quartic). False when p_0 = 0 already meets the first solve's
  /// accuracy (p unchanged); the chain stops where a p_k does.
  bool subtractResidualPressures() {
    const int further = def.scheme.ppe.projection == ProjectionForm::Quartic ? 3 : 1;
    std::vector<Vec2> z = next.velocity;
    bool changed = false;
    for (int k = 0; k < further; ++k) {
      std::vector<double> p;
      if (!residualPressure(z, p))
        break;
      for (std::size_t i = 0; i < next.size(); ++i)
        next.pressure[i] -= p[i];
      changed = true;
      if (k + 1 == further)
        break;
      const std::vector<Vec2> grad = pressureGradientOf(p); // z_{k+1}: a correction, walls 0
      for (std::size_t i = 0; i < next.size(); ++i)
        z[i] = next.kind[i] == Kind::Fluid ? Vec2(plan.dt / next.density[i] * grad[i])
                                           : Vec2::Zero();
    }
    return changed;
  }

  /// p with A p = -(rho0/dt) D z on homogeneous rows; false when p = 0 already meets the
  /// first solve's accuracy, tolerance |b_1| (not relative to this right-hand side: on still
  /// water at rest it is round-off, and 0 is already accurate).
  bool residualPressure(const std::vector<Vec2>& z, std::vector<double>& p) {
    const std::vector<double> div = velocityDivergence(geometry, def.scheme, z, divergenceInputs());
    Eigen::VectorXd b = Eigen::VectorXd::Zero(ppe.A.rows());
    for (std::size_t r = 0; r < ppe.particle_of.size(); ++r) {
      const std::uint32_t i = ppe.particle_of[r];
      if (next.kind[i] == Kind::Fluid && !ppe.surface_row[r])
        b[static_cast<Eigen::Index>(r)] = -def.physics.density / plan.dt * div[i];
    }
    if (ppe.pinned) // as regulariseConstantMode made the first right-hand side: consistent
      b.array() -= b.mean();
    const double tolerance = def.scheme.solver.tolerance;
    const double relative = tolerance * ppe.b.norm() / b.norm();
    if (!(relative < 1.0))
      return false;
    Eigen::VectorXd x = Eigen::VectorXd::Zero(b.size());
    solver->setTolerance(std::max(tolerance, relative));
    const SolveReport report = solver->solve(b, x); // the factorisation of the first solve
    solver->setTolerance(tolerance);
    diag.ppe_iterations += report.iterations;
    diag.ppe_retries += report.retries;
    diag.ppe_converged = diag.ppe_converged && report.converged;
    failUnlessConverged(report, " (" + name(def.scheme.ppe.projection) +
                                    " projection's further solve)");
    p.assign(next.size(), 0.0);
    PpeInputs homogeneous = ppeInputs(); // dummies copy their wall, no hydrostatic offset
    homogeneous.gravity.reset();
    scatterPressure(ppe, homogeneous, x, p);
    return true;
  }

  /// Fluid closer than one spacing to the wall layer does not move further towards it. The
  /// PPE keeps the fluid off the walls; this catches the thin surface layers (no PPE rows)
  /// that it leaves too weakly held. A piston is a moving wall: relative to it.
  void stopAtWalls(std::vector<std::pair<std::uint32_t, Vec2>>* removed = nullptr) {
    if (def.tank)
      removeWallApproach(geometry, next.kind, wall_normal, def.dx, next.velocity, next.velocity,
                         removed, def.scheme.ppe.wall_guard_gap);
  }

  /// OPS on the geometry at r* (the positions moved by dt^2 |grad p| / rho since).
  void shiftParticles() {
    if (!def.scheme.shifting.enabled)
      return;
    PhaseTimer t(diag.seconds.shift);
    isph2::shiftParticles(geometry, def.scheme.shifting, def.dx, plan.dt, w_dx, next.kind,
                          next.free_surface,
                          def.tank ? std::span<const Vec2>(wall_normal) : std::span<const Vec2>(),
                          next.position, next.velocity, next.pressure);
    for (Vec2& r : next.position)
      r = def.periodic.wrap(r);
  }

  /// The change of total energy since the last account (since beginStep for the first).
  void account(double& change) {
    PhaseTimer t(diag.seconds.diagnostics);
    const Energies e = energies(next, def.physics.gravity);
    change = e.kinetic + e.potential - (budget_mark.kinetic + budget_mark.potential);
    budget_mark = e;
  }

  void recordDiagnostics() {
    PhaseTimer t(diag.seconds.diagnostics);
    next.time = plan.end_time;
    next.step = state.step + 1;
    next.dt = plan.natural; // what the next step grows from (time_step.hpp)
    diag.step = next.step;
    diag.time = next.time;
    diag.dt = plan.dt;
    const Energies& e = budget_mark; // step() accounted the shift last: these are next's
    diag.kinetic_energy = e.kinetic;
    diag.potential_energy = e.potential;
    diag.total_energy = e.kinetic + e.potential;
    diag.max_speed = e.max_speed;
    checkStep(def, next, diag, e, previousSurfaceCount(state));
  }

  // --- helpers ----------------------------------------------------------------------------
  /// The velocity field whose divergence drives the PPE. Walls take their own velocity plus
  /// dt g: the wall rows already hold the weight of the water (dp/dn = rho g . n), so fluid
  /// at rest on a wall sees no divergence there, while fluid moving into or away from a
  /// wall does.
  std::vector<Vec2> divergenceVelocity() const {
    std::vector<Vec2> v = next.velocity;
    if (def.physics.gravity)
      for (std::size_t i = 0; i < v.size(); ++i)
        if (next.kind[i] != Kind::Fluid)
          v[i] += plan.dt * *def.physics.gravity;
    return v;
  }

  DivergenceInputs divergenceInputs() const {
    return {next.kind, mirror, next.free_surface, near_surface_det, compatible.K};
  }

  /// Source of lap p = s: rho0/dt div v* (+ alpha (rho_ref - rho*) / dt^2, compression only
  /// near the surface).
  std::vector<double> pressureSource() const {
    const std::vector<Vec2> v = divergenceVelocity();
    std::vector<double> div = velocityDivergence(geometry, def.scheme, v, divergenceInputs());
    const std::vector<double> density = densitySource();
    for (std::size_t i = 0; i < div.size(); ++i)
      div[i] = div[i] * def.physics.density / plan.dt + (density.empty() ? 0.0 : density[i]);
    return div;
  }

  /// alpha (rho_ref - rho*) / dt^2 per particle, or empty when alpha = 0. Near a free surface
  /// (det L <= near_surface_det) only compression counts: there the kernel sum is short of
  /// rho_ref by construction (missing neighbours), and acting on that deficit would pull the
  /// surface layers inwards.
  std::vector<double> densitySource() const {
    const double dt = plan.dt, alpha = def.scheme.ppe.alpha;
    if (!(alpha > 0.0))
      return {};
    std::vector<double> s = summationDensity(next.mass);
    for (std::size_t i = 0; i < s.size(); ++i) {
      double deviation = rho_ref - s[i];
      if (geometry.det_L[i] <= near_surface_det)
        deviation = std::min(0.0, deviation);
      s[i] = alpha * deviation / (dt * dt);
    }
    return s;
  }

  /// rho_i = m_i w(0) + sum_j m_j w_ij on the current geometry.
  std::vector<double> summationDensity(std::span<const double> mass) const {
    const double w0 = std::visit([](const auto& k) { return k.w(0.0); }, kernel);
    std::vector<double> rho(geometry.particleCount());
    const auto n = static_cast<std::ptrdiff_t>(rho.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      double sum = mass[i] * w0;
      for (std::size_t k = geometry.neighbours.offsets[i]; k < geometry.neighbours.offsets[i + 1];
           ++k)
        sum += mass[geometry.neighbours.indices[k]] * geometry.w_ij[k];
      rho[i] = sum;
    }
    return rho;
  }

  /// The summation density of a fully supported particle on the case's lattice (spacing dx,
  /// mass rho0 dx^2): the reference of the density-invariance term, so that a lattice is at
  /// rest. Taken from the lattice, not from the particles at t = 0: with a disordered start
  /// their largest kernel sum is an outlier (+26 % over the lattice's at +-0.25 dx in the
  /// hydrostatic tank; their interior mean is +2.4 %), every other particle then read as
  /// expanded, and that tank's water sank 6 cm in 0.3 s (I-SPH(2), alpha 0.01, shifting).
  double referenceDensity() const {
    if (def.scheme.ppe.alpha <= 0.0)
      return def.physics.density;
    const double dx = def.dx, support = kernelSupport(kernel);
    const int reach = static_cast<int>(std::ceil(support / dx));
    double sum = 0.0;
    for (int a = -reach; a <= reach; ++a)
      for (int b = -reach; b <= reach; ++b) {
        const double r = dx * std::hypot(a, b);
        if (r < support)
          sum += std::visit([r](const auto& k) { return k.w(r); }, kernel);
      }
    return def.physics.density * dx * dx * sum;
  }

  /// The phases of step() up to the assembled PPE, then the solve and correction only to
  /// record the wall guard's removals; `state` is untouched.
  FrozenProjection freeze() {
    beginStep();
    predictVelocity();
    advect();
    updateNeighbours(next.position);
    detectFreeSurface();
    assemblePressure();
    FrozenProjection f{def,    next,        geometry,         sph2, sph2_needed,  ppe,
                       mirror, wall_normal, near_surface_det, {},   compatible.K, composite};
    f.def.time.dt = plan.dt; // the probe's one dt is this step's
    solvePressure();
    correctVelocity(&f.guard);
    return f;
  }

  const StepDiagnostics& step() {
    beginStep();
    predictVelocity();
    account(diag.energy_change.forces);
    advect();
    account(diag.energy_change.advection);
    updateNeighbours(next.position);
    detectFreeSurface();
    assemblePressure();
    solvePressure();
    correctVelocity();
    account(diag.energy_change.pressure);
    shiftParticles();
    account(diag.energy_change.shift);
    recordDiagnostics();
    std::swap(state, next); // commit only a step that passed every check
    last_pressure_gradient.swap(pending_pressure_gradient);
    return diag;
  }
};

Simulation::Simulation(const CaseDefinition& definition, ParticleSet initial)
    : impl_(std::make_unique<Impl>(definition, std::move(initial), std::nullopt)) {}
Simulation::Simulation(const CaseDefinition& definition, ParticleSet state,
                       double reference_density)
    : impl_(std::make_unique<Impl>(definition, std::move(state), reference_density)) {}
Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

const StepDiagnostics& Simulation::step() {
  return impl_->step();
}
FrozenProjection Simulation::freezeProjection() {
  return impl_->freeze();
}
const ParticleSet& Simulation::state() const {
  return impl_->state;
}
const StepDiagnostics& Simulation::diagnostics() const {
  return impl_->diag;
}
const CaseDefinition& Simulation::definition() const {
  return impl_->def;
}
double Simulation::referenceDensity() const {
  return impl_->rho_ref;
}

} // namespace isph2
