#include "vtkISPH2PressureVisualiser.h"

#include "vtkISPH2StateConversion.h"

#include "particles/fields.hpp"

#include "vtkContourFilter.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSPHCubicKernel.h"
#include "vtkSPHInterpolator.h"
#include "vtkSPHQuinticKernel.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkThreshold.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

vtkStandardNewMacro(vtkISPH2PressureVisualiser);

namespace
{
namespace field = isph2::field;
constexpr const char* ShepardSum = "shepard_sum";
constexpr const char* FluidMask = "fluid_mask";

double FieldScalar(vtkPolyData* pd, const char* name, double fallback)
{
  vtkDataArray* a = pd->GetFieldData()->GetArray(name);
  return a && a->GetNumberOfTuples() > 0 ? a->GetComponent(0, 0) : fallback;
}

/// The particles to interpolate: points with pressure, mass and density (doubles).
std::string ExtractParticles(vtkPolyData* input, bool fluidOnly, vtkPolyData* out)
{
  if (!input || input->GetNumberOfPoints() == 0)
  {
    return "the input has no points (number of points = 0)";
  }
  vtkPointData* pd = input->GetPointData();
  const char* names[3] = { field::pressure, field::mass, field::density };
  vtkDataArray* arrays[3];
  for (int k = 0; k < 3; ++k)
  {
    arrays[k] = pd->GetArray(names[k]);
    std::ostringstream msg;
    if (!arrays[k])
    {
      msg << "the input has no numeric '" << names[k]
          << "' point array (pressure, mass and density are needed)";
      return msg.str();
    }
    if (arrays[k]->GetNumberOfComponents() != 1)
    {
      msg << "point array '" << names[k] << "' has " << arrays[k]->GetNumberOfComponents()
          << " components; a scalar (1 component) is needed";
      return msg.str();
    }
  }
  vtkDataArray* kind = fluidOnly ? pd->GetArray(field::kind) : nullptr;
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  vtkSmartPointer<vtkDoubleArray> values[3];
  for (int k = 0; k < 3; ++k)
  {
    values[k] = vtkSmartPointer<vtkDoubleArray>::New();
    values[k]->SetName(names[k]);
  }
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    if (kind && kind->GetComponent(i, 0) != 0.0)
    {
      continue;
    }
    double p[3];
    input->GetPoint(i, p);
    points->InsertNextPoint(p[0], p[1], 0.0);
    for (int k = 0; k < 3; ++k)
    {
      values[k]->InsertNextValue(arrays[k]->GetComponent(i, 0));
    }
  }
  if (points->GetNumberOfPoints() == 0)
  {
    return "the input has no fluid particles (kind = 0)";
  }
  out->SetPoints(points);
  for (auto& v : values)
  {
    out->GetPointData()->AddArray(v);
  }
  return {};
}

/// The gravity-derived arrays; false when the input has no gravity.
struct Hydrostatics
{
  double g = 0.0, rho = 1000.0, surface = 0.0, depth = 0.0;
  double ux = 0.0, uy = 0.0; ///< unit vector against gravity ("up")
  double Elevation(const double p[3]) const { return this->ux * p[0] + this->uy * p[1]; }
};

bool ReadHydrostatics(vtkPolyData* input, vtkPolyData* particles, double dx, Hydrostatics& h)
{
  vtkDataArray* g = input->GetFieldData()->GetArray(isph2vtk::extra::gravity);
  if (!g || g->GetNumberOfTuples() < 1 || g->GetNumberOfComponents() < 2)
  {
    return false;
  }
  h.g = std::hypot(g->GetComponent(0, 0), g->GetComponent(0, 1));
  if (!(h.g > 0.0))
  {
    return false;
  }
  h.ux = -g->GetComponent(0, 0) / h.g;
  h.uy = -g->GetComponent(0, 1) / h.g;
  h.rho = FieldScalar(input, isph2vtk::extra::reference_density, 1000.0);
  double lo = std::numeric_limits<double>::max(), hi = -lo;
  for (vtkIdType i = 0; i < particles->GetNumberOfPoints(); ++i)
  {
    double p[3];
    particles->GetPoint(i, p);
    lo = std::min(lo, h.Elevation(p));
    hi = std::max(hi, h.Elevation(p));
  }
  h.surface = hi + 0.5 * dx;
  h.depth = hi - lo + dx;
  return true;
}

vtkSmartPointer<vtkDoubleArray> NewArray(const char* name, vtkIdType n)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfTuples(n);
  return a;
}

void AddFieldValue(vtkFieldData* fd, const char* name, double value)
{
  auto a = NewArray(name, 1);
  a->SetValue(0, value);
  fd->AddArray(a);
}
} // namespace

//------------------------------------------------------------------------------
vtkISPH2PressureVisualiser::vtkISPH2PressureVisualiser()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
const char* vtkISPH2PressureVisualiser::GetKernelAsString()
{
  return this->Kernel == CUBIC ? "cubic" : "quintic";
}

vtkImageData* vtkISPH2PressureVisualiser::GetImageOutput()
{
  return vtkImageData::SafeDownCast(this->GetOutputDataObject(0));
}

vtkPolyData* vtkISPH2PressureVisualiser::GetIsobarOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1));
}

//------------------------------------------------------------------------------
int vtkISPH2PressureVisualiser::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkISPH2PressureVisualiser::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkImageData" : "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
vtkTypeBool vtkISPH2PressureVisualiser::ProcessRequest(vtkInformation* request,
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_INFORMATION()))
  {
    return this->RequestInformation(inputVector, outputVector);
  }
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    return this->RequestData(inputVector, outputVector);
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

//------------------------------------------------------------------------------
int vtkISPH2PressureVisualiser::RequestInformation(
  vtkInformationVector** vtkNotUsed(inputVector), vtkInformationVector* outputVector)
{
  // The extent depends only on the resolution; origin and spacing follow the data.
  const int extent[6] = { 0, std::max(this->Resolution[0], 2) - 1, 0,
    std::max(this->Resolution[1], 2) - 1, 0, 0 };
  outputVector->GetInformationObject(0)->Set(
    vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  return 1;
}

//------------------------------------------------------------------------------
int vtkISPH2PressureVisualiser::RequestData(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkImageData* image = vtkImageData::GetData(outputVector, 0);
  vtkPolyData* isobars = vtkPolyData::GetData(outputVector, 1);
  image->Initialize();
  isobars->Initialize();

  auto particles = vtkSmartPointer<vtkPolyData>::New();
  std::string error = ExtractParticles(input, this->FluidOnly != 0, particles);
  const double dx = input ? FieldScalar(input, isph2vtk::extra::particle_spacing, 0.0) : 0.0;
  const double h = this->SmoothingLength > 0.0
    ? this->SmoothingLength
    : (input ? FieldScalar(input, isph2vtk::extra::smoothing_length, 1.3 * dx) : 0.0);
  if (error.empty() && !(h > 0.0))
  {
    error = "no smoothing length: set SmoothingLength > 0 (the input has no field data "
            "smoothing_length or particle_spacing)";
  }
  if (error.empty() && (this->Resolution[0] < 2 || this->Resolution[1] < 2))
  {
    std::ostringstream msg;
    msg << "Resolution = " << this->Resolution[0] << " x " << this->Resolution[1]
        << ": at least 2 x 2 image points are needed";
    error = msg.str();
  }
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return 1;
  }
  this->Interpolate(particles, h, image);
  this->DeriveArrays(input, particles, dx > 0.0 ? dx : h / 1.3, image);
  this->MakeIsobars(image, isobars);
  return 1;
}

//------------------------------------------------------------------------------
void vtkISPH2PressureVisualiser::Interpolate(vtkPolyData* particles, double h, vtkImageData* image)
{
  double b[4];
  std::copy(this->Bounds, this->Bounds + 4, b);
  if (b[1] <= b[0] || b[3] <= b[2])
  {
    double pb[6];
    particles->GetBounds(pb);
    b[0] = pb[0] - h;
    b[1] = pb[1] + h;
    b[2] = pb[2] - h;
    b[3] = pb[3] + h;
  }
  auto probe = vtkSmartPointer<vtkImageData>::New();
  probe->SetDimensions(this->Resolution[0], this->Resolution[1], 1);
  probe->SetOrigin(b[0], b[2], 0.0);
  probe->SetSpacing(
    (b[1] - b[0]) / (this->Resolution[0] - 1), (b[3] - b[2]) / (this->Resolution[1] - 1), 1.0);

  vtkSmartPointer<vtkSPHKernel> kernel;
  if (this->Kernel == CUBIC)
  {
    kernel = vtkSmartPointer<vtkSPHCubicKernel>::New();
  }
  else
  {
    kernel = vtkSmartPointer<vtkSPHQuinticKernel>::New();
  }
  kernel->SetDimension(2);
  kernel->SetSpatialStep(h);
  auto sph = vtkSmartPointer<vtkSPHInterpolator>::New();
  sph->SetInputData(probe);
  sph->SetSourceData(particles);
  sph->SetKernel(kernel);
  sph->SetMassArrayName(field::mass);
  sph->SetDensityArrayName(field::density);
  sph->AddExcludedArray(field::mass);
  sph->AddExcludedArray(field::density);
  sph->SetComputeShepardSum(true);
  sph->SetShepardSumArrayName(ShepardSum);
  sph->SetShepardNormalization(true);
  sph->SetNullPointsStrategyToNullValue();
  sph->SetPassPointArrays(false);
  sph->SetPassFieldArrays(false);
  sph->Update();
  image->ShallowCopy(sph->GetOutput());
}

//------------------------------------------------------------------------------
void vtkISPH2PressureVisualiser::DeriveArrays(
  vtkPolyData* input, vtkPolyData* particles, double dx, vtkImageData* image)
{
  const vtkIdType n = image->GetNumberOfPoints();
  vtkPointData* pd = image->GetPointData();
  vtkDataArray* shepard = pd->GetArray(ShepardSum);
  vtkDataArray* p = pd->GetArray(field::pressure);
  auto mask = vtkSmartPointer<vtkUnsignedCharArray>::New();
  mask->SetName(FluidMask);
  mask->SetNumberOfTuples(n);
  auto pressure = NewArray(field::pressure, n);
  Hydrostatics hs;
  const bool gravity = ReadHydrostatics(input, particles, dx, hs);
  auto normalised = NewArray("pressure_normalised", n);
  auto deviation = NewArray("hydrostatic_deviation", n);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (vtkIdType i = 0; i < n; ++i)
  {
    const bool fluid = shepard && p && shepard->GetComponent(i, 0) >= this->ShepardThreshold;
    mask->SetValue(i, fluid ? 1 : 0);
    const double value = fluid ? p->GetComponent(i, 0) : nan;
    pressure->SetValue(i, value);
    if (gravity)
    {
      double x[3];
      image->GetPoint(i, x);
      normalised->SetValue(i, value / (hs.rho * hs.g * hs.depth));
      deviation->SetValue(i, value - hs.rho * hs.g * (hs.surface - hs.Elevation(x)));
    }
  }
  pd->AddArray(pressure); // replaces the unmasked interpolation
  pd->AddArray(mask);
  pd->SetActiveScalars(field::pressure);
  if (gravity)
  {
    pd->AddArray(normalised);
    pd->AddArray(deviation);
    AddFieldValue(image->GetFieldData(), "depth", hs.depth);
    AddFieldValue(image->GetFieldData(), "surface_elevation", hs.surface);
    AddFieldValue(image->GetFieldData(), "gravity_magnitude", hs.g);
  }
}

//------------------------------------------------------------------------------
void vtkISPH2PressureVisualiser::MakeIsobars(vtkImageData* image, vtkPolyData* isobars)
{
  vtkDataArray* p = image->GetPointData()->GetArray(field::pressure);
  double lo = std::numeric_limits<double>::max(), hi = -lo;
  for (vtkIdType i = 0; p && i < p->GetNumberOfTuples(); ++i)
  {
    const double v = p->GetComponent(i, 0);
    if (std::isfinite(v))
    {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (this->NumberOfIsobars == 0 || !(hi > lo))
  {
    return;
  }
  // Only cells whose four points are fluid: no isobar crosses a masked (NaN) point.
  auto fluid = vtkSmartPointer<vtkThreshold>::New();
  fluid->SetInputData(image);
  fluid->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, FluidMask);
  fluid->SetThresholdFunction(vtkThreshold::THRESHOLD_BETWEEN);
  fluid->SetLowerThreshold(0.5);
  fluid->SetUpperThreshold(1.5);
  fluid->SetAllScalars(true);
  auto contour = vtkSmartPointer<vtkContourFilter>::New();
  contour->SetInputConnection(fluid->GetOutputPort());
  contour->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
    field::pressure);
  contour->SetNumberOfContours(this->NumberOfIsobars);
  for (int k = 0; k < this->NumberOfIsobars; ++k)
  {
    contour->SetValue(k, lo + (k + 0.5) * (hi - lo) / this->NumberOfIsobars);
  }
  contour->Update();
  isobars->ShallowCopy(contour->GetOutput());
}

//------------------------------------------------------------------------------
void vtkISPH2PressureVisualiser::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Resolution: " << this->Resolution[0] << " x " << this->Resolution[1] << "\n";
  os << indent << "Bounds: " << this->Bounds[0] << " " << this->Bounds[1] << " "
     << this->Bounds[2] << " " << this->Bounds[3] << "\n";
  os << indent << "Kernel: " << this->GetKernelAsString() << "\n";
  os << indent << "SmoothingLength: " << this->SmoothingLength << "\n";
  os << indent << "ShepardThreshold: " << this->ShepardThreshold << "\n";
  os << indent << "FluidOnly: " << this->FluidOnly << "\n";
  os << indent << "NumberOfIsobars: " << this->NumberOfIsobars << "\n";
}
