/**
 * @class   vtkISPH2Derivatives
 * @brief   Gradient, Hessian and Laplacian of a point array of a 2D point cloud, with the
 *          standard, corrected or SPH(2) operators.
 *
 * The SPH(2) operators (Ricci et al., I-SPH(2)) solve a 3x3 system per particle for the
 * second derivatives and are exact for quadratic fields in a full kernel support. The
 * corrected operators use the kernel gradient corrected by the moment matrix L_i (Bonet &
 * Lok 1999); the standard ones are the plain SPH sums, with Morris et al.'s (1997)
 * Laplacian.
 *
 * Choose the field with SetInputArrayToProcess(0, 0, 0,
 * vtkDataObject::FIELD_ASSOCIATION_POINTS, name); it must be a one-component point array.
 * Output: a shallow copy of the input with point arrays `<name>_gradient` (3 components,
 * z = 0), `<name>_hessian` (components xx, yy, xy) and `<name>_laplacian`, and field data
 * `derivative_fallback_count` (particles on a lower-order fallback). On bad input an error
 * is reported and the output is empty.
 */
#ifndef vtkISPH2Derivatives_h
#define vtkISPH2Derivatives_h

#include "ISPH2FiltersModule.h" // for export macro
#include "vtkISPH2PointCloudAlgorithm.h"

class ISPH2FILTERS_EXPORT vtkISPH2Derivatives : public vtkISPH2PointCloudAlgorithm
{
public:
  static vtkISPH2Derivatives* New();
  vtkTypeMacro(vtkISPH2Derivatives, vtkISPH2PointCloudAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Operator families, in the order of the Operator parameter.
  enum OperatorType
  {
    STANDARD = 0,
    CORRECTED = 1,
    SPH2 = 2
  };

  ///@{
  /// Operator family (an OperatorType). Default SPH2.
  vtkSetClampMacro(Operator, int, STANDARD, SPH2);
  vtkGetMacro(Operator, int);
  void SetOperatorToStandard() { this->SetOperator(STANDARD); }
  void SetOperatorToCorrected() { this->SetOperator(CORRECTED); }
  void SetOperatorToSPH2() { this->SetOperator(SPH2); }
  /// "standard", "corrected" or "sph2".
  const char* GetOperatorAsString();
  ///@}

protected:
  vtkISPH2Derivatives();
  ~vtkISPH2Derivatives() override = default;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int Operator;

private:
  vtkISPH2Derivatives(const vtkISPH2Derivatives&) = delete;
  void operator=(const vtkISPH2Derivatives&) = delete;
};

#endif
