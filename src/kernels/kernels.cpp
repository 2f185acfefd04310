#include "kernels/kernels.hpp"

#include <cmath>
#include <stdexcept>

namespace isph2 {

Kernel makeKernel(std::string_view name, double h) {
  if (!(h > 0.0) || !std::isfinite(h))
    throw std::invalid_argument("kernel: smoothing length h = " + std::to_string(h) +
                                " must be positive and finite");
  if (name == "wendland_c2")
    return WendlandC2(h);
  if (name == "cubic_spline")
    return CubicSpline(h);
  if (name == "quintic_spline")
    return QuinticSpline(h);
  throw std::invalid_argument("kernel: unknown kernel '" + std::string(name) +
                              "' (expected wendland_c2, cubic_spline or quintic_spline)");
}

std::string kernelName(const Kernel& kernel) {
  static constexpr const char* names[] = {"wendland_c2", "cubic_spline", "quintic_spline"};
  return names[kernel.index()];
}

double kernelSupport(const Kernel& kernel) {
  return std::visit([](const auto& k) { return k.support(); }, kernel);
}

} // namespace isph2
