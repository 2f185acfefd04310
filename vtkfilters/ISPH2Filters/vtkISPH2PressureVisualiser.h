/**
 * @class   vtkISPH2PressureVisualiser
 * @brief   Particle pressure made visible: SPH interpolation onto an image, masked where
 *          there is no fluid, with normalised pressure, hydrostatic deviation and isobars.
 *
 * Input: a state of the data contract (vtkISPH2Source or vtkISPH2Step output, or any
 * vtkPolyData with point arrays pressure, mass and density; kind is used when present).
 * The particles (fluid only, unless FluidOnly is off) are interpolated with VTK's own
 * vtkSPHInterpolator onto a Resolution[0] x Resolution[1] image covering Bounds (default:
 * the particles' box grown by one smoothing length), with a 2D vtkSPHQuinticKernel or
 * vtkSPHCubicKernel (SetDimension(2)) of smoothing length SmoothingLength (default: the
 * input's field data smoothing_length, else 1.3 particle_spacing). The particle volumes are
 * mass / density, so the Shepard sum sum_j V_j W_ij is 1 inside the fluid; the pressure is
 * Shepard-normalised and the image points whose Shepard sum is below ShepardThreshold are
 * masked: fluid_mask = 0 and the derived arrays NaN there.
 *
 * Output 0 (vtkImageData, z = 0): point arrays pressure [Pa], shepard_sum, fluid_mask
 * (uint8 0/1) and, when the input's field data has a gravity vector: pressure_normalised =
 * p / (rho0 g H) and hydrostatic_deviation = p - rho0 g (z_s - z) [Pa], where z is the
 * elevation against gravity, z_s the fluid's highest particle plus half a spacing (the free
 * surface at rest), H the fluid depth (z_s down to the lowest particle minus half a spacing)
 * and rho0 the field data reference_density (else 1000). Field data: depth,
 * surface_elevation, gravity_magnitude when gravity exists.
 * Output 1 (vtkPolyData): NumberOfIsobars isobars of the masked pressure, evenly spaced
 * inside its range (mid-points of NumberOfIsobars equal bins), drawn only in cells whose
 * four points are fluid.
 */
#ifndef vtkISPH2PressureVisualiser_h
#define vtkISPH2PressureVisualiser_h

#include "ISPH2FiltersModule.h" // for export macro
#include "vtkAlgorithm.h"

class vtkImageData;
class vtkPolyData;

class ISPH2FILTERS_EXPORT vtkISPH2PressureVisualiser : public vtkAlgorithm
{
public:
  static vtkISPH2PressureVisualiser* New();
  vtkTypeMacro(vtkISPH2PressureVisualiser, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// VTK SPH kernels, in the order of the Kernel parameter.
  enum KernelType
  {
    QUINTIC = 0, ///< vtkSPHQuinticKernel, support 3h
    CUBIC = 1    ///< vtkSPHCubicKernel, support 2h
  };

  ///@{
  /// Image points in x and y (at least 2 each). Default 200 x 200.
  vtkSetVector2Macro(Resolution, int);
  vtkGetVector2Macro(Resolution, int);
  ///@}

  ///@{
  /// Image box (xmin, xmax, ymin, ymax) [m]. Default all 0: the particles' box grown by one
  /// smoothing length.
  vtkSetVector4Macro(Bounds, double);
  vtkGetVector4Macro(Bounds, double);
  ///@}

  ///@{
  /// Interpolation kernel (a KernelType). Default QUINTIC.
  vtkSetClampMacro(Kernel, int, QUINTIC, CUBIC);
  vtkGetMacro(Kernel, int);
  /// "quintic" or "cubic".
  const char* GetKernelAsString();
  ///@}

  ///@{
  /// Smoothing length h [m]. Default 0: the input's field data smoothing_length, else
  /// 1.3 times its particle_spacing.
  vtkSetClampMacro(SmoothingLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SmoothingLength, double);
  ///@}

  ///@{
  /// Shepard sum below which an image point is not fluid (dimensionless, [0, 1]).
  /// Default 0.5 (half a kernel support in the fluid: the free surface).
  vtkSetClampMacro(ShepardThreshold, double, 0.0, 1.0);
  vtkGetMacro(ShepardThreshold, double);
  ///@}

  ///@{
  /// Interpolate fluid particles only (kind 0), not the walls' extrapolated pressures.
  /// Default on.
  vtkSetMacro(FluidOnly, vtkTypeBool);
  vtkGetMacro(FluidOnly, vtkTypeBool);
  vtkBooleanMacro(FluidOnly, vtkTypeBool);
  ///@}

  ///@{
  /// Isobars on output 1 (0: none). Default 10.
  vtkSetClampMacro(NumberOfIsobars, int, 0, 1000);
  vtkGetMacro(NumberOfIsobars, int);
  ///@}

  /// Input data without a pipeline connection (a state).
  void SetInputData(vtkDataObject* input) { this->SetInputDataObject(0, input); }

  /// The image (output 0) and the isobars (output 1).
  vtkImageData* GetImageOutput();
  vtkPolyData* GetIsobarOutput();

  vtkTypeBool ProcessRequest(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

protected:
  vtkISPH2PressureVisualiser();
  ~vtkISPH2PressureVisualiser() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformationVector** inputVector, vtkInformationVector* outputVector);
  int RequestData(vtkInformationVector** inputVector, vtkInformationVector* outputVector);
  /// Shepard-normalised SPH interpolation of the particles onto the image.
  void Interpolate(vtkPolyData* particles, double h, vtkImageData* image);
  /// Mask, masked pressure and the gravity-derived arrays.
  void DeriveArrays(vtkPolyData* input, vtkPolyData* particles, double dx, vtkImageData* image);
  /// Isobars of the masked pressure on output 1.
  void MakeIsobars(vtkImageData* image, vtkPolyData* isobars);

  int Resolution[2] = { 200, 200 };
  double Bounds[4] = { 0.0, 0.0, 0.0, 0.0 };
  int Kernel = QUINTIC;
  double SmoothingLength = 0.0;
  double ShepardThreshold = 0.5;
  vtkTypeBool FluidOnly = 1;
  int NumberOfIsobars = 10;

private:
  vtkISPH2PressureVisualiser(const vtkISPH2PressureVisualiser&) = delete;
  void operator=(const vtkISPH2PressureVisualiser&) = delete;
};

#endif
