// Operator benchmark: error and cost per resolution per operator, one and two threads.
// Prints the first column of the speed/accuracy table (docs/core.md, "Operator cost and accuracy").
// Usage: isph2_bench_operators [max_n]   (default 400: up to 400 x 400 = 160,000 particles)
//        isph2_bench_operators --table [max_n] [kernel:h_over_dx ...]   (default max_n 200)
// --table prints one CSV row per (kernel, h/dx, resolution, operator): relative RMS error on
// perturbed particles and cost in CPU ns per particle (1 thread, best of 5), for
// bench/trade_study.py. Without kernel:h_over_dx pairs it sweeps the three kernels at 1.3 and
// Wendland C2 at 1.2, 1.5 and 1.8.
#include "neighbours/neighbour_list.hpp"
#include "operators/basic_operators.hpp"
#include "operators/sph2_operators.hpp"
#include "physics/momentum.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <numbers>
#include <random>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

using namespace isph2;

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

std::vector<Vec2> perturbedLattice(int n, double perturbation) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-perturbation, perturbation);
  const double dx = 1.0 / n;
  std::vector<Vec2> points;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      points.emplace_back((i + 0.5 + u(rng)) * dx, (j + 0.5 + u(rng)) * dx);
  return points;
}

/// Best of `repeats` wall-clock runs, in nanoseconds per particle.
double nsPerParticle(std::size_t particles, int repeats, const std::function<void()>& work) {
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    work();
    const auto t1 = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double, std::nano>(t1 - t0).count());
  }
  return best / static_cast<double>(particles);
}

struct Costs {
  double search, geometry, sph2_geometry, hessian, stencil, corrected, morris;
};

Costs measureCosts(const std::vector<Vec2>& points, double dx, int repeats) {
  const std::vector<double> volume(points.size(), dx * dx);
  const Kernel kernel = makeKernel("wendland_c2", 1.3 * dx);
  const double support = kernelSupport(kernel);
  std::vector<double> phi(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    phi[i] = std::sin(two_pi * points[i].x()) * std::cos(two_pi * points[i].y());
  const std::size_t n = points.size();
  Costs c{};
  c.search = nsPerParticle(n, repeats, [&] { (void)findNeighbours(points, support); });
  const NeighbourList list = findNeighbours(points, support);
  // Steady state of a time loop: the geometry's storage is reused (rebuildGeometry).
  Geometry g = buildGeometry(points, volume, list, kernel);
  c.geometry = nsPerParticle(n, repeats, [&] { rebuildGeometry(g, points, volume, list, kernel); });
  c.sph2_geometry = nsPerParticle(n, repeats, [&] { (void)buildSph2Geometry(g); });
  const Sph2Geometry s = buildSph2Geometry(g);
  c.hessian = nsPerParticle(n, repeats, [&] { (void)sph2Derivatives(g, s, phi); });
  c.stencil = nsPerParticle(n, repeats, [&] { (void)ppeStencilSph2(g, s); });
  c.corrected = nsPerParticle(n, repeats, [&] { (void)gradientCorrected(g, phi); });
  c.morris = nsPerParticle(n, repeats, [&] { (void)laplacianMorris(g, phi); });
  return c;
}

struct Errors {
  double grad_standard, grad_corrected, grad_sph2, lap_sph2, lap_morris;
};

Errors measureErrors(const std::vector<Vec2>& points, double dx) {
  const std::vector<double> volume(points.size(), dx * dx);
  const Geometry g = buildGeometry(points, volume, makeKernel("wendland_c2", 1.3 * dx));
  const Sph2Geometry s = buildSph2Geometry(g);
  std::vector<double> phi(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    phi[i] = std::sin(two_pi * points[i].x()) * std::cos(two_pi * points[i].y());
  const auto gs = gradientStandard(g, phi), gc = gradientCorrected(g, phi);
  const auto d = sph2Derivatives(g, s, phi);
  const auto lm = laplacianMorris(g, phi);
  double e[5] = {}, ref_g = 0, ref_l = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec2& r = points[i];
    if (r.minCoeff() < 0.25 || r.maxCoeff() > 0.75)
      continue;
    const double sx = std::sin(two_pi * r.x()), cx = std::cos(two_pi * r.x());
    const double sy = std::sin(two_pi * r.y()), cy = std::cos(two_pi * r.y());
    const Vec2 grad = two_pi * Vec2(cx * cy, -sx * sy);
    const double lap = -2.0 * two_pi * two_pi * sx * cy;
    e[0] += (gs[i] - grad).squaredNorm();
    e[1] += (gc[i] - grad).squaredNorm();
    e[2] += (d.gradient[i] - grad).squaredNorm();
    e[3] += std::pow(d.laplacian[i] - lap, 2);
    e[4] += std::pow(lm[i] - lap, 2);
    ref_g += grad.squaredNorm();
    ref_l += lap * lap;
  }
  return {std::sqrt(e[0] / ref_g), std::sqrt(e[1] / ref_g), std::sqrt(e[2] / ref_g),
          std::sqrt(e[3] / ref_l), std::sqrt(e[4] / ref_l)};
}

/// Best of `repeats` runs in process CPU time (one thread), in nanoseconds per particle: on a
/// shared machine CPU time is what the work costs, wall time is inflated by the load.
double cpuNsPerParticle(std::size_t particles, int repeats, const std::function<void()>& work) {
  auto now = [] {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return 1e9 * static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec);
  };
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    const double t0 = now();
    work();
    best = std::min(best, now() - t0);
  }
  return best / static_cast<double>(particles);
}

/// One configuration of the --table sweep.
struct KernelChoice {
  std::string kernel;
  double h_over_dx;
};

struct Field {
  std::vector<double> phi, lap, div;
  std::vector<Vec2> grad, v;
};

/// phi = sin(2 pi x) cos(2 pi y) with its gradient and Laplacian; v = (sin(2 pi x) cos(2 pi y),
/// cos(2 pi x) sin(2 pi y)) with div v = 4 pi cos(2 pi x) cos(2 pi y).
Field testField(const std::vector<Vec2>& points) {
  Field f;
  for (const Vec2& r : points) {
    const double sx = std::sin(two_pi * r.x()), cx = std::cos(two_pi * r.x());
    const double sy = std::sin(two_pi * r.y()), cy = std::cos(two_pi * r.y());
    f.phi.push_back(sx * cy);
    f.grad.push_back(two_pi * Vec2(cx * cy, -sx * sy));
    f.lap.push_back(-2.0 * two_pi * two_pi * sx * cy);
    f.v.emplace_back(sx * cy, cx * sy);
    f.div.push_back(2.0 * two_pi * cx * cy);
  }
  return f;
}

bool inside(const Vec2& r) {
  return r.minCoeff() >= 0.25 && r.maxCoeff() <= 0.75;
}

template <class T>
double relativeRms(const std::vector<Vec2>& points, const std::vector<T>& got,
                   const std::vector<T>& exact) {
  double e = 0, ref = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (inside(points[i])) {
      if constexpr (std::is_same_v<T, double>) {
        e += std::pow(got[i] - exact[i], 2);
        ref += exact[i] * exact[i];
      } else {
        e += (got[i] - exact[i]).squaredNorm();
        ref += exact[i].squaredNorm();
      }
    }
  return std::sqrt(e / ref);
}

/// Errors and costs of every operator a scheme choice selects, for one kernel and h/dx.
void tableRows(const KernelChoice& k, int n) {
  const auto points = perturbedLattice(n, 0.25);
  const double dx = 1.0 / n;
  const std::size_t count = points.size();
  const std::vector<double> volume(count, dx * dx), density(count, 1.0), mass = volume;
  const Kernel kernel = makeKernel(k.kernel, k.h_over_dx * dx);
  const Field f = testField(points);
  const int repeats = 5;
  const double support = kernelSupport(kernel);
  const double t_search =
      cpuNsPerParticle(count, repeats, [&] { (void)findNeighbours(points, support); });
  const NeighbourList list = findNeighbours(points, support);
  // As in a time loop: the geometry's storage is reused (the list copy is included).
  Geometry g = buildGeometry(points, volume, list, kernel);
  const double t_geometry =
      cpuNsPerParticle(count, repeats, [&] { rebuildGeometry(g, points, volume, list, kernel); });
  Sph2Geometry s = buildSph2Geometry(g);
  const double t_m = cpuNsPerParticle(count, repeats, [&] { s = buildSph2Geometry(g); });
  const double pairs = static_cast<double>(g.neighbours.indices.size()) / count;
  auto row = [&](const char* op, double error, double ns) {
    std::printf("%s,%.3g,%d,%zu,%.6g,%.4g,%s,%.4e,%.1f\n", k.kernel.c_str(), k.h_over_dx, n, count,
                dx, pairs, op, error, ns);
  };
  auto timed = [&](auto&& work) {
    decltype(work()) out;
    const double ns = cpuNsPerParticle(count, repeats, [&] { out = work(); });
    return std::pair{out, ns};
  };
  row("search", 0.0, t_search);
  row("geometry_L", 0.0, t_geometry);
  row("geometry_M", 0.0, t_m);
  auto [gs, t_gs] = timed([&] { return gradientStandard(g, f.phi); });
  row("grad_standard", relativeRms(points, gs, f.grad), t_gs);
  auto [gc, t_gc] = timed([&] { return gradientCorrected(g, f.phi); });
  row("grad_corrected", relativeRms(points, gc, f.grad), t_gc);
  auto [d2, t_d2] = timed([&] { return sph2Derivatives(g, s, f.phi); });
  row("grad_sph2", relativeRms(points, d2.gradient, f.grad), t_d2);
  row("lap_sph2", relativeRms(points, d2.laplacian, f.lap), t_d2);
  auto [gsym, t_gsym] = timed([&] {
    return pressureGradient(g, nullptr, PressureGradientForm::Symmetric, GradientKernel::Standard,
                            f.phi, mass, density);
  });
  row("grad_symmetric", relativeRms(points, gsym, f.grad), t_gsym);
  auto [st, t_st] = timed([&] { return ppeStencilSph2(g, s); });
  row("lap_sph2_stencil", relativeRms(points, applyStencil(g, st, f.phi), f.lap), t_st);
  auto [lm, t_lm] = timed([&] { return laplacianMorris(g, f.phi); });
  row("lap_morris", relativeRms(points, lm, f.lap), t_lm);
  auto [ds, t_ds] = timed([&] { return divergenceStandard(g, f.v); });
  row("div_standard", relativeRms(points, ds, f.div), t_ds);
  auto [dc, t_dc] = timed([&] { return divergenceCorrected(g, f.v); });
  row("div_corrected", relativeRms(points, dc, f.div), t_dc);
}

int tableMain(int argc, char** argv) {
  int max_n = 200;
  std::vector<KernelChoice> choices;
  for (int a = 2; a < argc; ++a) {
    const std::string_view arg = argv[a];
    const auto colon = arg.find(':');
    if (colon == std::string_view::npos) {
      max_n = std::atoi(argv[a]);
      continue;
    }
    const std::string h(arg.substr(colon + 1));
    choices.push_back({std::string(arg.substr(0, colon)), std::atof(h.c_str())});
  }
  if (choices.empty())
    choices = {{"wendland_c2", 1.3}, {"cubic_spline", 1.3}, {"quintic_spline", 1.3},
               {"wendland_c2", 1.2}, {"wendland_c2", 1.5},  {"wendland_c2", 1.8}};
  omp_set_num_threads(1);
  std::printf("kernel,h_over_dx,n,particles,dx,pairs_per_particle,operator,rel_rms_error,"
              "ns_per_particle\n");
  for (const KernelChoice& k : choices)
    for (int n = 25; n <= max_n; n *= 2)
      tableRows(k, n);
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string_view(argv[1]) == "--table")
    return tableMain(argc, argv);
  const int max_n = argc > 1 ? std::atoi(argv[1]) : 400;
  const int max_threads = std::min(2, omp_get_num_procs());
  std::printf("isph2 operator benchmark: f = sin(2 pi x) cos(2 pi y) on [0,1]^2, Wendland C2, "
              "h = 1.3 dx, perturbation +-0.25 dx\n");
  std::printf("RMS relative errors on [0.25, 0.75]^2; costs in ns per particle (best of 5), "
              "1 thread and %d threads\n\n",
              max_threads);
  std::printf("%8s %8s | %9s %9s %9s %9s %9s\n", "n", "dx", "grad std", "grad corr",
              "grad sph2", "lap sph2", "lap Morris");
  for (int n = 50; n <= max_n; n *= 2) {
    const auto points = perturbedLattice(n, 0.25);
    const Errors e = measureErrors(points, 1.0 / n);
    std::printf("%8zu %8.5f | %9.2e %9.2e %9.2e %9.2e %9.2e\n", points.size(), 1.0 / n,
                e.grad_standard, e.grad_corrected, e.grad_sph2, e.lap_sph2, e.lap_morris);
  }
  std::printf("\n%8s %7s | %8s %8s %8s %8s %8s %8s %8s\n", "n", "threads", "search", "L_i+pairs",
              "M_i", "Hessian", "stencil", "corrgrad", "Morris");
  for (int n = 50; n <= max_n; n *= 2) {
    const auto points = perturbedLattice(n, 0.25);
    Costs one{};
    for (int threads = 1; threads <= max_threads; ++threads) {
      omp_set_num_threads(threads);
      const Costs c = measureCosts(points, 1.0 / n, 5);
      if (threads == 1)
        one = c;
      std::printf("%8zu %7d | %8.0f %8.0f %8.0f %8.0f %8.0f %8.0f %8.0f\n", points.size(),
                  threads, c.search, c.geometry, c.sph2_geometry, c.hessian, c.stencil,
                  c.corrected, c.morris);
      if (threads > 1)
        std::printf("%8s %7s | %8.2f %8.2f %8.2f %8.2f %8.2f %8.2f %8.2f\n", "", "speed-up",
                    one.search / c.search, one.geometry / c.geometry,
                    one.sph2_geometry / c.sph2_geometry, one.hessian / c.hessian,
                    one.stencil / c.stencil, one.corrected / c.corrected, one.morris / c.morris);
    }
  }
  return 0;
}
