#include "vtkVirtualBypassGraft.h"

#include "viBypassGraft.h"
#include "viCenterlineInput.h"
#include "viDefaultLocations.h"
#include "viFilterInput.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <optional>
#include <utility>

vtkStandardNewMacro(vtkVirtualBypassGraft);

namespace
{

vi::Point3 Read(const double point[3])
{
  return vi::Point3(point[0], point[1], point[2]);
}

} // namespace

class vtkVirtualBypassGraft::vtkInternals
{
public:
  vi::CenterlineCache Centerlines;
};

vtkVirtualBypassGraft::vtkVirtualBypassGraft()
  : vtkVesselEditAlgorithm(1)
  , Internals(new vtkInternals)
{
}

vtkVirtualBypassGraft::~vtkVirtualBypassGraft()
{
  delete this->Internals;
}

void vtkVirtualBypassGraft::ClearResults()
{
  this->NumberOfJunctionTriangles = 0;
}

void vtkVirtualBypassGraft::EditSurface(vtkPolyData* triangles, vtkPolyData* path, vtkInformationVector* outputVector)
{
  const vi::TriangleSurface surface = vi::ToTriangleSurface(triangles);
  // Port 1 is the graft's path, not a centerline: the centerline is the
  // vessel's own.
  const std::vector<vi::CenterlinePath> paths = this->Internals->Centerlines.PathsOrError(
    this, vtkPolyData::SafeDownCast(this->GetInputDataObject(0, 0)), triangles, surface, nullptr);
  if (paths.empty())
  {
    return;
  }
  vi::BypassGraftParameters parameters;
  // The path's first polyline (ReadCenterlinePaths reads any polyline).
  const std::vector<vi::CenterlinePath> given = vi::ReadCenterlinePaths(path);
  if (!given.empty())
  {
    parameters.Path = given.front().Points;
  }
  parameters.ProximalPoint = Read(this->ProximalPoint);
  parameters.DistalPoint = Read(this->DistalPoint);
  if (parameters.Path.size() < 2 && parameters.ProximalPoint == parameters.DistalPoint)
  {
    const std::optional<vi::Point3> proximal = vi::FindLandmark({ triangles }, "ProximalPoint");
    const std::optional<vi::Point3> distal = vi::FindLandmark({ triangles }, "DistalPoint");
    // A branch between the landmarks is no matter here: the graft passes
    // over it.
    const auto ends = proximal && distal ? std::make_optional(std::make_pair(*proximal, *distal))
                                         : vi::DefaultDeviceEnds({ triangles }, paths);
    if (!ends)
    {
      vtkErrorMacro("ProximalPoint and DistalPoint are unset (equal) and no path is connected; set them on the "
                    "vessel's wall on either side of the stenosis, or connect the graft's path to port 1.");
      return;
    }
    parameters.ProximalPoint = ends->first;
    parameters.DistalPoint = ends->second;
  }
  parameters.GraftRadius = this->GraftRadius;
  parameters.Bow = this->Bow;
  parameters.ImmersionDepth = this->ImmersionDepth;
  parameters.AnastomosisAngle = this->AnastomosisAngle;
  parameters.Join.Method = this->BooleanMethod == NEF ? vi::BooleanMethod::Nef : vi::BooleanMethod::Corefinement;
  this->UpdateProgress(0.2);
  const vi::BypassGraftResult graft = vi::PlaceBypassGraft(
    surface, paths, parameters, [this](double progress) { this->UpdateProgress(0.2 + 0.7 * progress); });
  if (!graft.Error.empty())
  {
    vtkErrorMacro(<< graft.Error);
    return;
  }
  this->NumberOfJunctionTriangles = graft.JunctionTriangles;
  vtkPolyData::GetData(outputVector, 0)->ShallowCopy(vi::MakeEditedSurface(triangles, graft, graft.Region));
  this->UpdateProgress(1.0);
}

void vtkVirtualBypassGraft::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ProximalPoint: " << this->ProximalPoint[0] << ", " << this->ProximalPoint[1] << ", "
     << this->ProximalPoint[2] << "\n";
  os << indent << "DistalPoint: " << this->DistalPoint[0] << ", " << this->DistalPoint[1] << ", "
     << this->DistalPoint[2] << "\n";
  os << indent << "GraftRadius: " << this->GraftRadius << "\n";
  os << indent << "Bow: " << this->Bow << "\n";
  os << indent << "ImmersionDepth: " << this->ImmersionDepth << "\n";
  os << indent << "AnastomosisAngle: " << this->AnastomosisAngle << "\n";
  os << indent << "BooleanMethod: " << (this->BooleanMethod == NEF ? "Nef" : "Corefinement") << "\n";
}
