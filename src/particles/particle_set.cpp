#include "particles/particle_set.hpp"

#include "particles/fields.hpp"

#include <stdexcept>
#include <string>

namespace isph2 {

std::string_view kindName(Kind kind) {
  switch (kind) {
  case Kind::Fluid: return "fluid";
  case Kind::Wall: return "wall";
  case Kind::Dummy: return "dummy";
  case Kind::Piston: return "piston";
  }
  return "unknown";
}

void ParticleSet::resize(std::size_t n) {
  position.resize(n, Vec2::Zero());
  velocity.resize(n, Vec2::Zero());
  pressure.resize(n, 0.0);
  density.resize(n, 0.0);
  volume.resize(n, 0.0);
  mass.resize(n, 0.0);
  kind.resize(n, Kind::Fluid);
  free_surface.resize(n, 0);
  det_L.resize(n, 0.0);
  lambda_min.resize(n, 0.0);
  surface_normal.resize(n, Vec2::Zero());
}

void ParticleSet::add(const Vec2& r, Kind k, double m, double rho, const Vec2& v) {
  const std::size_t i = size();
  resize(i + 1);
  position[i] = r;
  velocity[i] = v;
  kind[i] = k;
  mass[i] = m;
  density[i] = rho;
  volume[i] = m / rho;
}

void ParticleSet::checkConsistent() const {
  const std::size_t n = size();
  auto check = [n](std::size_t got, const char* name) {
    if (got != n)
      throw std::logic_error(std::string("ParticleSet: array '") + name + "' has " +
                             std::to_string(got) + " entries, expected " + std::to_string(n));
  };
  check(velocity.size(), field::velocity);
  check(pressure.size(), field::pressure);
  check(density.size(), field::density);
  check(volume.size(), field::volume);
  check(mass.size(), field::mass);
  check(kind.size(), field::kind);
  check(free_surface.size(), field::free_surface);
  check(det_L.size(), field::det_L);
  check(lambda_min.size(), field::lambda_min);
  check(surface_normal.size(), field::surface_normal);
}

} // namespace isph2
