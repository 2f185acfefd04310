#include "neighbours/neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

#ifdef _OPENMP
#include <omp.h>
#include <parallel/algorithm>
#endif

namespace isph2 {
namespace {

void checkInput(std::span<const Vec2> points, double radius) {
  if (!(radius > 0.0) || !std::isfinite(radius))
    throw std::invalid_argument("neighbour search: radius " + std::to_string(radius) +
                                " must be positive and finite");
  if (points.size() >= std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("neighbour search: too many points (" +
                                std::to_string(points.size()) + ")");
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite())
      throw std::invalid_argument("neighbour search: point " + std::to_string(i) +
                                  " has a non-finite coordinate");
}

/// Particles sorted by the key of their cell, cells numbered column-major (x major, y minor)
/// so that the three cells (cx, cy-1..cy+1) form one contiguous key range. The positions are
/// copied in that order, so that the distance tests read memory in sequence instead of
/// gathering through sorted_points.
struct CellIndex {
  Vec2 origin;
  double inverse_cell = 0.0;
  std::int64_t rows = 0;
  std::vector<std::int64_t> sorted_keys;
  std::vector<std::uint32_t> sorted_points;
  std::vector<Vec2> sorted_positions;
  /// When the cells are not many more than the points (not a few points flung far apart):
  /// per key the first sorted index of a key at least as large, so that a key range is two
  /// look-ups instead of two binary searches. Empty otherwise.
  std::vector<std::uint32_t> cell_start;

  /// [first, last) of the sorted points with keys in [from, to].
  std::pair<std::size_t, std::size_t> range(std::int64_t from, std::int64_t to) const {
    // (A key outside the table, which rounding at the edge of the extent could make, takes
    // the binary search.)
    if (from >= 0 && to + 1 < static_cast<std::int64_t>(cell_start.size()))
      return {cell_start[static_cast<std::size_t>(from)],
              cell_start[static_cast<std::size_t>(to) + 1]};
    const auto begin = std::lower_bound(sorted_keys.begin(), sorted_keys.end(), from);
    const auto end = std::upper_bound(begin, sorted_keys.end(), to);
    return {static_cast<std::size_t>(begin - sorted_keys.begin()),
            static_cast<std::size_t>(end - sorted_keys.begin())};
  }

  std::int64_t cellX(const Vec2& r) const {
    return static_cast<std::int64_t>(std::floor((r.x() - origin.x()) * inverse_cell));
  }
  std::int64_t cellY(const Vec2& r) const {
    return static_cast<std::int64_t>(std::floor((r.y() - origin.y()) * inverse_cell));
  }
  std::int64_t key(std::int64_t cx, std::int64_t cy) const { return cx * rows + cy; }
};

CellIndex buildCellIndex(std::span<const Vec2> points, double radius) {
  CellIndex index;
  Vec2 lo = points[0], hi = points[0];
  for (const Vec2& r : points) {
    lo = lo.cwiseMin(r);
    hi = hi.cwiseMax(r);
  }
  // A cell slightly larger than the radius: floating-point rounding of the cell coordinate
  // can then never put two points closer than the radius two cells apart.
  const double cell = radius * (1.0 + 1e-10);
  index.origin = lo - Vec2::Constant(cell);
  index.inverse_cell = 1.0 / cell;
  const double extent = std::max(hi.x() - lo.x(), hi.y() - lo.y()) / cell + 3.0;
  if (extent * extent > 9.0e18)
    throw std::invalid_argument("neighbour search: the points span " +
                                std::to_string(extent) + " cells; radius too small for the "
                                "extent of the point set");
  index.rows = static_cast<std::int64_t>((hi.y() - lo.y()) / cell) + 3;

  const auto n = static_cast<std::ptrdiff_t>(points.size());
  std::vector<std::int64_t> keys(points.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i)
    keys[i] = index.key(index.cellX(points[i]), index.cellY(points[i]));
  index.sorted_points.resize(points.size());
  std::iota(index.sorted_points.begin(), index.sorted_points.end(), 0u);
  // The sort was the search's serial part. libstdc++'s parallel-mode stable sort (OpenMP):
  // a stable sort by key has one result, so it is the same on any number of threads.
  const auto by_key = [&keys](std::uint32_t a, std::uint32_t b) { return keys[a] < keys[b]; };
#ifdef _OPENMP
  __gnu_parallel::stable_sort(index.sorted_points.begin(), index.sorted_points.end(), by_key);
#else
  std::stable_sort(index.sorted_points.begin(), index.sorted_points.end(), by_key);
#endif
  index.sorted_keys.resize(points.size());
  index.sorted_positions.resize(points.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    index.sorted_keys[k] = keys[index.sorted_points[k]];
    index.sorted_positions[k] = points[index.sorted_points[k]];
  }
  // Queried keys run from key(0, 0) to key(columns - 1, rows - 1): the points' cells are
  // 1 .. columns - 2 (the origin is a cell below and left of them) and each query reaches
  // one cell further.
  const auto columns = static_cast<std::int64_t>((hi.x() - lo.x()) / cell) + 3;
  const double cells = static_cast<double>(columns) * static_cast<double>(index.rows);
  if (cells <= 4.0 * static_cast<double>(points.size()) + 4096.0) {
    index.cell_start.resize(static_cast<std::size_t>(columns * index.rows) + 1);
    std::size_t k = 0;
    for (std::size_t key = 0; key < index.cell_start.size(); ++key) {
      while (k < points.size() && index.sorted_keys[k] < static_cast<std::int64_t>(key))
        ++k;
      index.cell_start[key] = static_cast<std::uint32_t>(k);
    }
  }
  return index;
}

/// Appends the neighbours of particle i, sorted, to out[used...] and advances used. `out` is
/// a buffer that only grows (its size is its capacity): every candidate is written and the
/// write position advances by the test's result, so the distance test (about a third of the
/// candidates pass, in no pattern) is not a branch to mispredict.
void searchOne(std::span<const Vec2> points, const CellIndex& index, double radius2,
               std::size_t i, std::vector<std::uint32_t>& out, std::size_t& used) {
  const Vec2& ri = points[i];
  const std::int64_t cx = index.cellX(ri), cy = index.cellY(ri);
  const std::size_t first = used;
  for (std::int64_t dx = -1; dx <= 1; ++dx) {
    const auto [begin, end] = index.range(index.key(cx + dx, cy - 1), index.key(cx + dx, cy + 1));
    if (out.size() < used + (end - begin))
      out.resize(2 * (used + (end - begin)));
    std::uint32_t* slot = out.data() + used;
    std::size_t count = 0;
    for (std::size_t k = begin; k < end; ++k) {
      const std::uint32_t j = index.sorted_points[k];
      slot[count] = j;
      count += (j != i) & ((index.sorted_positions[k] - ri).squaredNorm() < radius2);
    }
    used += count;
  }
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(first),
            out.begin() + static_cast<std::ptrdiff_t>(used));
}

} // namespace

namespace {

/// Rows for the first `rows` of `points` (the others are periodic images); neighbour k of
/// the extended set is reported as image_of[k - rows] when k >= rows.
NeighbourList searchRows(std::span<const Vec2> points, std::size_t rows, double radius,
                         const std::vector<std::uint32_t>& image_of) {
  NeighbourList list;
  list.offsets.assign(rows + 1, 0);
  if (rows == 0)
    return list;
  const CellIndex index = buildCellIndex(points, radius);
  const double radius2 = radius * radius;

  // Each thread searches a contiguous block of particles into its own buffer; the buffers
  // are then copied in order, each by its own thread, so no thread writes another's output.
  int threads = 1;
#ifdef _OPENMP
  threads = omp_get_max_threads();
#endif
  const auto block = [rows, threads](int t) {
    return rows * static_cast<std::size_t>(t) / static_cast<std::size_t>(threads);
  };
  std::vector<std::vector<std::uint32_t>> buffers(static_cast<std::size_t>(threads));
  std::vector<std::size_t> base(static_cast<std::size_t>(threads) + 1, 0);
#pragma omp parallel num_threads(threads)
  {
    int t = 0;
#ifdef _OPENMP
    t = omp_get_thread_num();
#endif
    auto& buffer = buffers[static_cast<std::size_t>(t)];
    buffer.resize((block(t + 1) - block(t)) * 24);
    std::size_t used = 0;
    for (std::size_t i = block(t); i < block(t + 1); ++i) {
      const std::size_t first = used;
      searchOne(points, index, radius2, i, buffer, used);
      if (!image_of.empty()) {
        for (std::size_t k = first; k < used; ++k)
          if (buffer[k] >= rows)
            buffer[k] = image_of[buffer[k] - rows];
        std::sort(buffer.begin() + static_cast<std::ptrdiff_t>(first),
                  buffer.begin() + static_cast<std::ptrdiff_t>(used));
      }
      list.offsets[i + 1] = used; // local count, made global below
    }
    joinThreadRows(list, base, t, threads, block(t), block(t + 1), buffer, used);
  }
  return list;
}

} // namespace

NeighbourList findNeighbours(std::span<const Vec2> points, double radius) {
  checkInput(points, radius);
  return searchRows(points, points.size(), radius, {});
}

NeighbourList findNeighbours(std::span<const Vec2> points, double radius,
                             const Periodicity& periodic) {
  if (!periodic.any())
    return findNeighbours(points, radius);
  checkInput(points, radius);
  const Vec2 length = periodic.hi - periodic.lo;
  if ((periodic.x && length.x() < 2.0 * radius) || (periodic.y && length.y() < 2.0 * radius))
    throw std::invalid_argument("neighbour search: the periodic box (" +
                                std::to_string(length.x()) + " x " + std::to_string(length.y()) +
                                ") must be at least twice the radius " + std::to_string(radius));
  // Periodic images of the points that lie within the radius of the box.
  std::vector<Vec2> extended(points.begin(), points.end());
  std::vector<std::uint32_t> image_of;
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int sx = -1; sx <= 1; ++sx)
      for (int sy = -1; sy <= 1; ++sy) {
        if ((sx == 0 && sy == 0) || (sx != 0 && !periodic.x) || (sy != 0 && !periodic.y))
          continue;
        const Vec2 image = points[i] + Vec2(sx * length.x(), sy * length.y());
        // Only the periodic directions bound the images: in the others lo and hi mean nothing.
        const bool near_x = !periodic.x || (image.x() > periodic.lo.x() - radius &&
                                            image.x() < periodic.hi.x() + radius);
        const bool near_y = !periodic.y || (image.y() > periodic.lo.y() - radius &&
                                            image.y() < periodic.hi.y() + radius);
        if (near_x && near_y) {
          extended.push_back(image);
          image_of.push_back(static_cast<std::uint32_t>(i));
        }
      }
  return searchRows(extended, points.size(), radius, image_of);
}

void joinThreadRows(NeighbourList& list, std::vector<std::size_t>& base, int t, int threads,
                    std::size_t from, std::size_t to, std::span<const std::uint32_t> buffer,
                    std::size_t used) {
  base[static_cast<std::size_t>(t) + 1] = used;
#pragma omp barrier
#pragma omp single
  {
    for (int u = 0; u < threads; ++u)
      base[static_cast<std::size_t>(u) + 1] += base[static_cast<std::size_t>(u)];
    list.indices.resize(base[static_cast<std::size_t>(threads)]);
  } // (implicit barrier)
  const std::size_t offset = base[static_cast<std::size_t>(t)];
  for (std::size_t i = from; i < to; ++i)
    list.offsets[i + 1] += offset;
  std::copy(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(used),
            list.indices.begin() + static_cast<std::ptrdiff_t>(offset));
}

NeighbourList findNeighboursBruteForce(std::span<const Vec2> points, double radius) {
  checkInput(points, radius);
  NeighbourList list;
  const std::size_t n = points.size();
  list.offsets.assign(n + 1, 0);
  const double radius2 = radius * radius;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j)
      if (j != i && (points[j] - points[i]).squaredNorm() < radius2)
        list.indices.push_back(static_cast<std::uint32_t>(j));
    list.offsets[i + 1] = list.indices.size();
  }
  return list;
}

} // namespace isph2
