#include "vtkISPH2Derivatives.h"

#include "vtkISPH2Conversion.h"

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <stdexcept>
#include <string>

vtkStandardNewMacro(vtkISPH2Derivatives);

static_assert(static_cast<int>(isph2::DerivativeOperator::Standard) ==
    vtkISPH2Derivatives::STANDARD);
static_assert(static_cast<int>(isph2::DerivativeOperator::Corrected) ==
    vtkISPH2Derivatives::CORRECTED);
static_assert(static_cast<int>(isph2::DerivativeOperator::Sph2) == vtkISPH2Derivatives::SPH2);

namespace
{
void AddResults(vtkPolyData* output, const std::string& name, const isph2::FieldDerivatives& d)
{
  vtkPointData* pd = output->GetPointData();
  isph2vtk::AddVectorArray(pd, (name + "_gradient").c_str(), d.gradient);
  isph2vtk::AddHessianArray(pd, (name + "_hessian").c_str(), d.hessian);
  isph2vtk::AddScalarArray(pd, (name + "_laplacian").c_str(), d.laplacian);
  isph2vtk::SetFieldCount(output->GetFieldData(), "derivative_fallback_count", d.fallback_count);
}
} // namespace

//------------------------------------------------------------------------------
vtkISPH2Derivatives::vtkISPH2Derivatives()
{
  // The I-SPH(2) scheme's operators; the core has no default for a free-standing choice.
  this->Operator = static_cast<int>(isph2::DerivativeOperator::Sph2);
}

//------------------------------------------------------------------------------
const char* vtkISPH2Derivatives::GetOperatorAsString()
{
  switch (this->Operator)
  {
    case STANDARD:
      return "standard";
    case CORRECTED:
      return "corrected";
    default:
      return "sph2";
  }
}

//------------------------------------------------------------------------------
int vtkISPH2Derivatives::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();

  isph2vtk::PointCloud cloud;
  std::string error = isph2vtk::ReadPointCloud(this, input, cloud);
  vtkInformation* arrayInfo = this->GetInputArrayInformation(0);
  const char* requested =
    arrayInfo->Has(vtkDataObject::FIELD_NAME()) ? arrayInfo->Get(vtkDataObject::FIELD_NAME()) : "";
  vtkDataArray* array = this->GetInputArrayToProcess(0, inputVector);
  std::vector<double> phi;
  if (error.empty() && !array)
  {
    error = std::string("input array '") + requested +
      "' (SetInputArrayToProcess / SelectInputArray) is not a point array of the input";
  }
  if (error.empty())
  {
    error = isph2vtk::ReadScalarArray(array, input->GetNumberOfPoints(), phi);
  }
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return 1; // empty output; the error has been reported
  }
  try
  {
    const auto op = static_cast<isph2::DerivativeOperator>(this->Operator);
    const isph2::FieldDerivatives d =
      isph2::computeDerivatives(cloud.positions, cloud.volume, cloud.settings, op, phi);
    output->ShallowCopy(input);
    AddResults(output, array->GetName() ? array->GetName() : "field", d);
  }
  catch (const std::exception& e)
  {
    output->Initialize();
    vtkErrorMacro(<< "derivatives of '" << requested << "' failed: " << e.what());
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkISPH2Derivatives::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Operator: " << this->GetOperatorAsString() << "\n";
}
