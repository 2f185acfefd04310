#include "pressure/ppe.hpp"

#include <algorithm>
#include <cmath>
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

/// The extrapolation row's fit at free-surface particle i: sum_j w_ij D_j^2 over its fluid
/// neighbours, D_j their depth under i's surface line. Below 0.1 dx^2 sum_j w_ij (root-mean-
/// square depth under a third of a spacing) the neighbours lie along the line, a sheet or a
/// drop: they say nothing of the slope, and i keeps p = 0.
double extrapolationDepthMoment(const Geometry& g, const PpeInputs& in, std::size_t i) {
  const SurfacePlane& plane = in.surface_plane[i];
  if (!plane.valid)
    return 0.0;
  double moment = 0.0, weight = 0.0;
  for (std::size_t k = g.neighbours.offsets[i]; k < g.neighbours.offsets[i + 1]; ++k)
    if (in.kind[g.neighbours.indices[k]] == Kind::Fluid) {
      const double depth = plane.height - plane.normal.dot(g.r_ij[k]);
      moment += g.w_ij[k] * depth * depth;
      weight += g.w_ij[k];
    }
  return moment >= 0.1 * in.dx * in.dx * weight ? moment : 0.0;
}

bool extrapolatedSurface(const Geometry& g, const PpeInputs& in, std::size_t i) {
  return !in.surface_plane.empty() && in.kind[i] == Kind::Fluid && in.free_surface[i] &&
         extrapolationDepthMoment(g, in, i) > 0.0;
}

void assignRoles(const Geometry& g, const PpeInputs& in, PpeSystem& s) {
  const std::size_t n = g.particleCount();
  s.role.assign(n, PpeRole::Dirichlet);
  s.row_of.assign(n, -1);
  s.particle_of.clear();
  s.surface_row.clear();
  bool any_dirichlet = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (in.kind[i] == Kind::Dummy) {
      s.role[i] = PpeRole::Mirrored;
      continue;
    }
    const bool extrapolated = extrapolatedSurface(g, in, i);
    bool unknown = (in.kind[i] == Kind::Fluid && !in.free_surface[i]) || extrapolated;
    any_dirichlet = any_dirichlet || extrapolated; // its row fixes the pressure's level
    if (in.kind[i] == Kind::Wall || in.kind[i] == Kind::Piston) {
      // A wall particle with no fluid in its support has nothing to push: p = 0.
      for (std::uint32_t j : g.neighbours.row(i))
        unknown = unknown || in.kind[j] == Kind::Fluid;
    }
    if (unknown) {
      s.role[i] = PpeRole::Unknown;
      s.row_of[i] = static_cast<std::int64_t>(s.particle_of.size());
      s.particle_of.push_back(static_cast<std::uint32_t>(i));
      s.surface_row.push_back(extrapolated ? 1 : 0);
    } else {
      any_dirichlet = true;
    }
  }
  s.pinned = !any_dirichlet && !s.particle_of.empty();
}

} // namespace

namespace {

/// The entries of one matrix row, written into its slots of PpeSystem's scratch arrays in
/// the order the row's terms are summed; merged by column afterwards.
struct RowEntries {
  int* column;
  double* value;
  std::size_t count = 0;
  void add(int col, double v) {
    column[count] = col;
    value[count] = v;
    ++count;
  }
  /// Stable sort by column, then duplicates summed in insertion order: the same sums, in
  /// the same order, as Eigen's setFromTriplets (results do not change by a bit).
  std::size_t merge() {
    for (std::size_t a = 1; a < count; ++a) {
      const int c = column[a];
      const double v = value[a];
      std::size_t b = a;
      for (; b > 0 && column[b - 1] > c; --b) {
        column[b] = column[b - 1];
        value[b] = value[b - 1];
      }
      column[b] = c;
      value[b] = v;
    }
    std::size_t out = 0;
    for (std::size_t a = 0; a < count; ++a) {
      if (out > 0 && column[out - 1] == column[a]) {
        value[out - 1] += value[a];
      } else {
        column[out] = column[a];
        value[out] = value[a];
        ++out;
      }
    }
    return out;
  }
};

/// -lap p_i = -source_i with lap p_i = sum_j c_ij (p_j - p_i); dummies map to their wall.
/// Returns -1, or a dummy neighbour that has no wall particle.
std::int64_t fluidRow(const Geometry& g, const PpeStencil& stencil, const PpeInputs& in,
                      const PpeSystem& s, std::size_t i, double source, int row,
                      RowEntries& entries, double& rhs) {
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
        return static_cast<std::int64_t>(j);
      rhs += c * hydrostaticOffset(in, j, static_cast<std::size_t>(w));
      target = static_cast<std::size_t>(w);
    }
    if (s.role[target] == PpeRole::Unknown)
      entries.add(static_cast<int>(s.row_of[target]), -c);
  }
  entries.add(row, diagonal);
  return -1;
}

/// p_i - H_i sum_j (w_ij D_j / sum_k w_ik D_k^2) p_j = 0 over i's fluid neighbours: the
/// pressure of a field linear across i's surface line that vanishes on it, G = sum w D p /
/// sum w D^2. Scaled by i's Laplacian diagonal (1/dx^2 if it has none) so that the solver's
/// residual weighs it like the other rows.
void surfaceRow(const Geometry& g, const PpeStencil& stencil, const PpeInputs& in,
                const PpeSystem& s, std::size_t i, int row, RowEntries& entries, double& rhs) {
  const SurfacePlane& plane = in.surface_plane[i];
  const double moment = extrapolationDepthMoment(g, in, i);
  double scale = 0.0;
  for (std::size_t k = g.neighbours.offsets[i]; k < g.neighbours.offsets[i + 1]; ++k)
    scale += stencil.c[k];
  if (!(scale > 0.0) || !std::isfinite(scale))
    scale = 1.0 / (in.dx * in.dx);
  rhs = 0.0;
  entries.add(row, scale);
  for (std::size_t k = g.neighbours.offsets[i]; k < g.neighbours.offsets[i + 1]; ++k) {
    const std::size_t j = g.neighbours.indices[k];
    if (in.kind[j] != Kind::Fluid || s.role[j] != PpeRole::Unknown)
      continue; // a Dirichlet neighbour's p = 0 adds nothing
    const double depth = plane.height - plane.normal.dot(g.r_ij[k]);
    entries.add(static_cast<int>(s.row_of[j]), -scale * plane.height * g.w_ij[k] * depth / moment);
  }
}

} // namespace

Vec2 wallExtrapolationGradient(const PpeInputs& in, std::size_t w, std::size_t f,
                               const Vec2& wall_acceleration) {
  Vec2 G = -in.density * wall_acceleration;
  if (in.gravity)
    G += in.density * *in.gravity;
  if (in.fluid_pressure_gradient.empty() || in.extrapolation_normal.empty())
    return G;
  const Vec2& n = in.extrapolation_normal[w];
  const Vec2& fluid = in.fluid_pressure_gradient[f];
  if (!fluid.allFinite())
    return G;
  if (in.gravity) {
    const Vec2 hydrostatic = in.density * *in.gravity;
    if ((fluid - hydrostatic).norm() > in.extrapolation_bound * hydrostatic.norm())
      return G; // an impact, not a wave: the last step's gradient says little about this one
  }
  return G.dot(n) * n + (fluid - fluid.dot(n) * n);
}

namespace {

/// p_w - sum_f a_wf p_f = sum_f a_wf G_wf . (r_w - r_f), a_wf = w_wf / sum_f w_wf, G_wf from
/// wallExtrapolationGradient (rho0 (g - a_w) by default).
void wallRow(const Geometry& g, const PpeInputs& in, const PpeSystem& s, std::size_t i, int row,
             RowEntries& entries, double& rhs) {
  double weight = 0.0;
  for (std::size_t k = g.neighbours.offsets[i]; k < g.neighbours.offsets[i + 1]; ++k)
    if (in.kind[g.neighbours.indices[k]] == Kind::Fluid)
      weight += g.w_ij[k];
  rhs = 0.0;
  entries.add(row, 1.0);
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
    rhs -= a * wallExtrapolationGradient(in, i, f, acceleration).dot(g.r_ij[k]); // r_ij = r_f - r_w
    // Interior fluid rows see the wall through the divergence of v*; free-surface fluid has
    // no PPE row, so its approach is stopped here.
    if (!in.velocity.empty() && !in.wall_normal.empty() && in.free_surface[f])
      approach += a * approachPressure(in, i, f, g.r_ij[k]);
    if (s.role[f] == PpeRole::Unknown)
      entries.add(static_cast<int>(s.row_of[f]), -a);
  }
  rhs += approach;
}

/// Writes the rows (in parallel, each into its own slots: at most one entry per neighbour
/// plus the diagonal) and packs them into A's compressed storage, which is reused from
/// step to step: no triplet list, no sort of the whole matrix, no transposed copy.
void assembleRows(const Geometry& g, const PpeStencil& stencil, const PpeInputs& in,
                  std::span<const double> source, PpeSystem& s) {
  const auto rows = static_cast<std::ptrdiff_t>(s.particle_of.size());
  auto& slot = s.scratch_slot;
  slot.resize(static_cast<std::size_t>(rows) + 1);
  slot[0] = 0;
  for (std::ptrdiff_t r = 0; r < rows; ++r) {
    const std::size_t i = s.particle_of[static_cast<std::size_t>(r)];
    slot[r + 1] = slot[r] + g.neighbours.offsets[i + 1] - g.neighbours.offsets[i] + 1;
  }
  s.scratch_column.resize(slot[rows]);
  s.scratch_value.resize(slot[rows]);
  s.scratch_count.resize(static_cast<std::size_t>(rows));
  std::int64_t orphan = -1; // a dummy without its wall particle (no throw inside OpenMP)
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t r = 0; r < rows; ++r) {
    const std::size_t i = s.particle_of[static_cast<std::size_t>(r)];
    RowEntries entries{s.scratch_column.data() + slot[r], s.scratch_value.data() + slot[r]};
    if (s.surface_row[static_cast<std::size_t>(r)]) {
      surfaceRow(g, stencil, in, s, i, static_cast<int>(r), entries, s.b[r]);
    } else if (in.kind[i] == Kind::Fluid) {
      const std::int64_t dummy =
          fluidRow(g, stencil, in, s, i, source[i], static_cast<int>(r), entries, s.b[r]);
      if (dummy >= 0) {
#pragma omp critical(isph2_ppe_orphan)
        orphan = dummy;
      }
    } else {
      wallRow(g, in, s, i, static_cast<int>(r), entries, s.b[r]);
    }
    s.scratch_count[static_cast<std::size_t>(r)] = entries.merge();
  }
  if (orphan >= 0)
    throw std::logic_error("assemblePpe: dummy particle " + std::to_string(orphan) +
                           " has no wall particle");
  s.A.resize(rows, rows);
  int* outer = s.A.outerIndexPtr();
  outer[0] = 0;
  for (std::ptrdiff_t r = 0; r < rows; ++r)
    outer[r + 1] = outer[r] + static_cast<int>(s.scratch_count[static_cast<std::size_t>(r)]);
  s.A.resizeNonZeros(outer[rows]);
  int* inner = s.A.innerIndexPtr();
  double* value = s.A.valuePtr();
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t r = 0; r < rows; ++r)
    for (int k = 0; k < outer[r + 1] - outer[r]; ++k) {
      inner[outer[r] + k] = s.scratch_column[slot[r] + static_cast<std::size_t>(k)];
      value[outer[r] + k] = s.scratch_value[slot[r] + static_cast<std::size_t>(k)];
    }
}

} // namespace

/// Pinning one particle would dump the source's incompatibility onto that particle. Instead
/// the source is made compatible (zero mean) and the diagonal is shifted by 1e-6 of its mean:
/// the smallest non-zero eigenvalue of A is about (2 pi dx / L)^2 of the diagonal (1e-2 for 50
/// particles across), so the other modes change by about 1e-4 relative, while the constant
/// mode, which takes up what is left of the source's incompatibility, stays bounded;
/// scatterPressure removes it (zero mean).
void regulariseConstantMode(SparseMatrix& A, Eigen::VectorXd& b) {
  if (b.size() == 0)
    return;
  b.array() -= b.mean();
  const double shift = 1e-6 * A.diagonal().cwiseAbs().mean();
  for (Eigen::Index r = 0; r < A.rows(); ++r)
    A.coeffRef(r, r) += shift;
}

void assemblePpe(const Geometry& g, const PpeStencil& stencil, const PpeInputs& in,
                 std::span<const double> source, PpeSystem& s) {
  if (source.size() != g.particleCount() || in.kind.size() != g.particleCount())
    throw std::invalid_argument("assemblePpe: arrays do not match the particle count");
  assignRoles(g, in, s);
  s.b.resize(static_cast<Eigen::Index>(s.particle_of.size()));
  assembleRows(g, stencil, in, source, s);
  if (s.pinned)
    regulariseConstantMode(s.A, s.b);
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
