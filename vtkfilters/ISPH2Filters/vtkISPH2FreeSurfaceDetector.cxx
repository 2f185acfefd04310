#include "vtkISPH2FreeSurfaceDetector.h"

#include "vtkISPH2Conversion.h"

#include "particles/fields.hpp"
#include "surface/free_surface.hpp"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <stdexcept>

vtkStandardNewMacro(vtkISPH2FreeSurfaceDetector);

// Method is stored as the core's enum value; keep the two orders in step.
static_assert(static_cast<int>(isph2::SurfaceMethod::Marrone) ==
    vtkISPH2FreeSurfaceDetector::MARRONE);
static_assert(static_cast<int>(isph2::SurfaceMethod::MarroneDet) ==
    vtkISPH2FreeSurfaceDetector::MARRONE_DET);
static_assert(static_cast<int>(isph2::SurfaceMethod::Det) == vtkISPH2FreeSurfaceDetector::DET);

namespace
{
void AddResults(vtkPolyData* output, const isph2::FreeSurfaceAnalysis& a)
{
  namespace field = isph2::field;
  const auto& flags = a.surface.free_surface;
  auto fs = vtkSmartPointer<vtkUnsignedCharArray>::New();
  fs->SetName(field::free_surface);
  fs->SetNumberOfTuples(static_cast<vtkIdType>(flags.size()));
  for (std::size_t i = 0; i < flags.size(); ++i)
  {
    fs->SetValue(static_cast<vtkIdType>(i), flags[i]);
  }
  vtkPointData* pd = output->GetPointData();
  pd->AddArray(fs);
  isph2vtk::AddScalarArray(pd, field::det_L, a.det_L);
  isph2vtk::AddScalarArray(pd, field::lambda_min, a.lambda_min);
  isph2vtk::AddVectorArray(pd, field::surface_normal, a.surface.normal);
  pd->SetActiveScalars(field::free_surface);

  vtkFieldData* fd = output->GetFieldData();
  isph2vtk::SetFieldCount(fd, "surface_count", a.surface.surface_count);
  isph2vtk::SetFieldCount(fd, "surface_by_lambda", a.surface.by_lambda);
  isph2vtk::SetFieldCount(fd, "surface_by_scan", a.surface.by_scan);
  isph2vtk::SetFieldCount(fd, "surface_by_det", a.surface.by_det);
  isph2vtk::SetFieldCount(fd, "L_fallback_count", a.L_fallback_count);
}
} // namespace

//------------------------------------------------------------------------------
vtkISPH2FreeSurfaceDetector::vtkISPH2FreeSurfaceDetector()
{
  const isph2::SurfaceSettings defaults{};
  this->Method = static_cast<int>(defaults.method);
  this->LambdaSurface = defaults.lambda_surface;
  this->LambdaInterior = defaults.lambda_interior;
  this->DetSurface = defaults.det_surface;
  this->ScanRadiusFactor = defaults.scan_radius_factor;
}

//------------------------------------------------------------------------------
const char* vtkISPH2FreeSurfaceDetector::GetMethodAsString()
{
  switch (this->Method)
  {
    case MARRONE:
      return "marrone";
    case MARRONE_DET:
      return "marrone+det";
    default:
      return "det";
  }
}

//------------------------------------------------------------------------------
int vtkISPH2FreeSurfaceDetector::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  this->SurfaceCount = 0;

  isph2vtk::PointCloud cloud;
  const std::string error = isph2vtk::ReadPointCloud(this, input, cloud);
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return 1; // empty output; the error has been reported
  }
  isph2::SurfaceSettings surface;
  surface.method = static_cast<isph2::SurfaceMethod>(this->Method);
  surface.lambda_surface = this->LambdaSurface;
  surface.lambda_interior = this->LambdaInterior;
  surface.det_surface = this->DetSurface;
  surface.scan_radius_factor = this->ScanRadiusFactor;
  try
  {
    const isph2::FreeSurfaceAnalysis a =
      isph2::analyseFreeSurface(cloud.positions, cloud.volume, cloud.settings, surface);
    output->ShallowCopy(input);
    AddResults(output, a);
    this->SurfaceCount = static_cast<vtkIdType>(a.surface.surface_count);
  }
  catch (const std::exception& e)
  {
    output->Initialize();
    vtkErrorMacro(<< "free-surface detection failed: " << e.what());
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkISPH2FreeSurfaceDetector::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << this->GetMethodAsString() << "\n";
  os << indent << "LambdaSurface: " << this->LambdaSurface << "\n";
  os << indent << "LambdaInterior: " << this->LambdaInterior << "\n";
  os << indent << "DetSurface: " << this->DetSurface << "\n";
  os << indent << "ScanRadiusFactor: " << this->ScanRadiusFactor << "\n";
  os << indent << "SurfaceCount: " << this->SurfaceCount << "\n";
}
