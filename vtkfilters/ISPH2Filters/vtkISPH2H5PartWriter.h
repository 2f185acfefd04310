/**
 * @class   vtkISPH2H5PartWriter
 * @brief   Appends states of the data contract to an H5Part file, one step group per
 *          Write(), in the layout of `isph2 run` (ParaView's H5PartReader reads it).
 *
 * The first Write() after setting FileName creates (truncates) the file; later writes
 * append the next step, so a script writes a time series by updating the pipeline to each
 * time and calling Write(). Close() (or destruction) closes the file, which HDF5 keeps
 * locked while it is open. The input needs the point arrays of vtkISPH2Step's input
 * (velocity, pressure, density, volume, mass, kind); a bad input is a VTK error and
 * GetErrorCode() is non-zero.
 */
#ifndef vtkISPH2H5PartWriter_h
#define vtkISPH2H5PartWriter_h

#include "ISPH2FiltersModule.h" // for export macro
#include "vtkWriter.h"

#include <memory> // for std::unique_ptr

class ISPH2FILTERS_EXPORT vtkISPH2H5PartWriter : public vtkWriter
{
public:
  static vtkISPH2H5PartWriter* New();
  vtkTypeMacro(vtkISPH2H5PartWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The H5Part file. Default none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /// Steps written to the open file (0 when none is open).
  int GetNumberOfStepsWritten();

  /// Closes the file; the next Write() starts a new one.
  void Close();

protected:
  vtkISPH2H5PartWriter();
  ~vtkISPH2H5PartWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  char* FileName = nullptr;

private:
  vtkISPH2H5PartWriter(const vtkISPH2H5PartWriter&) = delete;
  void operator=(const vtkISPH2H5PartWriter&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
