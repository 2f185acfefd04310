#include "vtkISPH2Source.h"

#include "vtkISPH2StateConversion.h"

#include "cases/case_loader.hpp"
#include "cases/scene_builder.hpp"

#include "vtkDemandDrivenPipeline.h"
#include "vtkInformation.h"
#include "vtkInformationStringKey.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <sstream>
#include <stdexcept>

vtkStandardNewMacro(vtkISPH2Source);

namespace
{
/// A string key that travels downstream with the pipeline information, through filters
/// that know nothing of it (ParaView puts a vtkPVPostFilter after every output port), as
/// vtkInformationDataObjectMetaDataKey does.
class CaseTomlKey : public vtkInformationStringKey
{
public:
  CaseTomlKey(const char* name, const char* location)
    : vtkInformationStringKey(name, location)
  {
  }
  void CopyDefaultInformation(
    vtkInformation* request, vtkInformation* fromInfo, vtkInformation* toInfo) override
  {
    if (request->Has(vtkDemandDrivenPipeline::REQUEST_INFORMATION()))
    {
      this->ShallowCopy(fromInfo, toInfo);
    }
  }
};
} // namespace

vtkInformationStringKey* vtkISPH2Source::CASE_TOML()
{
  // Made once and never deleted, like the keys of vtkInformationKeyMacro.
  static vtkInformationStringKey* key = new CaseTomlKey("CASE_TOML", "vtkISPH2Source");
  return key;
}

namespace
{
/// The command line's overrides for the source's parameters.
isph2::CaseOverrides Overrides(int preset, double dx, const std::vector<std::string>& sets)
{
  isph2::CaseOverrides o;
  if (preset == vtkISPH2Source::PRESET_ISPH2)
  {
    o.scheme_preset = "isph2";
  }
  else if (preset == vtkISPH2Source::PRESET_CONVENTIONAL)
  {
    o.scheme_preset = "conventional";
  }
  if (dx > 0.0)
  {
    std::ostringstream s;
    s.precision(17);
    s << "resolution.dx=" << dx;
    o.sets.push_back(s.str());
  }
  o.sets.insert(o.sets.end(), sets.begin(), sets.end());
  return o;
}

/// Loads the case; throws isph2::CaseError with the command line's message.
isph2::LoadedCase Load(const char* caseFile, const isph2::CaseOverrides& overrides)
{
  const std::string name = caseFile ? caseFile : "";
  if (name.empty())
  {
    throw isph2::CaseError("CaseFile is not set: give a case file or a built-in scene name");
  }
  const std::string path = isph2vtk::ResolveCasePath(name);
  if (path.empty())
  {
    throw isph2::CaseError(name + ": no such case file or built-in scene (scenes are in " +
      ISPH2_CASES_DIR + ")");
  }
  return isph2::loadCaseFile(path, overrides);
}
} // namespace

//------------------------------------------------------------------------------
vtkISPH2Source::vtkISPH2Source()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkISPH2Source::~vtkISPH2Source()
{
  this->SetCaseFile(nullptr);
}

//------------------------------------------------------------------------------
const char* vtkISPH2Source::GetSchemePresetAsString()
{
  switch (this->SchemePreset)
  {
    case PRESET_ISPH2:
      return "isph2";
    case PRESET_CONVENTIONAL:
      return "conventional";
    default:
      return "case";
  }
}

//------------------------------------------------------------------------------
void vtkISPH2Source::AddSetting(const char* setting)
{
  if (setting && *setting)
  {
    this->Settings.emplace_back(setting);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkISPH2Source::ClearSettings()
{
  if (!this->Settings.empty())
  {
    this->Settings.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkISPH2Source::GetNumberOfSettings()
{
  return static_cast<int>(this->Settings.size());
}

//------------------------------------------------------------------------------
const char* vtkISPH2Source::GetSetting(int index)
{
  return index >= 0 && index < this->GetNumberOfSettings() ? this->Settings[index].c_str()
                                                          : nullptr;
}

//------------------------------------------------------------------------------
int vtkISPH2Source::RequestInformation(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** vtkNotUsed(inputVector), vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Remove(CASE_TOML());
  try
  {
    const isph2::LoadedCase c = Load(this->CaseFile,
      Overrides(this->SchemePreset, this->ParticleSpacing, this->Settings));
    outInfo->Set(CASE_TOML(), c.effective_toml.c_str());
  }
  catch (const std::exception&)
  {
    // Reported once, by RequestData.
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkISPH2Source::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** vtkNotUsed(inputVector), vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  this->NumberOfParticles = 0;
  this->NumberOfFluidParticles = 0;
  try
  {
    const isph2::LoadedCase c = Load(this->CaseFile,
      Overrides(this->SchemePreset, this->ParticleSpacing, this->Settings));
    const isph2::ParticleSet particles = isph2::buildParticles(c.definition);
    isph2vtk::WriteState(particles, output);
    isph2vtk::WriteCaseFieldData(c.definition, c.effective_toml, output);
    this->NumberOfParticles = static_cast<vtkIdType>(particles.size());
    this->NumberOfFluidParticles = static_cast<vtkIdType>(isph2::countKinds(particles).fluid);
  }
  catch (const std::exception& e)
  {
    output->Initialize();
    vtkErrorMacro(<< e.what());
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkISPH2Source::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CaseFile: " << (this->CaseFile ? this->CaseFile : "(none)") << "\n";
  os << indent << "SchemePreset: " << this->GetSchemePresetAsString() << "\n";
  os << indent << "ParticleSpacing: " << this->ParticleSpacing << "\n";
  for (const std::string& s : this->Settings)
  {
    os << indent << "Setting: " << s << "\n";
  }
  os << indent << "NumberOfParticles: " << this->NumberOfParticles << "\n";
  os << indent << "NumberOfFluidParticles: " << this->NumberOfFluidParticles << "\n";
}
