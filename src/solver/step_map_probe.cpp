#include "solver/step_map_probe.hpp"

#include "solver/simulation.hpp"

#include <Spectra/GenEigsSolver.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace isph2 {
namespace {

/// One full step from `state` with the perturbation x (4 per fluid particle: dr_x/dt,
/// dr_y/dt, dv_x, dv_y) scaled by eps added; returns the next state's fluid part in the same
/// layout.
class StepMap {
public:
  StepMap(const CaseDefinition& def, const ParticleSet& state, double rho_ref)
      : def_(def), state_(state), rho_ref_(rho_ref) {
    for (std::size_t i = 0; i < state.size(); ++i)
      if (state.kind[i] == Kind::Fluid)
        fluid_.push_back(static_cast<std::uint32_t>(i));
    base_next_ = next(Eigen::VectorXd::Zero(dimension()), 0.0);
  }
  Eigen::Index dimension() const { return 4 * static_cast<Eigen::Index>(fluid_.size()); }
  const std::vector<std::uint32_t>& fluid() const { return fluid_; }
  int stepsTaken() const { return steps_; }

  Eigen::VectorXd next(const Eigen::VectorXd& x, double eps) {
    ParticleSet p = state_;
    const double dt = def_.time.dt;
    for (std::size_t a = 0; a < fluid_.size(); ++a) {
      const std::uint32_t i = fluid_[a];
      p.position[i] += eps * dt * Vec2(x[4 * a], x[4 * a + 1]);
      p.velocity[i] += eps * Vec2(x[4 * a + 2], x[4 * a + 3]);
    }
    Simulation sim(def_, std::move(p), rho_ref_);
    sim.step();
    ++steps_;
    const ParticleSet& s = sim.state();
    Eigen::VectorXd out(dimension());
    for (std::size_t a = 0; a < fluid_.size(); ++a) {
      const std::uint32_t i = fluid_[a];
      out[4 * a] = s.position[i].x() / dt;
      out[4 * a + 1] = s.position[i].y() / dt;
      out[4 * a + 2] = s.velocity[i].x();
      out[4 * a + 3] = s.velocity[i].y();
    }
    return out;
  }
  /// J x by a forward difference: (next(eps x) - next(0)) / eps.
  Eigen::VectorXd jacobianTimes(const Eigen::VectorXd& x, double eps) {
    // Positions / dt are large numbers (r / dt): subtracting them loses digits, which is
    // why eps is not taken smaller than 1e-8 m/s per component by default.
    return (next(x, eps) - base_next_) / eps;
  }

private:
  const CaseDefinition& def_;
  const ParticleSet& state_;
  double rho_ref_;
  std::vector<std::uint32_t> fluid_;
  Eigen::VectorXd base_next_;
  int steps_ = 0;
};

struct SpectraStepOp {
  using Scalar = double;
  StepMap& map;
  double eps; // the perturbation's norm: size per component times sqrt(dimension)
  Eigen::Index rows() const { return map.dimension(); }
  Eigen::Index cols() const { return rows(); }
  void perform_op(const double* x_in, double* y_out) const {
    const Eigen::Map<const Eigen::VectorXd> x(x_in, rows());
    Eigen::Map<Eigen::VectorXd>(y_out, rows()) = map.jacobianTimes(x, eps);
  }
};

} // namespace

StepMapSpectrum stepMapSpectrum(const CaseDefinition& def, const ParticleSet& state,
                                double reference_density, int nev, double size) {
  StepMap map(def, state, reference_density);
  if (map.dimension() == 0)
    throw std::runtime_error("step map probe: the case has no fluid particle");
  const double eps = size * std::sqrt(static_cast<double>(map.dimension()));
  SpectraStepOp op{map, eps};
  const Eigen::Index ncv = std::min<Eigen::Index>(map.dimension(), std::max(4 * nev + 1, 30));
  Spectra::GenEigsSolver<SpectraStepOp> eigs(op, nev, ncv);
  eigs.init();
  // Each product is a full step: a loose tolerance, since the leading modulus is what is
  // read (to 4-5 digits) and the finite differences carry ~1e-6 relative noise.
  eigs.compute(Spectra::SortRule::LargestMagn, 200, 1e-6);
  const Eigen::VectorXcd values = eigs.eigenvalues();
  const Eigen::MatrixXcd vectors = eigs.eigenvectors();
  StepMapSpectrum out;
  for (Eigen::Index k = 0; k < values.size(); ++k) {
    StepMapMode m;
    m.lambda = values[k];
    for (std::size_t a = 0; a < map.fluid().size(); ++a) {
      m.position_share.push_back(std::norm(vectors(4 * a, k)) + std::norm(vectors(4 * a + 1, k)));
      m.velocity_share.push_back(std::norm(vectors(4 * a + 2, k)) +
                                 std::norm(vectors(4 * a + 3, k)));
    }
    out.modes.push_back(std::move(m));
  }
  std::sort(out.modes.begin(), out.modes.end(), [](const StepMapMode& a, const StepMapMode& b) {
    return std::abs(a.lambda) > std::abs(b.lambda);
  });
  out.steps_taken = map.stepsTaken();
  return out;
}

SurfaceStiffness surfaceStiffness(const CaseDefinition& def, const ParticleSet& state,
                                  double reference_density, double wall_margin, double size) {
  SurfaceStiffness out;
  const double margin2 = (wall_margin * def.dx) * (wall_margin * def.dx);
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (state.kind[i] != Kind::Fluid || !state.free_surface[i])
      continue;
    bool by_wall = false;
    for (std::size_t j = 0; j < state.size() && !by_wall; ++j)
      by_wall = state.kind[j] != Kind::Fluid &&
                (state.position[j] - state.position[i]).squaredNorm() < margin2;
    if (!by_wall)
      out.particles.push_back(static_cast<std::uint32_t>(i));
  }
  std::sort(out.particles.begin(), out.particles.end(), [&](std::uint32_t a, std::uint32_t b) {
    return state.position[a].x() < state.position[b].x();
  });
  const auto n = static_cast<Eigen::Index>(out.particles.size());
  const double dt = def.time.dt;
  auto stepFrom = [&](std::int64_t moved) {
    ParticleSet p = state;
    if (moved >= 0)
      p.position[out.particles[moved]].y() += size;
    Simulation sim(def, std::move(p), reference_density);
    sim.step();
    Eigen::VectorXd v(n);
    for (Eigen::Index a = 0; a < n; ++a)
      v[a] = sim.state().velocity[out.particles[a]].y();
    return v;
  };
  const Eigen::VectorXd base = stepFrom(-1);
  out.accel_per_metre.resize(n, n);
  for (Eigen::Index c = 0; c < n; ++c)
    out.accel_per_metre.col(c) = (stepFrom(c) - base) / (size * dt);
  return out;
}

} // namespace isph2
