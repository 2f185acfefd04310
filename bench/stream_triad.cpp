// A STREAM-like triad, a[i] = b[i] + s c[i]: the sustainable memory bandwidth that
// bench/bandwidth.py sets each phase of a step against. Our own code, not STREAM itself.
//
//   isph2_bench_stream_triad [ELEMENTS ...]      (default 33554432 = 2^25: 768 MB in all)
//
// For each array length and 1 and 2 OpenMP threads: the best and the median of 10 passes,
// one line each, "triad elements=N bytes=B threads=T best_GBps=X median_GBps=Y". Bytes are
// counted as STREAM counts them, 24 per element (two reads, one write); the read that a
// write-allocate cache adds for a[] is not counted, so this is a lower bound of the
// traffic, as are the phase estimates it is compared with. Built as the solver is (no
// -march), so the loads and stores are the same width as the solver's.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

namespace {

constexpr int kPasses = 10;

void triad(double* a, const double* b, const double* c, double s, std::ptrdiff_t n, int threads) {
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i)
    a[i] = b[i] + s * c[i];
}

void measure(std::ptrdiff_t n, int threads) {
  // Plain arrays first touched by the same static schedule that uses them (the pages then
  // sit where the threads run; one NUMA node here, but it costs nothing).
  std::unique_ptr<double[]> a(new double[static_cast<std::size_t>(n)]);
  std::unique_ptr<double[]> b(new double[static_cast<std::size_t>(n)]);
  std::unique_ptr<double[]> c(new double[static_cast<std::size_t>(n)]);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    a[i] = 0.0;
    b[i] = 1.0;
    c[i] = 2.0;
  }
  triad(a.get(), b.get(), c.get(), 3.0, n, threads); // warm-up: page faults, caches
  std::vector<double> seconds;
  for (int pass = 0; pass < kPasses; ++pass) {
    const auto start = std::chrono::steady_clock::now();
    triad(a.get(), b.get(), c.get(), 3.0, n, threads);
    const auto stop = std::chrono::steady_clock::now();
    seconds.push_back(std::chrono::duration<double>(stop - start).count());
  }
  // The result is used, so the compiler cannot drop the passes: 1 + 3 * 2 = 7 everywhere.
  if (a[static_cast<std::size_t>(n / 2)] != 7.0) {
    std::fprintf(stderr, "stream_triad: wrong result %g\n", a[static_cast<std::size_t>(n / 2)]);
    std::exit(1);
  }
  std::sort(seconds.begin(), seconds.end());
  const double bytes = 24.0 * static_cast<double>(n);
  std::printf("triad elements=%td bytes=%.0f threads=%d best_GBps=%.2f median_GBps=%.2f\n", n,
              bytes, threads, bytes / seconds.front() / 1e9, bytes / seconds[kPasses / 2] / 1e9);
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv) {
  std::vector<std::ptrdiff_t> lengths;
  for (int k = 1; k < argc; ++k)
    lengths.push_back(std::strtoll(argv[k], nullptr, 10));
  if (lengths.empty())
    lengths.push_back(std::ptrdiff_t{1} << 25);
  for (std::ptrdiff_t n : lengths) {
    if (n < 1) {
      std::fprintf(stderr, "usage: isph2_bench_stream_triad [ELEMENTS ...] (positive counts)\n");
      return 2;
    }
    for (int threads : {1, 2})
      measure(n, threads);
  }
  return 0;
}
