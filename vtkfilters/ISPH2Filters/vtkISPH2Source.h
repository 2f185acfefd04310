/**
 * @class   vtkISPH2Source
 * @brief   The initial particles of an I-SPH(2) case, from a case file (the TOML the
 *          `isph2` command line reads) or a built-in scene name.
 *
 * CaseFile is a path to a case file, or a built-in scene name ("hydrostatic",
 * "rotating_square", "dam_break", "taylor_green", ...: the files in the source tree's
 * cases/ folder). SchemePreset, ParticleSpacing and the Settings list change the case
 * exactly as the command line's --scheme and --set do (`isph2 run --set
 * resolution.dx=0.02` is ParticleSpacing = 0.02), so the same checks and messages apply.
 *
 * Output (the data contract, docs/architecture.md section 3): a vtkPolyData with one vertex per
 * particle and the point arrays velocity and surface_normal (3 components, z = 0),
 * pressure, density, volume, mass, det_L, lambda_min (double), kind (int: 0 fluid, 1 wall,
 * 2 dummy, 3 piston) and free_surface (uint8); field data time, step, dt. Next to them,
 * field data for downstream filters: case_toml (the effective case document, which
 * vtkISPH2Step runs), case_name, particle_spacing, smoothing_length, reference_density
 * and gravity (only when the case has gravity). The effective TOML is also published in
 * the output information (CASE_TOML()) so that vtkISPH2Step knows its time steps before
 * any data flows.
 *
 * A case that cannot be loaded (missing file, unknown key, bad value) is a VTK error with
 * the core's message (as `isph2 run` prints it); the output is then empty.
 */
#ifndef vtkISPH2Source_h
#define vtkISPH2Source_h

#include "ISPH2FiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for the settings list
#include <vector> // for the settings list

class vtkInformationStringKey;

class ISPH2FILTERS_EXPORT vtkISPH2Source : public vtkPolyDataAlgorithm
{
public:
  static vtkISPH2Source* New();
  vtkTypeMacro(vtkISPH2Source, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Scheme presets, in the order of the SchemePreset parameter.
  enum SchemePresetType
  {
    PRESET_FROM_CASE = 0, ///< the case file's [scheme] preset
    PRESET_ISPH2 = 1,
    PRESET_CONVENTIONAL = 2
  };

  ///@{
  /// Case file path or built-in scene name. Default none (an error until set).
  vtkSetStringMacro(CaseFile);
  vtkGetStringMacro(CaseFile);
  ///@}

  ///@{
  /// Scheme preset (a SchemePresetType), as `isph2 run --scheme`. Default
  /// PRESET_FROM_CASE.
  vtkSetClampMacro(SchemePreset, int, PRESET_FROM_CASE, PRESET_CONVENTIONAL);
  vtkGetMacro(SchemePreset, int);
  /// "case", "isph2" or "conventional".
  const char* GetSchemePresetAsString();
  ///@}

  ///@{
  /// Particle spacing dx [m], as `--set resolution.dx=...`. Default 0: the case's.
  vtkSetClampMacro(ParticleSpacing, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ParticleSpacing, double);
  ///@}

  ///@{
  /// More case changes, each "section.key=value" as the command line's --set (applied
  /// after ParticleSpacing). Default none.
  void AddSetting(const char* setting);
  void ClearSettings();
  int GetNumberOfSettings();
  const char* GetSetting(int index);
  ///@}

  /// Particles of the last execution, all kinds and fluid only (0 after an error).
  vtkGetMacro(NumberOfParticles, vtkIdType);
  vtkGetMacro(NumberOfFluidParticles, vtkIdType);

  /// Output information key: the effective case TOML (set in RequestInformation).
  static vtkInformationStringKey* CASE_TOML();

protected:
  vtkISPH2Source();
  ~vtkISPH2Source() override;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* CaseFile = nullptr;
  int SchemePreset = PRESET_FROM_CASE;
  double ParticleSpacing = 0.0;
  std::vector<std::string> Settings;
  vtkIdType NumberOfParticles = 0;
  vtkIdType NumberOfFluidParticles = 0;

private:
  vtkISPH2Source(const vtkISPH2Source&) = delete;
  void operator=(const vtkISPH2Source&) = delete;
};

#endif
