/**
 * @class   vtkISPH2FreeSurfaceDetector
 * @brief   Flags the free-surface particles of a 2D point cloud, with outward normals,
 *          det L and the smallest eigenvalue of the moment matrix L.
 *
 * Marrone et al. (2010), "Fast free-surface detection and level-set function definition in
 * SPH solvers", J. Comput. Phys. 229: a particle is on the surface when lambda_min(L_i) <=
 * LambdaSurface, or when LambdaSurface < lambda_min <= LambdaInterior and Marrone's scan
 * region (radius ScanRadiusFactor * kernel support, along the normal) is empty. The I-SPH(2)
 * scheme (Ricci et al.) adds the criterion det L_i <= DetSurface.
 *
 * Input: any vtkPolyData (x, y used; z ignored), optionally with a point array `volume`.
 * Output: a shallow copy of the input with point arrays `free_surface` (unsigned char 0/1),
 * `det_L`, `lambda_min` (double) and `surface_normal` (3 components, z = 0), and field data
 * `surface_count`, `surface_by_lambda`, `surface_by_scan`, `surface_by_det`,
 * `L_fallback_count`. On bad input an error is reported and the output is empty.
 *
 * Defaults are the core's (isph2::SurfaceSettings{}).
 */
#ifndef vtkISPH2FreeSurfaceDetector_h
#define vtkISPH2FreeSurfaceDetector_h

#include "ISPH2FiltersModule.h" // for export macro
#include "vtkISPH2PointCloudAlgorithm.h"

class ISPH2FILTERS_EXPORT vtkISPH2FreeSurfaceDetector : public vtkISPH2PointCloudAlgorithm
{
public:
  static vtkISPH2FreeSurfaceDetector* New();
  vtkTypeMacro(vtkISPH2FreeSurfaceDetector, vtkISPH2PointCloudAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Detection methods, in the order of the Method parameter.
  enum MethodType
  {
    MARRONE = 0,     ///< lambda thresholds + scan region
    MARRONE_DET = 1, ///< Marrone, plus det L <= DetSurface (I-SPH(2))
    DET = 2          ///< det L <= DetSurface alone
  };

  ///@{
  /// Detection method (a MethodType). Default MARRONE_DET.
  vtkSetClampMacro(Method, int, MARRONE, DET);
  vtkGetMacro(Method, int);
  void SetMethodToMarrone() { this->SetMethod(MARRONE); }
  void SetMethodToMarroneDet() { this->SetMethod(MARRONE_DET); }
  void SetMethodToDet() { this->SetMethod(DET); }
  /// "marrone", "marrone+det" or "det".
  const char* GetMethodAsString();
  ///@}

  ///@{
  /// lambda_min <= LambdaSurface: surface (dimensionless, [0, 1.5]). Default 0.2.
  vtkSetClampMacro(LambdaSurface, double, 0.0, 1.5);
  vtkGetMacro(LambdaSurface, double);
  ///@}

  ///@{
  /// lambda_min > LambdaInterior: interior; between the two thresholds the scan region
  /// decides (dimensionless, [LambdaSurface, 1.5]). Default 0.75.
  vtkSetClampMacro(LambdaInterior, double, 0.0, 1.5);
  vtkGetMacro(LambdaInterior, double);
  ///@}

  ///@{
  /// det L <= DetSurface: surface, for MARRONE_DET and DET (dimensionless, [0, 1.5]).
  /// Default 0.6.
  vtkSetClampMacro(DetSurface, double, 0.0, 1.5);
  vtkGetMacro(DetSurface, double);
  ///@}

  ///@{
  /// Scan radius as a fraction of the kernel support ((0, 1]). Default 1/3 (Marrone's
  /// kernel has support 3h, so his scan radius h is a third of it).
  vtkSetClampMacro(ScanRadiusFactor, double, 1e-6, 1.0);
  vtkGetMacro(ScanRadiusFactor, double);
  ///@}

  /// Number of surface particles found by the last execution (0 after an error).
  vtkGetMacro(SurfaceCount, vtkIdType);

protected:
  vtkISPH2FreeSurfaceDetector();
  ~vtkISPH2FreeSurfaceDetector() override = default;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int Method;
  double LambdaSurface;
  double LambdaInterior;
  double DetSurface;
  double ScanRadiusFactor;
  vtkIdType SurfaceCount = 0;

private:
  vtkISPH2FreeSurfaceDetector(const vtkISPH2FreeSurfaceDetector&) = delete;
  void operator=(const vtkISPH2FreeSurfaceDetector&) = delete;
};

#endif
