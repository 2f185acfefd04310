#include "vtkISPH2H5PartWriter.h"

#include "vtkISPH2StateConversion.h"

#include "io/h5part_writer.hpp"

#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <stdexcept>
#include <string>

vtkStandardNewMacro(vtkISPH2H5PartWriter);

struct vtkISPH2H5PartWriter::Internals
{
  isph2::H5PartWriter Writer;
};

//------------------------------------------------------------------------------
vtkISPH2H5PartWriter::vtkISPH2H5PartWriter()
  : Internal(new Internals)
{
}

//------------------------------------------------------------------------------
vtkISPH2H5PartWriter::~vtkISPH2H5PartWriter()
{
  this->Close();
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkISPH2H5PartWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkISPH2H5PartWriter::GetNumberOfStepsWritten()
{
  auto& w = this->Internal->Writer;
  return w.isOpen() ? static_cast<int>(w.stepsWritten()) : 0;
}

//------------------------------------------------------------------------------
void vtkISPH2H5PartWriter::Close()
{
  try
  {
    if (this->Internal->Writer.isOpen())
    {
      this->Internal->Writer.close();
    }
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
  }
}

//------------------------------------------------------------------------------
void vtkISPH2H5PartWriter::WriteData()
{
  this->SetErrorCode(vtkErrorCode::NoError);
  isph2::ParticleSet state;
  const std::string error =
    isph2vtk::ReadState(vtkPolyData::SafeDownCast(this->GetInput()), state);
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }
  const std::string path = this->FileName ? this->FileName : "";
  auto& w = this->Internal->Writer;
  try
  {
    if (path.empty())
    {
      throw std::runtime_error("FileName is not set");
    }
    if (!w.isOpen() || w.path() != path)
    {
      w.open(path, isph2::H5PartOpenMode::Truncate);
    }
    w.writeStep(state);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
  }
}

//------------------------------------------------------------------------------
void vtkISPH2H5PartWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "NumberOfStepsWritten: " << this->GetNumberOfStepsWritten() << "\n";
}
