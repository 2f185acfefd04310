// The Verlet list must give exactly the cell-list search's neighbours (same pairs, same
// order), reuse its candidates for small moves and search again after a large one.
#include "neighbours/neighbour_cache.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

using namespace isph2;

namespace {

std::vector<Vec2> lattice(int nx, int ny, double dx) {
  std::vector<Vec2> p;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      p.emplace_back(i * dx, j * dx);
  return p;
}

/// Every point moved by `along` in x plus a draw of `jitter` in each direction: one step of a
/// uniform flow.
void drift(std::vector<Vec2>& points, double along, std::uniform_real_distribution<double>& jitter,
           std::mt19937& rng) {
  for (auto& p : points)
    p += Vec2(along + jitter(rng), jitter(rng));
}

void requireSameAsSearch(NeighbourCache& cache, const std::vector<Vec2>& points, double radius) {
  NeighbourList cached;
  cache.find(points, radius, Periodicity{}, cached);
  const NeighbourList direct = findNeighbours(points, radius);
  REQUIRE(cached.offsets == direct.offsets);
  REQUIRE(cached.indices == direct.indices);
}

} // namespace

TEST_CASE("neighbour cache equals the search and reuses its candidates for small moves",
          "[neighbours]") {
  const double dx = 0.01, radius = 2.6 * dx;
  std::vector<Vec2> points = lattice(40, 30, dx);
  std::mt19937 rng(3);
  // Each step moves every point by 0.02 radius along x plus up to 0.01 radius at random:
  // within the skin (0.49 of 0.3 radius) for seven steps, then beyond it.
  std::uniform_real_distribution<double> small(-0.01 * radius, 0.01 * radius);
  NeighbourCache cache(0.3);
  for (int step = 0; step < 12; ++step) {
    requireSameAsSearch(cache, points, radius);
    drift(points, 0.02 * radius, small, rng);
  }
  CHECK(cache.requests() == 12);
  CHECK(cache.searches() >= 2); // the drift outgrows the skin
  CHECK(cache.searches() <= 3); // but the candidates serve several steps
  // A jump beyond the skin: searched again, still exact.
  const std::size_t before = cache.searches();
  for (std::size_t i = 0; i < points.size(); i += 7)
    points[i] += Vec2(0.5 * radius, -0.4 * radius);
  requireSameAsSearch(cache, points, radius);
  CHECK(cache.searches() == before + 1);
  // Another radius: searched again.
  requireSameAsSearch(cache, points, 0.8 * radius);
  CHECK(cache.searches() == before + 2);
}

TEST_CASE("neighbour cache reports a non-finite point like the search", "[neighbours]") {
  std::vector<Vec2> points = lattice(10, 10, 0.01);
  NeighbourCache cache;
  NeighbourList out;
  cache.find(points, 0.026, Periodicity{}, out);
  points[17].x() = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(cache.find(points, 0.026, Periodicity{}, out), std::invalid_argument);
  CHECK_THROWS_AS(NeighbourCache(0.0), std::invalid_argument);
}

TEST_CASE("neighbour cache shrinks its skin where the flow outgrows it every other request",
          "[neighbours]") {
  const double dx = 0.01, radius = 2.6 * dx;
  std::vector<Vec2> points = lattice(40, 30, dx);
  std::mt19937 rng(5);
  // As the requests of a fast flow's steps: a long hop (advection, 0.3 radius, beyond any
  // skin) then a short one (0.02 radius) back.
  std::uniform_real_distribution<double> jitter(-0.002 * radius, 0.002 * radius);
  NeighbourCache cache(0.3);
  for (int step = 0; step < 10; ++step) {
    drift(points, 0.3 * radius, jitter, rng);
    requireSameAsSearch(cache, points, radius);
    drift(points, -0.02 * radius, jitter, rng);
    requireSameAsSearch(cache, points, radius);
  }
  // Every long hop searches; the short ones are served, with a skin for them alone:
  // twice their move (about 0.022 radius) over 0.49, not the largest 0.3.
  CHECK(cache.searches() == 10);
  CHECK(cache.skin() < 0.15);
  CHECK(cache.skin() >= NeighbourCache::min_skin);
  // A slow flow afterwards: the skin grows back to the largest, and serves several requests.
  for (int step = 0; step < 40; ++step) {
    drift(points, 0.01 * radius, jitter, rng);
    requireSameAsSearch(cache, points, radius);
  }
  CHECK(cache.skin() == 0.3);
  CHECK(cache.searches() <= 10 + 4);
}
