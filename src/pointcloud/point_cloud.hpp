// One-call analyses of a bare point cloud (positions, optional volumes): the entry points
// used by the VTK filters and by anyone who has particles from another code.
#pragma once

#include "operators/geometry.hpp"
#include "operators/sph2_operators.hpp"
#include "surface/free_surface.hpp"

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace isph2 {

/// How a point cloud is turned into SPH particles.
struct PointCloudSettings {
  std::string kernel = "wendland_c2";
  double spacing = 0.0;          ///< particle spacing dx [m]; volume = dx^2 when none given
  double smoothing_length = 0.0; ///< h [m]; 0 means h = h_over_dx * spacing
  double h_over_dx = 1.3;
  GeometrySettings geometry;
  Sph2Settings sph2;
  void validate() const;
  double h() const { return smoothing_length > 0.0 ? smoothing_length : h_over_dx * spacing; }
};

/// Volumes: the given ones (checked), else spacing^2 for every point (spacing must be > 0).
std::vector<double> pointVolumes(std::size_t count, std::span<const double> given,
                                 const PointCloudSettings& settings);

struct FreeSurfaceAnalysis {
  SurfaceResult surface;
  std::vector<double> det_L;
  std::vector<double> lambda_min;
  std::size_t L_fallback_count = 0;
};

/// Free surface, normals, det L and lambda_min of a point cloud. `volume` may be empty.
FreeSurfaceAnalysis analyseFreeSurface(std::span<const Vec2> positions,
                                       std::span<const double> volume,
                                       const PointCloudSettings& cloud,
                                       const SurfaceSettings& surface);

enum class DerivativeOperator { Standard, Corrected, Sph2 };
/// "standard", "corrected", "sph2"; throws std::invalid_argument naming the value.
DerivativeOperator parseDerivativeOperator(std::string_view name);
std::string derivativeOperatorName(DerivativeOperator op);

struct FieldDerivatives {
  std::vector<Vec2> gradient;
  std::vector<Eigen::Vector3d> hessian; ///< (phi_xx, phi_yy, phi_xy)
  std::vector<double> laplacian;
  std::size_t fallback_count = 0; ///< particles on a lower-order fallback (L_i or M_i)
};

/// Gradient, Hessian and Laplacian of `phi` with one operator family:
///   standard:  standard gradient; Hessian = standard gradient of it (symmetrised);
///              Laplacian = Morris (the conventional SPH Laplacian);
///   corrected: corrected gradient; Hessian = corrected gradient of it (symmetrised);
///              Laplacian = trace of that Hessian;
///   sph2:      SPH(2) gradient, Hessian and Laplacian.
FieldDerivatives computeDerivatives(std::span<const Vec2> positions,
                                    std::span<const double> volume,
                                    const PointCloudSettings& cloud, DerivativeOperator op,
                                    std::span<const double> phi);

} // namespace isph2
