#include "vtkVirtualStent.h"

#include "viCenterlineInput.h"
#include "viFilterInput.h"
#include "viTubularStent.h"

#include <vtkCellData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkVirtualStent);

vtkVirtualStent::vtkVirtualStent()
  : vtkVesselEditAlgorithm(1)
{
}

void vtkVirtualStent::EditSurface(vtkPolyData* triangles, vtkPolyData* centerline, vtkInformationVector* outputVector)
{
  const vi::TriangleSurface surface = vi::ToTriangleSurface(triangles);
  const std::vector<vi::CenterlinePath> paths = vi::CenterlinePathsOrError(this, triangles, surface, centerline);
  if (paths.empty())
  {
    return;
  }
  this->UpdateProgress(0.2);
  vi::TubularStentParameters parameters;
  parameters.ProximalPoint = vi::Point3(this->ProximalPoint[0], this->ProximalPoint[1], this->ProximalPoint[2]);
  parameters.DistalPoint = vi::Point3(this->DistalPoint[0], this->DistalPoint[1], this->DistalPoint[2]);
  parameters.StentRadius = this->StentRadius;
  parameters.TransitionLength = this->TransitionLength;
  const vi::TubularStentResult stent = vi::PlaceTubularStent(surface, paths, parameters,
    [this](double progress) { this->UpdateProgress(0.2 + 0.7 * progress); });
  if (!stent.Error.empty())
  {
    vtkErrorMacro(<< stent.Error);
    return;
  }
  vtkPolyData::GetData(outputVector, 0)->ShallowCopy(vi::MakeEditedSurface(triangles, stent, stent.Region));
  this->UpdateProgress(1.0);
}

void vtkVirtualStent::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ProximalPoint: " << this->ProximalPoint[0] << ", " << this->ProximalPoint[1] << ", "
     << this->ProximalPoint[2] << "\n";
  os << indent << "DistalPoint: " << this->DistalPoint[0] << ", " << this->DistalPoint[1] << ", "
     << this->DistalPoint[2] << "\n";
  os << indent << "StentRadius: " << this->StentRadius << "\n";
  os << indent << "TransitionLength: " << this->TransitionLength << "\n";
}
