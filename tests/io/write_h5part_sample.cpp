// Writes the small H5Part file that check_h5part_paraview.py opens with ParaView's reader.
// The values follow simple formulas of particle index i and step s; the script checks the
// same formulas, so keep the two files in step.
#include "io/h5part_writer.hpp"

#include <cstdio>
#include <exception>

namespace {

isph2::ParticleSet sampleStep(int s) {
  constexpr int n = 7;
  isph2::ParticleSet ps;
  ps.resize(n);
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    ps.position[k] = isph2::Vec2(0.1 * i + s, -0.2 * i);
    ps.velocity[k] = isph2::Vec2(i + 0.5, -s);
    ps.pressure[k] = 1000.0 * s + i;
    ps.density[k] = 1000.0 + i;
    ps.volume[k] = 0.01;
    ps.mass[k] = 10.0 + i;
    ps.kind[k] = static_cast<isph2::Kind>(i % 4);
    ps.free_surface[k] = static_cast<std::uint8_t>(i % 2);
    ps.det_L[k] = 0.5 + 0.1 * i;
    ps.lambda_min[k] = 0.25;
    ps.surface_normal[k] = i % 2 == 1 ? isph2::Vec2(1.0, 0.0) : isph2::Vec2(0.0, 0.0);
  }
  ps.time = 0.125 * s;
  ps.step = 10 * s;
  ps.dt = 0.125;
  return ps;
}

} // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTPUT.h5part\n", argv[0]);
    return 2;
  }
  try {
    isph2::H5PartWriter writer(argv[1]);
    for (int s = 0; s < 3; ++s) writer.writeStep(sampleStep(s));
    writer.close();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
