#include "solver/projection_probe.hpp"

#include "physics/momentum.hpp"
#include "solver/projection_parts.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/UmfPackSupport>
#include <Spectra/GenEigsSolver.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace isph2 {

struct ProjectionProbe::Factor {
  Eigen::SparseMatrix<double> A; // column-major copy for UMFPACK
  Eigen::UmfPackLU<Eigen::SparseMatrix<double>> lu;
};

ProjectionProbe::ProjectionProbe(FrozenProjection frozen)
    : f_(std::move(frozen)), factor_(std::make_unique<Factor>()) {
  for (std::size_t i = 0; i < f_.state.size(); ++i)
    if (f_.state.kind[i] == Kind::Fluid)
      fluid_.push_back(static_cast<std::uint32_t>(i));
  composite_ = f_.def.scheme.ppe.laplacian == PpeLaplacian::Composite;
  exact_ = f_.def.scheme.ppe.laplacian == PpeLaplacian::Exact;
  if (composite_ || exact_)
    factor_->A = f_.composite.A;
  else
    factor_->A = f_.ppe.A;
  factor_->lu.compute(factor_->A);
  if (factor_->lu.info() != Eigen::Success)
    throw std::runtime_error("projection probe: the PPE matrix could not be factorised");
}
ProjectionProbe::~ProjectionProbe() = default;
ProjectionProbe::ProjectionProbe(ProjectionProbe&&) noexcept = default;

Eigen::VectorXd ProjectionProbe::gather(const std::vector<Vec2>& field) const {
  Eigen::VectorXd v(static_cast<Eigen::Index>(dimension()));
  for (std::size_t a = 0; a < fluid_.size(); ++a) {
    v[2 * a] = field[fluid_[a]].x();
    v[2 * a + 1] = field[fluid_[a]].y();
  }
  return v;
}

namespace {

/// Per-particle velocities from fluid unknowns: other particles at rest.
std::vector<Vec2> scatterVelocity(const ProjectionProbe& probe, const Eigen::VectorXd& v) {
  std::vector<Vec2> out(probe.frozen().state.size(), Vec2::Zero());
  const auto& fluid = probe.fluidParticles();
  for (std::size_t a = 0; a < fluid.size(); ++a)
    out[fluid[a]] = Vec2(v[2 * a], v[2 * a + 1]);
  return out;
}

} // namespace

Eigen::VectorXd ProjectionProbe::divergence(const Eigen::VectorXd& v) const {
  if (composite_) { // G_T^T W v: the exact adjoint of G, per unknown (divided by its volume)
    return f_.composite.GT.transpose() * volumeWeighted(v);
  }
  const std::vector<Vec2> field = scatterVelocity(*this, v);
  const std::vector<double> div = velocityDivergence(
      f_.geometry, f_.def.scheme, field,
      {f_.state.kind, f_.mirror, f_.state.free_surface, f_.near_surface_det, f_.compatible_kernel});
  Eigen::VectorXd out = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(f_.ppe.particle_of.size()));
  for (std::size_t r = 0; r < f_.ppe.particle_of.size(); ++r)
    if (f_.state.kind[f_.ppe.particle_of[r]] == Kind::Fluid && !f_.ppe.surface_row[r])
      out[static_cast<Eigen::Index>(r)] = div[f_.ppe.particle_of[r]];
  return out;
}

void ProjectionProbe::apply(const Eigen::VectorXd& v, Eigen::VectorXd& out) const {
  const ProjectionForm form = f_.def.scheme.ppe.projection;
  if (form == ProjectionForm::Single) {
    applyOnce(v, out);
    return;
  }
  // I - (I - P)^m, the guard in each P: 2 P - P^2 for the quadratic form (m = 2), m = 4 quartic.
  const int power = form == ProjectionForm::Quartic ? 4 : 2;
  Eigen::VectorXd q = v, pq;
  for (int k = 0; k < power; ++k) {
    applyOnce(q, pq);
    q -= pq;
  }
  out = v - q;
}

void ProjectionProbe::applyOnce(const Eigen::VectorXd& v, Eigen::VectorXd& out) const {
  const double rho0 = f_.def.physics.density, dt = f_.def.time.dt;
  if (composite_) { // v - dt/rho G_T A^-1 G_T^T W (rho/dt) v, then the guard
    const Eigen::VectorXd x =
        factor_->lu.solve(Eigen::VectorXd(f_.composite.GT.transpose() * volumeWeighted(v)));
    out = guarded(scatterVelocity(*this, v - f_.composite.GT * x));
    return;
  }
  if (exact_) { // -rho0 D G T x = -(rho0/dt) D v on the unknowns, v - dt/rho G T x
    const Eigen::VectorXd div = divergence(v);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(f_.composite.A.rows());
    for (std::size_t r = 0; r < f_.ppe.particle_of.size(); ++r) {
      const std::int64_t u = f_.composite.unknown_of[f_.ppe.particle_of[r]];
      if (u >= 0)
        b[u] = -(rho0 / dt) * div[static_cast<Eigen::Index>(r)];
    }
    const Eigen::VectorXd grad = f_.composite.GT * factor_->lu.solve(b);
    std::vector<Vec2> w = scatterVelocity(*this, v);
    for (std::size_t a = 0; a < fluid_.size(); ++a)
      w[fluid_[a]] -= dt / f_.state.density[fluid_[a]] * Vec2(grad[2 * a], grad[2 * a + 1]);
    out = guarded(std::move(w));
    return;
  }
  // b = -(rho0/dt) D v on fluid rows; wall rows are homogeneous (their gravity and piston
  // terms do not depend on the fluid's velocity).
  const Eigen::VectorXd b = -(rho0 / dt) * divergence(v);
  const Eigen::VectorXd x = factor_->lu.solve(b);
  std::vector<double> p(f_.state.size(), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (f_.ppe.role[i] == PpeRole::Unknown)
      p[i] = x[f_.ppe.row_of[i]];
  if (f_.ppe.pinned) // the step removes the mean of a pinned system's solution
    for (std::size_t i = 0; i < p.size(); ++i)
      if (f_.ppe.role[i] == PpeRole::Unknown)
        p[i] -= x.mean();
  for (std::size_t j = 0; j < p.size(); ++j)
    if (f_.ppe.role[j] == PpeRole::Mirrored)
      p[j] = p[static_cast<std::size_t>(f_.mirror[j])];
  const std::vector<Vec2> grad = pressureGradient(
      f_.geometry, f_.sph2_needed ? &f_.sph2 : nullptr, f_.def.scheme.pressure_gradient,
      f_.def.scheme.gradient_kernel, p, f_.state.mass, f_.state.density, f_.compatible_kernel);
  std::vector<Vec2> w = scatterVelocity(*this, v);
  for (std::uint32_t i : fluid_)
    w[i] -= dt / f_.state.density[i] * grad[i];
  out = guarded(std::move(w));
}

Eigen::VectorXd ProjectionProbe::volumeWeighted(const Eigen::VectorXd& v) const {
  Eigen::VectorXd Wv(v.size());
  for (std::size_t a = 0; a < fluid_.size(); ++a) {
    const auto k = 2 * static_cast<Eigen::Index>(a);
    Wv.segment<2>(k) = f_.geometry.volume[fluid_[a]] * v.segment<2>(k);
  }
  return Wv;
}

Eigen::VectorXd ProjectionProbe::guarded(std::vector<Vec2> w) const {
  for (const auto& [i, n] : f_.guard)
    w[i] -= w[i].dot(n) * n;
  return gather(w);
}

ModeLocation locateMode(const ProjectionProbe& probe, const Eigen::VectorXcd& mode) {
  const FrozenProjection& f = probe.frozen();
  const auto& fluid = probe.fluidParticles();
  const double near = 1.5 * f.def.dx;
  ModeLocation loc;
  double total = 0.0, peak = -1.0;
  for (std::size_t a = 0; a < fluid.size(); ++a) {
    const std::uint32_t i = fluid[a];
    const double e = std::norm(mode[2 * a]) + std::norm(mode[2 * a + 1]);
    total += e;
    if (e > peak) {
      peak = e;
      loc.peak = i;
    }
    bool by_wall = false;
    for (std::size_t k = f.geometry.neighbours.offsets[i]; k < f.geometry.neighbours.offsets[i + 1];
         ++k) {
      const Kind kj = f.state.kind[f.geometry.neighbours.indices[k]];
      by_wall =
          by_wall || ((kj == Kind::Wall || kj == Kind::Piston) && f.geometry.r_ij[k].norm() < near);
    }
    const double d = f.geometry.det_L[i];
    if (f.state.free_surface[i])
      loc.surface += e;
    else if (d > 0.6 && d <= 0.8)
      loc.det_band += e;
    else if (by_wall)
      loc.near_wall += e;
    else
      loc.interior += e;
  }
  if (total > 0) {
    loc.surface /= total;
    loc.det_band /= total;
    loc.near_wall /= total;
    loc.interior /= total;
  }
  return loc;
}

namespace {

/// P (or P - I) as Spectra's matrix operation.
struct SpectraOp {
  using Scalar = double;
  const ProjectionProbe& probe;
  double shift; // y = P x - shift x
  Eigen::Index rows() const { return static_cast<Eigen::Index>(probe.dimension()); }
  Eigen::Index cols() const { return rows(); }
  void perform_op(const double* x_in, double* y_out) const {
    const Eigen::Map<const Eigen::VectorXd> x(x_in, rows());
    Eigen::VectorXd y;
    probe.apply(x, y);
    Eigen::Map<Eigen::VectorXd>(y_out, rows()) = y - shift * x;
  }
};

void sortByModulus(SpectrumReport& r, int modes) {
  std::vector<std::size_t> order(r.leading.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::abs(r.leading[a]) > std::abs(r.leading[b]);
  });
  SpectrumReport s = r;
  s.leading.clear();
  s.modes.clear();
  for (std::size_t k = 0; k < order.size() && static_cast<int>(k) < modes; ++k) {
    s.leading.push_back(r.leading[order[k]]);
    s.modes.push_back(r.modes[order[k]]);
  }
  r = std::move(s);
}

/// All eigenvalues of P from its dense matrix (no eigenvectors: they cost several times
/// more; the leading modes come from Arnoldi), and |P|_2 by power iteration on P^T P.
void denseSpectrum(const ProjectionProbe& probe, SpectrumReport& r) {
  const auto n = static_cast<Eigen::Index>(probe.dimension());
  Eigen::MatrixXd P(n, n);
  Eigen::VectorXd e = Eigen::VectorXd::Zero(n), column;
  for (Eigen::Index c = 0; c < n; ++c) {
    e[c] = 1.0;
    probe.apply(e, column);
    P.col(c) = column;
    e[c] = 0.0;
  }
  Eigen::VectorXd x = Eigen::VectorXd::Ones(n).normalized();
  double sigma2 = 0.0;
  for (int it = 0; it < 500; ++it) {
    const Eigen::VectorXd y = P.transpose() * (P * x);
    const double s = y.norm();
    const bool settled = std::abs(s - sigma2) <= 1e-10 * s;
    sigma2 = s;
    x = y / s;
    if (settled)
      break;
  }
  r.norm2 = std::sqrt(sigma2);
  const Eigen::EigenSolver<Eigen::MatrixXd> eig(P, false);
  if (eig.info() != Eigen::Success)
    throw std::runtime_error("projection probe: the dense eigen-decomposition failed");
  r.method = "dense + arnoldi";
  r.above_one = 0;
  for (Eigen::Index k = 0; k < n; ++k) {
    const double m = std::abs(eig.eigenvalues()[k]);
    r.radius = std::max(r.radius, m);
    r.above_one += m > 1.0 + 1e-6;
  }
}

void arnoldi(const ProjectionProbe& probe, double shift, Spectra::SortRule rule, int nev,
             SpectrumReport& r) {
  SpectraOp op{probe, shift};
  const auto n = op.rows();
  const Eigen::Index ncv = std::min<Eigen::Index>(n, std::max(4 * nev + 1, 40));
  Spectra::GenEigsSolver<SpectraOp> eigs(op, nev, ncv);
  eigs.init();
  eigs.compute(rule, 3000, 1e-10);
  // Not converged: a dense cluster of eigenvalues at the searched end (the quartic
  // projection's 1 - mu^4 near 1); what converged is still reported.
  r.unconverged += eigs.info() != Spectra::CompInfo::Successful;
  const Eigen::VectorXcd values = eigs.eigenvalues();
  const Eigen::MatrixXcd vectors = eigs.eigenvectors();
  for (Eigen::Index k = 0; k < values.size(); ++k) {
    const std::complex<double> lambda = values[k] + shift;
    r.radius = std::max(r.radius, std::abs(lambda));
    r.above_one += std::abs(lambda) > 1.0 + 1e-6;
    r.leading.push_back(lambda);
    r.modes.push_back(vectors.col(k));
  }
}

} // namespace

SpectrumReport projectionSpectrum(const ProjectionProbe& probe, int modes,
                                  std::size_t dense_limit) {
  if (probe.dimension() == 0)
    throw std::runtime_error("projection probe: the case has no fluid particle");
  SpectrumReport r;
  if (modes == 0 && probe.dimension() <= dense_limit) { // the radius and count alone
    denseSpectrum(probe, r);
    return r;
  }
  r.method = "arnoldi";
  const int nev = std::max(modes, 4);
  arnoldi(probe, 1.0, Spectra::SortRule::LargestReal, nev, r); // growth hidden near 1
  arnoldi(probe, 0.0, Spectra::SortRule::LargestMagn, nev, r); // large |lambda| anywhere
  sortByModulus(r, modes);
  if (probe.dimension() <= dense_limit)
    denseSpectrum(probe, r); // every eigenvalue: the exact radius and count
  return r;
}

ProjectionQuality projectionQuality(const ProjectionProbe& probe, unsigned seed) {
  const auto n = static_cast<Eigen::Index>(probe.dimension());
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  Eigen::VectorXd v(n);
  for (Eigen::Index k = 0; k < n; ++k)
    v[k] = normal(rng);
  Eigen::VectorXd Pv, PPv;
  probe.apply(v, Pv);
  probe.apply(Pv, PPv);
  ProjectionQuality q;
  const auto ratio = [](double a, double b) { return b > 0 ? a / b : 0.0; };
  q.idempotence = ratio((PPv - Pv).norm(), Pv.norm());
  q.divergence_left = ratio(probe.divergence(Pv).norm(), probe.divergence(v).norm());
  q.divergence_left2 = ratio(probe.divergence(PPv).norm(), probe.divergence(Pv).norm());
  const FrozenProjection& f = probe.frozen();
  Vec2 centroid = Vec2::Zero();
  for (std::uint32_t i : probe.fluidParticles())
    centroid += f.state.position[i];
  centroid /= std::max<double>(1.0, static_cast<double>(probe.fluidParticles().size()));
  std::vector<Vec2> uniform(f.state.size(), Vec2(0.6, 0.8)), rotation(f.state.size());
  for (std::size_t i = 0; i < f.state.size(); ++i) {
    const Vec2 r = f.state.position[i] - centroid;
    rotation[i] = Vec2(-r.y(), r.x());
  }
  for (const auto& [field, out] :
       {std::pair{&uniform, &q.uniform_change}, std::pair{&rotation, &q.rotation_change}}) {
    const Eigen::VectorXd u = probe.gather(*field);
    Eigen::VectorXd Pu;
    probe.apply(u, Pu);
    *out = ratio((Pu - u).norm(), u.norm());
  }
  return q;
}

} // namespace isph2
