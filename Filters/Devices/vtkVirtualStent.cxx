#include "vtkVirtualStent.h"

#include "viCenterlineInput.h"
#include "viDefaultLocations.h"
#include "viFilterInput.h"
#include "viTubularStent.h"

#include <vtkCellData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkVirtualStent);

class vtkVirtualStent::vtkInternals
{
public:
  vi::CenterlineCache Centerlines;
};

vtkVirtualStent::vtkVirtualStent()
  : vtkVesselEditAlgorithm(1)
  , Internals(new vtkInternals)
{
}

vtkVirtualStent::~vtkVirtualStent()
{
  delete this->Internals;
}

bool vtkVirtualStent::PointsUnset() const
{
  return this->ProximalPoint[0] == this->DistalPoint[0] && this->ProximalPoint[1] == this->DistalPoint[1] &&
    this->ProximalPoint[2] == this->DistalPoint[2];
}

bool vtkVirtualStent::UpdateDefaults(vtkPolyData* surface, vtkPolyData* line)
{
  if (!this->PointsUnset())
  {
    return false; // set: nothing to work out (it may cost a centerline)
  }
  const std::optional<std::pair<vi::Point3, vi::Point3>> ends =
    vi::DefaultDeviceEnds({ surface, line }, this->Internals->Centerlines.PathsIfAny(surface, line));
  if (ends)
  {
    vi::StorePointParameter(ends->first, this->DefaultProximalPoint);
    vi::StorePointParameter(ends->second, this->DefaultDistalPoint);
  }
  return true;
}

void vtkVirtualStent::EditSurface(vtkPolyData* triangles, vtkPolyData* centerline, vtkInformationVector* outputVector)
{
  const vi::TriangleSurface surface = vi::ToTriangleSurface(triangles);
  const std::vector<vi::CenterlinePath> paths = this->Internals->Centerlines.PathsOrError(
    this, vtkPolyData::SafeDownCast(this->GetInputDataObject(0, 0)), triangles, surface, centerline);
  if (paths.empty())
  {
    return;
  }
  this->UpdateProgress(0.2);
  vi::TubularStentParameters parameters;
  parameters.ProximalPoint = vi::ReadPointParameter(this->ProximalPoint);
  parameters.DistalPoint = vi::ReadPointParameter(this->DistalPoint);
  if (this->PointsUnset())
  {
    const std::optional<std::pair<vi::Point3, vi::Point3>> ends =
      vi::DefaultDeviceEnds({ triangles, centerline }, paths);
    if (!ends)
    {
      vtkErrorMacro("ProximalPoint and DistalPoint are unset (equal), and the input has neither landmarks nor a "
                    "centerline to place them; set them at both ends of the diseased segment.");
      return;
    }
    parameters.ProximalPoint = ends->first;
    parameters.DistalPoint = ends->second;
    vi::StorePointParameter(ends->first, this->DefaultProximalPoint);
    vi::StorePointParameter(ends->second, this->DefaultDistalPoint);
  }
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
