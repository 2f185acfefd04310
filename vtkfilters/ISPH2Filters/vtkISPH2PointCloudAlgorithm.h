/**
 * @class   vtkISPH2PointCloudAlgorithm
 * @brief   Base of the ISPH2 filters that treat a vtkPolyData point cloud as 2D SPH
 *          particles: spacing, smoothing length and kernel.
 *
 * The points' x and y are the particle positions (z is ignored). The particle volumes are
 * the point array `volume` when the input has one, else ParticleSpacing^2. The smoothing
 * length is SmoothingLength, or HOverDx * ParticleSpacing when SmoothingLength is 0.
 * Kernels are the 2D-normalised Wendland C2 (Wendland 1995), cubic B-spline (Monaghan &
 * Lattanzio 1985) and quintic spline (Morris 1996), as in Ricci et al. (I-SPH(2)).
 *
 * The defaults are those of the numerical core (isph2::PointCloudSettings{}).
 */
#ifndef vtkISPH2PointCloudAlgorithm_h
#define vtkISPH2PointCloudAlgorithm_h

#include "ISPH2FiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class ISPH2FILTERS_EXPORT vtkISPH2PointCloudAlgorithm : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkISPH2PointCloudAlgorithm, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Kernels, in the order of the Kernel parameter.
  enum KernelType
  {
    WENDLAND_C2 = 0,
    CUBIC_SPLINE = 1,
    QUINTIC_SPLINE = 2
  };

  ///@{
  /**
   * Particle spacing dx [m]. Default 0: it must then be replaced by a positive value,
   * unless the input has a `volume` point array and SmoothingLength is set.
   */
  vtkSetClampMacro(ParticleSpacing, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ParticleSpacing, double);
  ///@}

  ///@{
  /// Smoothing length h [m]. Default 0, meaning h = HOverDx * ParticleSpacing.
  vtkSetClampMacro(SmoothingLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SmoothingLength, double);
  ///@}

  ///@{
  /// Ratio h / dx used when SmoothingLength is 0 (dimensionless). Default 1.3.
  vtkSetClampMacro(HOverDx, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(HOverDx, double);
  ///@}

  ///@{
  /// Kernel (a KernelType). Default WENDLAND_C2.
  vtkSetClampMacro(Kernel, int, WENDLAND_C2, QUINTIC_SPLINE);
  vtkGetMacro(Kernel, int);
  void SetKernelToWendlandC2() { this->SetKernel(WENDLAND_C2); }
  void SetKernelToCubicSpline() { this->SetKernel(CUBIC_SPLINE); }
  void SetKernelToQuinticSpline() { this->SetKernel(QUINTIC_SPLINE); }
  /// The core's kernel name: "wendland_c2", "cubic_spline" or "quintic_spline".
  const char* GetKernelAsString();
  /// Sets the kernel by its core name; an unknown name is an error and changes nothing.
  void SetKernelByName(const char* name);
  ///@}

protected:
  vtkISPH2PointCloudAlgorithm();
  ~vtkISPH2PointCloudAlgorithm() override = default;

  double ParticleSpacing;
  double SmoothingLength;
  double HOverDx;
  int Kernel;

private:
  vtkISPH2PointCloudAlgorithm(const vtkISPH2PointCloudAlgorithm&) = delete;
  void operator=(const vtkISPH2PointCloudAlgorithm&) = delete;
};

#endif
