/**
 * @class   vtkISPH2Step
 * @brief   Advances an I-SPH(2) state to the requested time: a time-aware filter, so
 *          ParaView's animation and UpdatePipeline(time=t) drive the simulation.
 *
 * Input: a state that follows the data contract (the output of vtkISPH2Source, or any
 * vtkPolyData with the point arrays velocity, pressure, density, volume, mass and kind, and
 * field data time/step/dt). The case that says how to advance it (physics, dt, scheme) is
 * CaseFile when set (a path or a built-in scene name, as vtkISPH2Source), else the input's:
 * vtkISPH2Source publishes its effective case document in its output information
 * (vtkISPH2Source::CASE_TOML()) and in the field data case_toml. Settings,
 * SchemePreset and the scheme-part parameters change that case as the command line's
 * --set and --scheme do; every part parameter defaults to -1, "case": the case's choice.
 *
 * Time: the output announces TIME_STEPS k * OutputInterval from 0 to EndTime (0 = the
 * case's [output] interval and [time] end). For a requested time t the filter steps with
 * the case's dt while the state's time is below t - dt/2, exactly like `isph2 run`, and
 * outputs that state (field data time is the simulated time; DATA_TIME_STEP is t).
 * It continues from its live simulation when t is ahead of it; a state it has output
 * before is served from a bounded cache (MaxCachedStates, least recently used evicted)
 * without stepping; otherwise it restarts, from the latest cached state before t when that
 * is exact (no density-invariance term alpha, no piston: the solver's only carried state
 * is then the particle set), else from the input. New input data (new arrays: a shallow
 * copy is the same data), or a change of CaseFile or of any parameter that changes the
 * effective case, discards the simulation and the cache.
 * Progress is reported per step (UpdateProgress); an abort stops at the current step.
 *
 * A numerical failure is a VTK error with the core's message (the one `isph2 run` prints),
 * and the output is the last good state. Bad input (missing or mistyped arrays, no points,
 * a case that does not load) is a VTK error with an empty output.
 *
 * Output: the state in the data contract with the case field data of vtkISPH2Source, and
 * the case's observables (observables.csv's columns but time) as one-value field arrays.
 */
#ifndef vtkISPH2Step_h
#define vtkISPH2Step_h

#include "ISPH2FiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // for std::unique_ptr
#include <string> // for the settings list
#include <vector> // for the settings list

class vtkPolyData;

class ISPH2FILTERS_EXPORT vtkISPH2Step : public vtkPolyDataAlgorithm
{
public:
  static vtkISPH2Step* New();
  vtkTypeMacro(vtkISPH2Step, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Scheme presets, in the order of the SchemePreset parameter (as vtkISPH2Source).
  enum SchemePresetType
  {
    PRESET_FROM_CASE = 0,
    PRESET_ISPH2 = 1,
    PRESET_CONVENTIONAL = 2
  };
  /// The value of every scheme-part parameter that keeps the case's choice.
  enum
  {
    FROM_CASE = -1
  };

  ///@{
  /// Case file path or built-in scene name. Default none: the input's case.
  vtkSetStringMacro(CaseFile);
  vtkGetStringMacro(CaseFile);
  ///@}

  ///@{
  /// Case changes, each "section.key=value" as --set. Default none.
  void AddSetting(const char* setting);
  void ClearSettings();
  int GetNumberOfSettings();
  const char* GetSetting(int index);
  ///@}

  ///@{
  /// Scheme preset (a SchemePresetType), as --scheme. Default PRESET_FROM_CASE.
  vtkSetClampMacro(SchemePreset, int, PRESET_FROM_CASE, PRESET_CONVENTIONAL);
  vtkGetMacro(SchemePreset, int);
  const char* GetSchemePresetAsString();
  ///@}

  ///@{
  /// PPE Laplacian: -1 case, 0 sph2, 1 morris, 2 composite, 3 exact (scheme.ppe_laplacian).
  /// Default -1.
  vtkSetClampMacro(PpeLaplacian, int, FROM_CASE, 3);
  vtkGetMacro(PpeLaplacian, int);
  const char* GetPpeLaplacianAsString();
  ///@}

  ///@{
  /// Divergence of v* in the PPE source: -1 case, 0 standard, 1 corrected, 2 near_surface,
  /// 3 adjoint, 4 adjoint_difference, 5 adjoint_consistent, 6 adjoint_interior, 7 compatible
  /// (scheme.divergence). Default -1.
  vtkSetClampMacro(Divergence, int, FROM_CASE, 7);
  vtkGetMacro(Divergence, int);
  const char* GetDivergenceAsString();
  ///@}

  ///@{
  /// Pressure gradient form: -1 case, 0 difference, 1 symmetric
  /// (scheme.pressure_gradient). Default -1.
  vtkSetClampMacro(PressureGradient, int, FROM_CASE, 1);
  vtkGetMacro(PressureGradient, int);
  const char* GetPressureGradientAsString();
  ///@}

  ///@{
  /// Kernel gradient of the difference form: -1 case, 0 standard, 1 corrected, 2 sph2,
  /// 3 compatible (scheme.gradient_kernel). Default -1.
  vtkSetClampMacro(GradientKernel, int, FROM_CASE, 4);
  vtkGetMacro(GradientKernel, int);
  const char* GetGradientKernelAsString();
  ///@}

  ///@{
  /// Laplacian of the viscous term: -1 case, 0 sph2, 1 morris (scheme.viscous_laplacian).
  /// Default -1.
  vtkSetClampMacro(ViscousLaplacian, int, FROM_CASE, 1);
  vtkGetMacro(ViscousLaplacian, int);
  const char* GetViscousLaplacianAsString();
  ///@}

  ///@{
  /// Free-surface detector: -1 case, 0 marrone, 1 marrone+det, 2 det, 3 none
  /// (scheme.surface.method). Default -1.
  vtkSetClampMacro(SurfaceMethod, int, FROM_CASE, 3);
  vtkGetMacro(SurfaceMethod, int);
  const char* GetSurfaceMethodAsString();
  ///@}

  ///@{
  /// PPE solver: -1 case, 0 bicgstab_ilut, 1 bicgstab_diagonal, 2 umfpack, 3 bicgstab_ilu0,
  /// 4 cholmod, 5 gmres_amg, 6 bicgstab_amg (5, 6: builds with hypre only)
  /// (solver.type).
  /// Default -1.
  vtkSetClampMacro(LinearSolver, int, FROM_CASE, 6);
  vtkGetMacro(LinearSolver, int);
  const char* GetLinearSolverAsString();
  ///@}

  ///@{
  /// Particle shifting: -1 case, 0 off, 1 on (scheme.shifting.enabled). Default -1.
  vtkSetClampMacro(Shifting, int, FROM_CASE, 1);
  vtkGetMacro(Shifting, int);
  const char* GetShiftingAsString();
  ///@}

  ///@{
  /// How the projection is applied: -1 case, 0 single, 1 quadratic, 2 quartic
  /// (scheme.projection).
  /// Default -1.
  vtkSetClampMacro(Projection, int, FROM_CASE, 2);
  vtkGetMacro(Projection, int);
  const char* GetProjectionAsString();
  ///@}

  ///@{
  /// The noise damping [1/s] (scheme.noise_damping: a dissipative stabilisation, 0 off, the
  /// paper's scheme; the I-SPH(2) preset's is 4, biharmonic). Default -1: the case's.
  vtkSetClampMacro(NoiseDamping, double, -1.0, VTK_DOUBLE_MAX);
  vtkGetMacro(NoiseDamping, double);
  ///@}

  ///@{
  /// The noise damping's operator: -1 case, 0 viscous, 1 biharmonic
  /// (scheme.noise_damping_form). Default -1.
  vtkSetClampMacro(NoiseDampingForm, int, FROM_CASE, 1);
  vtkGetMacro(NoiseDampingForm, int);
  const char* GetNoiseDampingFormAsString();
  ///@}

  ///@{
  /// Simulated seconds between announced time steps [s]. Default 0: the case's
  /// [output] interval.
  vtkSetClampMacro(OutputInterval, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(OutputInterval, double);
  ///@}

  ///@{
  /// Last announced time [s]. Default 0: the case's [time] end.
  vtkSetClampMacro(EndTime, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(EndTime, double);
  ///@}

  ///@{
  /// Most states kept for going back in time (0: none). Default 16. Each costs about
  /// 98 bytes per particle.
  vtkSetClampMacro(MaxCachedStates, int, 0, VTK_INT_MAX);
  vtkGetMacro(MaxCachedStates, int);
  ///@}

  ///@{
  /// Counters since construction: solver steps taken, simulations (re)started, requests
  /// served from the cache.
  vtkGetMacro(NumberOfStepsTaken, vtkIdType);
  vtkGetMacro(NumberOfRestarts, vtkIdType);
  vtkGetMacro(NumberOfCacheHits, vtkIdType);
  ///@}

  /// States in the cache now, and the bytes their arrays hold.
  int GetNumberOfCachedStates();
  vtkIdType GetCacheMemoryBytes();

protected:
  vtkISPH2Step();
  ~vtkISPH2Step() override;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  /// Rebuilds the run when the effective case or the input changed; false after an error.
  bool Prepare(vtkInformation* inInfo, vtkPolyData* input);

  char* CaseFile = nullptr;
  std::vector<std::string> Settings;
  int SchemePreset = PRESET_FROM_CASE;
  int PpeLaplacian = FROM_CASE;
  int Divergence = FROM_CASE;
  int PressureGradient = FROM_CASE;
  int GradientKernel = FROM_CASE;
  int ViscousLaplacian = FROM_CASE;
  int SurfaceMethod = FROM_CASE;
  int LinearSolver = FROM_CASE;
  int Shifting = FROM_CASE;
  int Projection = FROM_CASE;
  double NoiseDamping = -1.0;
  int NoiseDampingForm = FROM_CASE;
  double OutputInterval = 0.0;
  double EndTime = 0.0;
  int MaxCachedStates = 16;
  vtkIdType NumberOfStepsTaken = 0;
  vtkIdType NumberOfRestarts = 0;
  vtkIdType NumberOfCacheHits = 0;

private:
  vtkISPH2Step(const vtkISPH2Step&) = delete;
  void operator=(const vtkISPH2Step&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
