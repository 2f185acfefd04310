// ParticleSet: the state of a 2D particle simulation as a structure of arrays.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace isph2 {

using Vec2 = Eigen::Vector2d;

/// What a particle is. Stored as an integer in files and VTK arrays.
enum class Kind : std::uint8_t { Fluid = 0, Wall = 1, Dummy = 2, Piston = 3 };

/// Name of a kind ("fluid", "wall", "dummy", "piston").
std::string_view kindName(Kind kind);

/// Structure of arrays. All per-particle arrays have size(); field names are in fields.hpp.
struct ParticleSet {
  std::vector<Vec2> position;
  std::vector<Vec2> velocity;
  std::vector<double> pressure;
  std::vector<double> density;
  std::vector<double> volume;
  std::vector<double> mass;
  std::vector<Kind> kind;
  std::vector<std::uint8_t> free_surface;
  std::vector<double> det_L;
  std::vector<double> lambda_min;
  std::vector<Vec2> surface_normal;

  double time = 0.0;
  std::int64_t step = 0;
  double dt = 0.0;

  std::size_t size() const { return position.size(); }
  /// Resizes every array; new particles are fluid at rest with zero fields.
  void resize(std::size_t n);
  /// Appends one particle; volume = mass / density.
  void add(const Vec2& r, Kind k, double mass, double density, const Vec2& v = Vec2::Zero());
  /// Throws std::logic_error naming the array if any array's size differs from size().
  void checkConsistent() const;
};

} // namespace isph2
