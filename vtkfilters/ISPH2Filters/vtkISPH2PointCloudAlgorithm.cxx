#include "vtkISPH2PointCloudAlgorithm.h"

#include "vtkISPH2Conversion.h"

#include <string>

//------------------------------------------------------------------------------
vtkISPH2PointCloudAlgorithm::vtkISPH2PointCloudAlgorithm()
{
  // Defaults come from the core so that the two layers cannot drift apart.
  const isph2::PointCloudSettings defaults{};
  this->ParticleSpacing = defaults.spacing;
  this->SmoothingLength = defaults.smoothing_length;
  this->HOverDx = defaults.h_over_dx;
  this->Kernel = isph2vtk::KernelIndex(defaults.kernel);
}

//------------------------------------------------------------------------------
const char* vtkISPH2PointCloudAlgorithm::GetKernelAsString()
{
  return isph2vtk::KernelName(this->Kernel);
}

//------------------------------------------------------------------------------
void vtkISPH2PointCloudAlgorithm::SetKernelByName(const char* name)
{
  const int index = isph2vtk::KernelIndex(name ? name : "");
  if (index < 0)
  {
    vtkErrorMacro(<< "Kernel: unknown name '" << (name ? name : "(null)")
                  << "' (expected wendland_c2, cubic_spline or quintic_spline)");
    return;
  }
  this->SetKernel(index);
}

//------------------------------------------------------------------------------
void vtkISPH2PointCloudAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ParticleSpacing: " << this->ParticleSpacing << "\n";
  os << indent << "SmoothingLength: " << this->SmoothingLength << "\n";
  os << indent << "HOverDx: " << this->HOverDx << "\n";
  os << indent << "Kernel: " << this->GetKernelAsString() << "\n";
}
