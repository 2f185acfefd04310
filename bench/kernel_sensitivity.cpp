// How far one particle's displacement reaches into a pair kernel: the compatible kernel
// (operators/compatible_kernel.hpp), or the sbp kernel (operators/sbp_kernel.hpp) when the
// case says scheme.gradient_kernel = "sbp", against the corrected kernel L^-1 grad W, on a case's
// initial particles (docs/projection_stability.md, "Why the compatible kernel's surface does
// not restore"). Prints |dK/dr|, the root of the summed squares over the pairs owned by
// particles in each distance band from the moved particle, for a vertical displacement of
// the surface particle nearest the case's middle.
// Usage: isph2_bench_kernel_sensitivity CASE [--set key=value ...] [--reach R] [--delta D]
#include "cases/case_loader.hpp"
#include "cases/scene_builder.hpp"
#include "operators/basic_operators.hpp"
#include "operators/compatible_kernel.hpp"
#include "operators/sbp_kernel.hpp"
#include "surface/free_surface.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

using namespace isph2;

namespace {

struct Options {
  std::string case_path;
  CaseOverrides overrides;
  double reach = 0.6;
  double delta = 1e-7; // [m]; the response is linear from 1e-9 to 1e-5 (measured)
};

Options parse(int argc, char** argv) {
  Options o;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if ((arg == "--set" || arg == "--reach" || arg == "--delta") && a + 1 < argc) {
      const std::string value = argv[++a];
      if (arg == "--set")
        o.overrides.sets.push_back(value);
      else
        (arg == "--reach" ? o.reach : o.delta) = std::stod(value);
    } else if (o.case_path.empty() && arg.rfind("--", 0) != 0) {
      o.case_path = arg;
    } else {
      throw std::invalid_argument("unknown or incomplete argument '" + arg + "'");
    }
  }
  if (o.case_path.empty())
    throw std::invalid_argument("usage: isph2_bench_kernel_sensitivity CASE [--set k=v] "
                                "[--reach R] [--delta D]");
  return o;
}

int run(const Options& o) {
  const CaseDefinition d = loadCaseFile(o.case_path, o.overrides).definition;
  const ParticleSet p = buildParticles(d);
  const Kernel kernel = makeKernel(d.scheme.kernel, d.scheme.h_over_dx * d.dx);
  std::vector<std::uint8_t> candidate(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    candidate[i] = p.kind[i] == Kind::Fluid;
  const Geometry g = buildGeometry(p.position, p.volume, kernel);
  const SurfaceResult surface = detectFreeSurface(g, d.scheme.surface, candidate);
  const double middle = 0.5 * (d.domain_lo.x() + d.domain_hi.x());
  std::int64_t moved = -1;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (surface.free_surface[i] &&
        (moved < 0 || std::abs(p.position[i].x() - middle) <
                          std::abs(p.position[static_cast<std::size_t>(moved)].x() - middle)))
      moved = static_cast<std::int64_t>(i);
  if (moved < 0)
    throw std::runtime_error("the case has no free-surface particle to move");
  const auto c = static_cast<std::size_t>(moved);
  ParticleSet q = p;
  q.position[c].y() += o.delta;
  const Geometry g1 = buildGeometry(q.position, q.volume, kernel);
  CompatibleKernel k0, k1;
  const bool sbp = d.scheme.gradient_kernel == GradientKernel::Sbp;
  const char* name = sbp ? "sbp" : "compatible";
  if (sbp) {
    buildSbpKernel(g, p.kind, surface.free_surface, k0);
    buildSbpKernel(g1, q.kind, surface.free_surface, k1);
  } else {
    buildCompatibleKernel(g, p.kind, surface.free_surface, k0, o.reach);
    buildCompatibleKernel(g1, q.kind, surface.free_surface, k1, o.reach);
  }

  constexpr std::array<double, 5> edges{1.5, 3, 6, 12, 24}; // band upper edges [dx]
  std::array<double, 6> compatible{}, corrected{};
  double k_max = 0.0, corrected_max = 0.0;
  const auto& nl = g.neighbours;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t e = nl.offsets[i]; e < nl.offsets[i + 1]; ++e) {
      if (g1.neighbours.indices[e] != nl.indices[e])
        throw std::runtime_error("the displacement changed the neighbour lists: use a smaller "
                                 "--delta");
      const Vec2 c0 = g.L_inv[i] * g.grad_w[e], c1 = g1.L_inv[i] * g1.grad_w[e];
      k_max = std::max(k_max, k0.K[e].norm());
      corrected_max = std::max(corrected_max, c0.norm());
      const double r = (p.position[i] - p.position[c]).norm() / d.dx;
      std::size_t band = 0;
      while (band < edges.size() && r >= edges[band])
        ++band;
      compatible[band] += ((k1.K[e] - k0.K[e]) / o.delta).squaredNorm();
      corrected[band] += ((c1 - c0) / o.delta).squaredNorm();
    }
  std::printf("case %s, dx %g, %zu particles; moved surface particle %zu at (%.4f, %.4f) up by "
              "%g m; %s kernel (compatible: reach %g supports)\n",
              d.name.c_str(), d.dx, p.size(), c, p.position[c].x(), p.position[c].y(), o.delta,
              name, o.reach);
  std::printf("largest |K|: %s %.3e, corrected %.3e; constraint errors %.1e / %.1e\n", name, k_max,
              corrected_max, k0.consistency_error, k0.sum_error);
  // The sums S_k = sum_j V_j K_kj (h |S_k|, dimensionless) on the surface row: the discrete
  // boundary term, which multiplies the surface pressure's departure from the interior's
  // linear field in the gradient at that particle.
  double s_compatible = 0.0, s_corrected = 0.0;
  std::size_t rows = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!surface.free_surface[i])
      continue;
    Vec2 a = Vec2::Zero(), b = Vec2::Zero();
    for (std::size_t e = nl.offsets[i]; e < nl.offsets[i + 1]; ++e) {
      a += g.volume[nl.indices[e]] * k0.K[e];
      b += g.volume[nl.indices[e]] * (g.L_inv[i] * g.grad_w[e]);
    }
    s_compatible += g.h * a.norm();
    s_corrected += g.h * b.norm();
    ++rows;
  }
  std::printf("surface row, mean h |sum_j V_j K_kj|: %s %.3f, corrected %.3f (%zu "
              "particles)\n",
              name, s_compatible / std::max<std::size_t>(rows, 1),
              s_corrected / std::max<std::size_t>(rows, 1), rows);
  std::printf("| distance from the moved particle | %s |dK/dr| | corrected |dK/dr| |\n"
              "|---|---|---|\n",
              name);
  for (std::size_t b = 0; b < compatible.size(); ++b) {
    const std::string lo = b == 0 ? "0" : std::to_string(edges[b - 1]).substr(0, 4);
    const std::string hi = b < edges.size() ? std::to_string(edges[b]).substr(0, 4) : "inf";
    std::printf("| %s-%s dx | %.3e | %.3e |\n", lo.c_str(), hi.c_str(), std::sqrt(compatible[b]),
                std::sqrt(corrected[b]));
  }
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  try {
    return run(parse(argc, argv));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "isph2_bench_kernel_sensitivity: %s\n", e.what());
    return 2;
  }
}
