// The cell-list search must return exactly the brute-force neighbours.
#include "neighbours/neighbour_list.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

using namespace isph2;

namespace {

void requireSameAsBruteForce(const std::vector<Vec2>& points, double radius) {
  const NeighbourList fast = findNeighbours(points, radius);
  const NeighbourList slow = findNeighboursBruteForce(points, radius);
  REQUIRE(fast.offsets == slow.offsets);
  REQUIRE(fast.indices == slow.indices);
}

} // namespace

TEST_CASE("cell list equals brute force on random points", "[neighbours]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 3.0);
  std::vector<Vec2> points(3000);
  for (auto& p : points)
    p = {u(rng), 0.5 * u(rng)};
  for (double radius : {0.01, 0.07, 0.3, 5.0})
    requireSameAsBruteForce(points, radius);
}

TEST_CASE("cell list equals brute force on clustered points", "[neighbours]") {
  std::mt19937 rng(11);
  std::normal_distribution<double> tight(0.0, 1e-3), wide(0.0, 10.0);
  std::vector<Vec2> points;
  for (int c = 0; c < 5; ++c) {
    const Vec2 centre(wide(rng), wide(rng));
    for (int k = 0; k < 400; ++k)
      points.push_back(centre + Vec2(tight(rng), tight(rng)));
  }
  points.push_back({1e4, -1e4}); // a far outlier stretches the bounding box
  requireSameAsBruteForce(points, 2e-3);
}

TEST_CASE("cell list equals brute force for points on cell faces and at the radius",
          "[neighbours]") {
  // Lattice spacing equal to the radius: neighbours exactly at the radius are excluded and
  // many points lie exactly on cell faces.
  const double dx = 0.125; // exact in binary
  std::vector<Vec2> points;
  for (int i = -10; i <= 10; ++i)
    for (int j = -10; j <= 10; ++j)
      points.push_back({i * dx, j * dx});
  requireSameAsBruteForce(points, dx);
  requireSameAsBruteForce(points, 2 * dx);
  requireSameAsBruteForce(points, dx * (1 + 1e-15));
  const NeighbourList list = findNeighbours(points, dx * 1.0000001);
  CHECK(list.row(220).size() == 4); // the centre sees its four lattice neighbours
}

TEST_CASE("duplicate points are neighbours of each other, never of themselves",
          "[neighbours]") {
  std::vector<Vec2> points = test::lattice(10, 10, 0.1, 0.3);
  points.insert(points.end(), points.begin(), points.begin() + 30);
  points.push_back(points[5]);
  requireSameAsBruteForce(points, 0.26);
  const NeighbourList list = findNeighbours(points, 0.26);
  for (std::size_t i = 0; i < list.particleCount(); ++i)
    for (std::uint32_t j : list.row(i))
      CHECK(j != i);
}

TEST_CASE("neighbour search rejects bad input with a clear message", "[neighbours]") {
  std::vector<Vec2> points = test::lattice(3, 3, 1.0);
  CHECK_THROWS_WITH(findNeighbours(points, 0.0), Catch::Contains("radius"));
  points[4].x() = std::nan("");
  CHECK_THROWS_WITH(findNeighbours(points, 1.5), Catch::Contains("point 4"));
  CHECK(findNeighbours(std::vector<Vec2>{}, 1.0).particleCount() == 0);
}

TEST_CASE("a box periodic in x only finds the images across x at any height",
          "[neighbours][periodic]") {
  // lo.y and hi.y mean nothing when y is not periodic (a periodic flume's box may give 0
  // for both): points far above them still see their neighbours across the x seam.
  Periodicity periodic;
  periodic.x = true;
  periodic.lo = Vec2(0.0, 0.0);
  periodic.hi = Vec2(1.0, 0.0);
  const std::vector<Vec2> points = {
      {0.02, 0.5}, {0.97, 0.5}, {0.5, 0.5}, {0.02, -3.0}, {0.99, -3.0}};
  const NeighbourList nl = findNeighbours(points, 0.1, periodic);
  auto row = [&](std::size_t i) {
    std::vector<std::uint32_t> r(nl.row(i).begin(), nl.row(i).end());
    std::sort(r.begin(), r.end());
    return r;
  };
  CHECK(row(0) == std::vector<std::uint32_t>{1});
  CHECK(row(1) == std::vector<std::uint32_t>{0});
  CHECK(row(2).empty());
  CHECK(row(3) == std::vector<std::uint32_t>{4});
  CHECK(row(4) == std::vector<std::uint32_t>{3});
}
