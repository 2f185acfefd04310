// Test helper for the checkpoint tests of `isph2 run` (tests/app/CMakeLists.txt):
//   isph2_checkpoint_tool check FILE     reads FILE as a checkpoint (every dataset, the
//                                        attributes, the case text); prints step and time
//   isph2_checkpoint_tool compare A B    the states, steps, times and reference densities
//                                        of two checkpoints are identical bit for bit
// Exit code 0 when it holds, 1 (with the reason on stderr) when not.
#include "io/checkpoint.hpp"

#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

using namespace isph2;

namespace {

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

/// Every field by name, so a difference says where it is.
int compare(const Checkpoint& a, const Checkpoint& b) {
  std::vector<std::string> differ;
  const ParticleSet &p = a.state, &q = b.state;
  auto field = [&](bool same, const char* name) {
    if (!same)
      differ.emplace_back(name);
  };
  field(sameBits(p.position, q.position), "position");
  field(sameBits(p.velocity, q.velocity), "velocity");
  field(sameBits(p.pressure, q.pressure), "pressure");
  field(sameBits(p.density, q.density), "density");
  field(sameBits(p.volume, q.volume), "volume");
  field(sameBits(p.mass, q.mass), "mass");
  field(sameBits(p.kind, q.kind), "kind");
  field(sameBits(p.free_surface, q.free_surface), "free_surface");
  field(sameBits(p.det_L, q.det_L), "det_L");
  field(sameBits(p.lambda_min, q.lambda_min), "lambda_min");
  field(sameBits(p.surface_normal, q.surface_normal), "surface_normal");
  field(p.step == q.step, "step");
  field(sameBits(p.time, q.time), "time");
  field(sameBits(p.dt, q.dt), "dt");
  field(sameBits(a.reference_density, b.reference_density), "reference_density");
  std::printf("step %lld and %lld, t = %.17g and %.17g s, %zu particles\n",
              static_cast<long long>(p.step), static_cast<long long>(q.step), p.time, q.time,
              p.size());
  if (differ.empty()) {
    std::printf("identical bit for bit\n");
    return 0;
  }
  std::string list;
  for (const auto& d : differ)
    list += " " + d;
  std::fprintf(stderr, "differ in:%s\n", list.c_str());
  return 1;
}

} // namespace

int main(int argc, char** argv) {
  try {
    const std::string what = argc > 1 ? argv[1] : "";
    if (what == "check" && argc == 3) {
      const Checkpoint c = readCheckpoint(argv[2]);
      if (c.case_toml.empty() || c.state.size() == 0 || !(c.reference_density > 0.0))
        throw std::runtime_error("empty case text, no particles or no reference density");
      std::printf("step %lld t %.17g particles %zu\n", static_cast<long long>(c.state.step),
                  c.state.time, c.state.size());
      return 0;
    }
    if (what == "compare" && argc == 4)
      return compare(readCheckpoint(argv[2]), readCheckpoint(argv[3]));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "isph2_checkpoint_tool: %s\n", e.what());
    return 1;
  }
  std::fprintf(stderr, "usage: isph2_checkpoint_tool check FILE | compare A B\n");
  return 2;
}
