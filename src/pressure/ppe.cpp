#include "pressure/ppe.hpp"

#include <algorithm>
#include <stdexcept>

namespace isph2 {
namespace {

/// Hydrostatic offset of a dummy particle j relative to its wall particle w.
double hydrostaticOffset(const PpeInputs& in, std::size_t j, std::size_t w) {
  return in.gravity ? in.density * in.gravity->dot(in.position[j] - in.position[w]) : 0.0;
}

/// (rho0 / dt) max(0, (v_f - dt g - v_w) . n) (r_w - r_f) . n for fluid f near wall w.
double approachPressure(const PpeInputs& in, std::size_t w, std::size_t f, const Vec2& r_wf_to_f) {
  const Vec2& n = in.wall_normal[w];
  Vec2 relative = in.velocity[f] - in.velocity[w];
  if (in.gravity)
    relative -= in.dt * *in.gravity;
  const double approach = relative.dot(n);
  const double depth = -r_wf_to_f.dot(n); // (r_w - r_f) . n
  return approach > 0.0 && depth > 0.0 ? in.density / in.dt * approach * depth : 0.0;
}

void assignRoles(const Geometry& g, const PpeInputs& in, PpeSystem& s) {
  const std::size_t n = g.particleCount();
  s.role.assign(n, PpeRole::Dirichlet);
  s.row_of.assign(n, -1);
  s.particle_of.clear();
  bool any_dirichlet = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (in.kind[i] == Kind::Dummy) {
      s.role[i] = PpeRole::Mirrored;
      continue;
    }
    bool unknown = in.kind[i] == Kind::Fluid && !in.free_surface[i];
    if (in.kind[i] == Kind::Wall || in.kind[i] == Kind::Piston) {
      // A wall particle with no fluid in its support has nothing to push: p = 0.
      for (std::uint32_t j : g.neighbours.row(i))
        unknown = unknown || in.kind[j] == Kind::Fluid;
    }
    if (unknown) {
      s.role[i] = PpeRole::Unknown;
      s.row_of[i] = static_cast<std::int64_t>(s.particle_of.size());
      s.particle_of.push_back(static_cast<std::uint32_t>(i));
    } else {
      any_dirichlet = true;
    }
  }
  s.pinned = !any_dirichlet && !s.particle_of.empty();
}

} // namespace

namespace {

using Triplets = std::vector<Eigen::Triplet<double, int>>;

/// -lap p_i = -source_i with lap p_i = sum_j c_ij (p_j - p_i); dummies map to their wall.
void fluidRow(const Geometry& g, const PpeStencil& stencil, const PpeInputs& in,
              const PpeSystem& s, std::size_t i, double source, int row, Triplets& triplets,
              double& rhs) {
  double diagonal = 0.0;
  rhs = -source;
  for (std::size_t k = g.neighbours.offsets[i]; k < g.neighbours.offsets[i + 1]; ++k) {
    const std::size_t j = g.neighbours.indices[k];
    const double c = stencil.c[k];
    diagonal += c;
    std::size_t target = j;
    if (s.role[j] == PpeRole::Mirrored) {
      const std::int64_t w = in.mirror[j];
      if (w < 0)
        throw std::logic_error("assemblePpe: dummy particle " + std::to_string(j) +
                               " has no wall particle");
      rhs += c * hydrostaticOffset(in, j, static_cast<std::size_t>(w));
      target = static_cast<std::size_t>(w);
    }
    if (s.role[target] == PpeRole::Unknown)
      triplets.emplace_back(row, static_cast<int>(s.row_of[target]), -c);
  }
  triplets.emplace_back(row, row, diagonal);
}

/// p_w - sum_f a_wf p_f = sum_f a_wf rho0 g . (r_w - r_f), a_wf = w_wf / sum_f w_wf.
void wallRow(const Geometry& g, const PpeInputs& in, const PpeSystem& s, std::size_t i, int row,
             Triplets& triplets, double& rhs) {
  double weight = 0.0;
  for (std::size_t k = g.neighbours.offsets[i]; k < g.neighbours.offsets[i + 1]; ++k)
    if (in.kind[g.neighbours.indices[k]] == Kind::Fluid)
      weight += g.w_ij[k];
  rhs = 0.0;
  triplets.emplace_back(row, row, 1.0);
  if (!(weight > 0.0))
    return; // fluid only at the edge of the support: p = 0
  double approach = 0.0;
  const Vec2 acceleration = in.previous_velocity.empty() || in.velocity.empty()
                                ? Vec2::Zero()
                                : Vec2((in.velocity[i] - in.previous_velocity[i]) / in.dt);
  for (std::size_t k = g.neighbours.offsets[i]; k < g.neighbours.offsets[i + 1]; ++k) {
    const std::size_t f = g.neighbours.indices[k];
    if (in.kind[f] != Kind::Fluid)
      continue;
    const double a = g.w_ij[k] / weight;
    if (in.gravity)
      rhs -= a * in.density * in.gravity->dot(g.r_ij[k]); // r_ij = r_f - r_w
    rhs += a * in.density * acceleration.dot(g.r_ij[k]);
    // Interior fluid rows see the wall through the divergence of v*; free-surface fluid has
    // no PPE row, so its approach is stopped here.
    if (!in.velocity.empty() && !in.wall_normal.empty() && in.free_surface[f])
      approach += a * approachPressure(in, i, f, g.r_ij[k]);
    if (s.role[f] == PpeRole::Unknown)
      triplets.emplace_back(row, static_cast<int>(s.row_of[f]), -a);
  }
  rhs += approach;
}

/// With no Dirichlet condition anywhere (periodic box) the pressure is defined up to a
/// constant and A is singular. Pinning one particle would dump the source's incompatibility
/// onto that particle. Instead the source is made compatible (zero mean) and the diagonal is
/// shifted by 1e-6 of its mean: the smallest non-zero eigenvalue of A is about
/// (2 pi dx / L)^2 of the diagonal (1e-2 for 50 particles across), so the other modes change
/// by about 1e-4 relative, while the constant mode, which takes up what is left of the
/// source's incompatibility, stays bounded; scatterPressure removes it (zero mean).
void regulariseNullSpace(PpeSystem& s) {
  if (s.b.size() == 0)
    return;
  s.b.array() -= s.b.mean();
  const double shift = 1e-6 * s.A.diagonal().cwiseAbs().mean();
  for (Eigen::Index r = 0; r < s.A.rows(); ++r)
    s.A.coeffRef(r, r) += shift;
}

} // namespace

void assemblePpe(const Geometry& g, const PpeStencil& stencil, const PpeInputs& in,
                 std::span<const double> source, PpeSystem& s) {
  if (source.size() != g.particleCount() || in.kind.size() != g.particleCount())
    throw std::invalid_argument("assemblePpe: arrays do not match the particle count");
  assignRoles(g, in, s);
  const auto rows = static_cast<Eigen::Index>(s.particle_of.size());
  s.b.resize(rows);
  Triplets triplets;
  triplets.reserve(g.neighbours.pairCount() + static_cast<std::size_t>(rows));
  for (Eigen::Index r = 0; r < rows; ++r) {
    const std::size_t i = s.particle_of[static_cast<std::size_t>(r)];
    const int row = static_cast<int>(r);
    if (in.kind[i] == Kind::Fluid) {
      fluidRow(g, stencil, in, s, i, source[i], row, triplets, s.b[r]);
    } else {
      wallRow(g, in, s, i, row, triplets, s.b[r]);
    }
  }
  s.A.resize(rows, rows);
  s.A.setFromTriplets(triplets.begin(), triplets.end()); // duplicates are summed
  if (s.pinned)
    regulariseNullSpace(s);
}

void scatterPressure(const PpeSystem& s, const PpeInputs& in, const Eigen::VectorXd& x,
                     std::span<double> pressure) {
  double mean = 0.0;
  if (s.pinned && x.size() > 0)
    mean = x.mean();
  for (std::size_t i = 0; i < pressure.size(); ++i)
    if (s.role[i] == PpeRole::Unknown)
      pressure[i] = x[s.row_of[i]] - mean;
    else if (s.role[i] == PpeRole::Dirichlet)
      pressure[i] = 0.0;
  for (std::size_t j = 0; j < pressure.size(); ++j)
    if (s.role[j] == PpeRole::Mirrored) {
      const auto w = static_cast<std::size_t>(in.mirror[j]);
      pressure[j] = pressure[w] + hydrostaticOffset(in, j, w);
    }
}

Eigen::VectorXd gatherPressure(const PpeSystem& s, std::span<const double> pressure) {
  Eigen::VectorXd x(static_cast<Eigen::Index>(s.particle_of.size()));
  for (std::size_t r = 0; r < s.particle_of.size(); ++r)
    x[static_cast<Eigen::Index>(r)] = pressure[s.particle_of[r]];
  return x;
}

} // namespace isph2
