#include "vtkISPH2Step.h"

#include "vtkISPH2Source.h"
#include "vtkISPH2StateConversion.h"
#include "vtkISPH2StateRunner.h"

#include "cases/case_loader.hpp"
#include "solver/observables.hpp"

#include "vtkAbstractArray.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

vtkStandardNewMacro(vtkISPH2Step);

namespace
{
/// The scheme parts, in the order of the part parameters; value i of a part is the core's
/// enum value i, named by the core's own name functions (so the names cannot drift).
enum Part
{
  PPE_LAPLACIAN,
  DIVERGENCE,
  PRESSURE_GRADIENT,
  GRADIENT_KERNEL,
  VISCOUS_LAPLACIAN,
  SURFACE_METHOD,
  LINEAR_SOLVER,
  SHIFTING,
  PROJECTION,
  NOISE_DAMPING_FORM,
  PART_COUNT
};

constexpr std::array<const char*, PART_COUNT> PartKeys = { "scheme.ppe_laplacian",
  "scheme.divergence", "scheme.pressure_gradient", "scheme.gradient_kernel",
  "scheme.viscous_laplacian", "scheme.surface.method", "solver.type",
  "scheme.shifting.enabled", "scheme.projection", "scheme.noise_damping_form" };

template <class E>
std::vector<std::string> Names(int count, std::string (*nameOf)(E))
{
  std::vector<std::string> names;
  for (int i = 0; i < count; ++i)
  {
    names.push_back(nameOf(static_cast<E>(i)));
  }
  return names;
}

const std::vector<std::string>& PartNames(int part)
{
  static const std::array<std::vector<std::string>, PART_COUNT> names = {
    Names<isph2::PpeLaplacian>(4, isph2::name), Names<isph2::DivergenceForm>(8, isph2::name),
    Names<isph2::PressureGradientForm>(2, isph2::name),
    Names<isph2::GradientKernel>(5, isph2::name), Names<isph2::ViscousLaplacian>(2, isph2::name),
    Names<isph2::SurfaceMethod>(4, isph2::surfaceMethodName),
    Names<isph2::LinearSolverKind>(7, isph2::name), { "off", "on" },
    Names<isph2::ProjectionForm>(3, isph2::name), Names<isph2::NoiseDampingForm>(2, isph2::name)
  };
  return names[part];
}

const char* PartName(int part, int value)
{
  const auto& names = PartNames(part);
  return value >= 0 && value < static_cast<int>(names.size()) ? names[value].c_str() : "case";
}

/// The --set line for a part parameter (shifting is a TOML bool).
std::string PartSetting(int part, int value)
{
  const std::string v = part == SHIFTING ? (value ? "true" : "false") : PartName(part, value);
  return std::string(PartKeys[part]) + "=" + v;
}

const char* PresetName(int preset)
{
  return preset == vtkISPH2Step::PRESET_ISPH2 ? "isph2"
    : preset == vtkISPH2Step::PRESET_CONVENTIONAL ? "conventional"
                                                  : "case";
}

void AddObservables(const isph2::CaseDefinition& def, const isph2::ParticleSet& s,
  vtkFieldData* fd)
{
  const std::vector<std::string> columns = isph2::observableColumns(def);
  const std::vector<double> row = isph2::observe(def, s);
  for (std::size_t i = 1; i < columns.size() && i < row.size(); ++i) // 0 is the time
  {
    auto a = vtkSmartPointer<vtkDoubleArray>::New();
    a->SetName(columns[i].c_str());
    a->InsertNextValue(row[i]);
    fd->AddArray(a);
  }
}
} // namespace

/// The run and what it was built from.
struct vtkISPH2Step::Internals
{
  isph2vtk::StateRunner Runner;
  std::string Key;          ///< effective case TOML + input identity of the runner
  std::string EffectiveToml;
  vtkTimeStamp SetupTime;   ///< when Key was last checked
};

//------------------------------------------------------------------------------
vtkISPH2Step::vtkISPH2Step()
  : Internal(new Internals)
{
}

//------------------------------------------------------------------------------
vtkISPH2Step::~vtkISPH2Step()
{
  this->SetCaseFile(nullptr);
}

//------------------------------------------------------------------------------
void vtkISPH2Step::AddSetting(const char* setting)
{
  if (setting && *setting)
  {
    this->Settings.emplace_back(setting);
    this->Modified();
  }
}

void vtkISPH2Step::ClearSettings()
{
  if (!this->Settings.empty())
  {
    this->Settings.clear();
    this->Modified();
  }
}

int vtkISPH2Step::GetNumberOfSettings()
{
  return static_cast<int>(this->Settings.size());
}

const char* vtkISPH2Step::GetSetting(int index)
{
  return index >= 0 && index < this->GetNumberOfSettings() ? this->Settings[index].c_str()
                                                          : nullptr;
}

//------------------------------------------------------------------------------
const char* vtkISPH2Step::GetSchemePresetAsString()
{
  return PresetName(this->SchemePreset);
}
const char* vtkISPH2Step::GetPpeLaplacianAsString()
{
  return PartName(PPE_LAPLACIAN, this->PpeLaplacian);
}
const char* vtkISPH2Step::GetDivergenceAsString()
{
  return PartName(DIVERGENCE, this->Divergence);
}
const char* vtkISPH2Step::GetPressureGradientAsString()
{
  return PartName(PRESSURE_GRADIENT, this->PressureGradient);
}
const char* vtkISPH2Step::GetGradientKernelAsString()
{
  return PartName(GRADIENT_KERNEL, this->GradientKernel);
}
const char* vtkISPH2Step::GetViscousLaplacianAsString()
{
  return PartName(VISCOUS_LAPLACIAN, this->ViscousLaplacian);
}
const char* vtkISPH2Step::GetSurfaceMethodAsString()
{
  return PartName(SURFACE_METHOD, this->SurfaceMethod);
}
const char* vtkISPH2Step::GetLinearSolverAsString()
{
  return PartName(LINEAR_SOLVER, this->LinearSolver);
}
const char* vtkISPH2Step::GetShiftingAsString()
{
  return PartName(SHIFTING, this->Shifting);
}
const char* vtkISPH2Step::GetProjectionAsString()
{
  return PartName(PROJECTION, this->Projection);
}
const char* vtkISPH2Step::GetNoiseDampingFormAsString()
{
  return PartName(NOISE_DAMPING_FORM, this->NoiseDampingForm);
}

//------------------------------------------------------------------------------
int vtkISPH2Step::GetNumberOfCachedStates()
{
  return this->Internal->Runner.CachedStates();
}

vtkIdType vtkISPH2Step::GetCacheMemoryBytes()
{
  return static_cast<vtkIdType>(this->Internal->Runner.CacheBytes());
}

//------------------------------------------------------------------------------
namespace
{
/// The command line's overrides for the step's parameters: Settings, then the preset and
/// the parts (so that explicit parameters win).
isph2::CaseOverrides Overrides(vtkISPH2Step* self, const std::vector<std::string>& settings)
{
  isph2::CaseOverrides o;
  o.sets = settings;
  if (self->GetSchemePreset() != vtkISPH2Step::PRESET_FROM_CASE)
  {
    o.scheme_preset = PresetName(self->GetSchemePreset());
  }
  const std::array<int, PART_COUNT> values = { self->GetPpeLaplacian(), self->GetDivergence(),
    self->GetPressureGradient(), self->GetGradientKernel(), self->GetViscousLaplacian(),
    self->GetSurfaceMethod(), self->GetLinearSolver(), self->GetShifting(),
    self->GetProjection(), self->GetNoiseDampingForm() };
  for (int part = 0; part < PART_COUNT; ++part)
  {
    if (values[part] != vtkISPH2Step::FROM_CASE)
    {
      o.sets.push_back(PartSetting(part, values[part]));
    }
  }
  if (self->GetNoiseDamping() >= 0.0)
  {
    std::ostringstream s;
    s.precision(17);
    s << "scheme.noise_damping=" << self->GetNoiseDamping();
    o.sets.push_back(s.str());
  }
  return o;
}

/// What the input's data is: its arrays and their modification times. Shallow copies keep
/// both (ParaView re-executes the post filter after the source with every time request,
/// which gives the step a new data object but the same arrays), new data does not.
std::string InputIdentity(vtkPolyData* input)
{
  std::ostringstream id;
  const auto add = [&id](vtkAbstractArray* a) {
    if (a)
    {
      id << a << ":" << a->GetMTime() << " ";
    }
  };
  add(input->GetPoints() ? input->GetPoints()->GetData() : nullptr);
  for (int k = 0; k < input->GetPointData()->GetNumberOfArrays(); ++k)
  {
    add(input->GetPointData()->GetAbstractArray(k));
  }
  for (int k = 0; k < input->GetFieldData()->GetNumberOfArrays(); ++k)
  {
    add(input->GetFieldData()->GetAbstractArray(k));
  }
  return id.str();
}

/// The case: CaseFile, else the document vtkISPH2Source published (information key, or
/// field data when other filters stand in between). Throws isph2::CaseError.
isph2::LoadedCase LoadCase(const char* caseFile, vtkInformation* inInfo, vtkPolyData* input,
  const isph2::CaseOverrides& overrides)
{
  if (caseFile && *caseFile)
  {
    const std::string path = isph2vtk::ResolveCasePath(caseFile);
    if (path.empty())
    {
      throw isph2::CaseError(std::string(caseFile) + ": no such case file or built-in scene");
    }
    return isph2::loadCaseFile(path, overrides);
  }
  std::string text;
  if (inInfo && inInfo->Has(vtkISPH2Source::CASE_TOML()))
  {
    text = inInfo->Get(vtkISPH2Source::CASE_TOML());
  }
  if (text.empty())
  {
    text = isph2vtk::ReadCaseToml(input);
  }
  if (text.empty())
  {
    throw isph2::CaseError("no case: set CaseFile, or give an input made by ISPH2Source (its "
                           "field data case_toml holds the case)");
  }
  return isph2::loadCaseText(text, "the input's case", overrides);
}
} // namespace

//------------------------------------------------------------------------------
int vtkISPH2Step::RequestInformation(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  isph2::CaseDefinition def;
  try
  {
    def = LoadCase(this->CaseFile, inputVector[0]->GetInformationObject(0), nullptr,
      Overrides(this, this->Settings))
            .definition;
  }
  catch (const std::exception&)
  {
    return 1; // no time steps yet; RequestData reports what is wrong
  }
  const double interval = this->OutputInterval > 0.0 ? this->OutputInterval : def.output.interval;
  const double end = this->EndTime > 0.0 ? this->EndTime : def.time.end_time;
  std::vector<double> times;
  const double count = interval > 0.0 ? std::floor(end / interval + 1e-9) : 0.0;
  for (double k = 0; k <= std::min(count, 1e5); ++k)
  {
    times.push_back(k * interval);
  }
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(),
    static_cast<int>(times.size()));
  const double range[2] = { 0.0, times.back() };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  return 1;
}

//------------------------------------------------------------------------------
int vtkISPH2Step::RequestUpdateExtent(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* vtkNotUsed(outputVector))
{
  // The input is the start state whatever the time: a time-dependent input (a reader)
  // would otherwise change, and restart the run, with every frame.
  inputVector[0]->GetInformationObject(0)->Remove(
    vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  return 1;
}

//------------------------------------------------------------------------------
int vtkISPH2Step::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  Internals& in = *this->Internal;
  try
  {
    if (!this->Prepare(inInfo, input))
    {
      return 1;
    }
    in.Runner.SetCacheLimit(this->MaxCachedStates);
    const double t = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
      ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
      : -VTK_DOUBLE_MAX; // no time requested: the input state
    const isph2vtk::AdvanceResult r = in.Runner.AdvanceTo(t, [this](double done) {
      this->UpdateProgress(std::min(std::max(done, 0.0), 1.0));
      return this->CheckAbort();
    });
    this->NumberOfStepsTaken += r.steps;
    this->NumberOfRestarts += r.restarted ? 1 : 0;
    this->NumberOfCacheHits += r.from_cache ? 1 : 0;
    isph2vtk::WriteState(*r.state, output);
    isph2vtk::WriteCaseFieldData(in.Runner.Definition(), in.EffectiveToml, output);
    AddObservables(in.Runner.Definition(), *r.state, output->GetFieldData());
    // DATA_TIME_STEP is the requested time so that the pipeline does not re-execute for
    // it; an unfinished (failed or aborted) request keeps the time it reached.
    const bool done = r.failure.empty() && !r.aborted;
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(),
      done && t > -VTK_DOUBLE_MAX ? t : r.state->time);
    if (!r.failure.empty())
    {
      vtkErrorMacro(<< r.failure << "; the output is the last good state (step "
                    << r.state->step << ", t = " << r.state->time << " s)");
    }
    else if (r.aborted)
    {
      vtkWarningMacro(<< "aborted at step " << r.state->step << ", t = " << r.state->time << " s");
    }
  }
  catch (const std::exception& e)
  {
    output->Initialize();
    in.Key.clear(); // rebuild on the next request
    vtkErrorMacro(<< e.what());
  }
  return 1;
}

//------------------------------------------------------------------------------
bool vtkISPH2Step::Prepare(vtkInformation* inInfo, vtkPolyData* input)
{
  Internals& in = *this->Internal;
  if (input->GetNumberOfPoints() == 0)
  {
    // Said first: an empty input usually means an upstream error, which also loses the case.
    in.Key.clear();
    vtkErrorMacro(<< "the input has no points (number of points = 0)");
    return false;
  }
  if (!in.Key.empty() && this->GetMTime() < in.SetupTime && input->GetMTime() < in.SetupTime)
  {
    return true; // nothing changed since the last check
  }
  const isph2::LoadedCase c = LoadCase(this->CaseFile, inInfo, input,
    Overrides(this, this->Settings));
  // An adaptive dt lands on the case's output times: make those the animation times.
  isph2::CaseDefinition def = c.definition;
  if (def.time.adaptive && this->OutputInterval > 0.0)
  {
    def.output.interval = this->OutputInterval;
  }
  const std::string key = c.effective_toml + "\n# input " + InputIdentity(input) +
    "\n# landing interval " + std::to_string(def.output.interval);
  in.SetupTime.Modified();
  if (key == in.Key)
  {
    return true;
  }
  isph2::ParticleSet state;
  const std::string error = isph2vtk::ReadState(input, state);
  if (!error.empty())
  {
    in.Key.clear();
    vtkErrorMacro(<< error);
    return false;
  }
  in.Runner.Reset(def, std::move(state));
  in.EffectiveToml = c.effective_toml;
  in.Key = key;
  return true;
}

//------------------------------------------------------------------------------
void vtkISPH2Step::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CaseFile: " << (this->CaseFile ? this->CaseFile : "(input's case)") << "\n";
  for (const std::string& s : this->Settings)
  {
    os << indent << "Setting: " << s << "\n";
  }
  os << indent << "SchemePreset: " << this->GetSchemePresetAsString() << "\n";
  os << indent << "PpeLaplacian: " << this->GetPpeLaplacianAsString() << "\n";
  os << indent << "Divergence: " << this->GetDivergenceAsString() << "\n";
  os << indent << "PressureGradient: " << this->GetPressureGradientAsString() << "\n";
  os << indent << "GradientKernel: " << this->GetGradientKernelAsString() << "\n";
  os << indent << "ViscousLaplacian: " << this->GetViscousLaplacianAsString() << "\n";
  os << indent << "SurfaceMethod: " << this->GetSurfaceMethodAsString() << "\n";
  os << indent << "LinearSolver: " << this->GetLinearSolverAsString() << "\n";
  os << indent << "Shifting: " << this->GetShiftingAsString() << "\n";
  os << indent << "Projection: " << this->GetProjectionAsString() << "\n";
  os << indent << "NoiseDampingForm: " << this->GetNoiseDampingFormAsString() << "\n";
  os << indent << "NoiseDamping: " << this->NoiseDamping << "\n";
  os << indent << "OutputInterval: " << this->OutputInterval << "\n";
  os << indent << "EndTime: " << this->EndTime << "\n";
  os << indent << "MaxCachedStates: " << this->MaxCachedStates << "\n";
  os << indent << "NumberOfStepsTaken: " << this->NumberOfStepsTaken << "\n";
  os << indent << "NumberOfRestarts: " << this->NumberOfRestarts << "\n";
  os << indent << "NumberOfCacheHits: " << this->NumberOfCacheHits << "\n";
}
