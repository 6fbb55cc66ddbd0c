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

// The points the filter takes when none is set: the input's landmarks,
// else a third and two thirds of the longest branch-free stretch (a
// branch between them is no matter here: the graft passes over it).
// The centerline is asked for only without the landmarks.
template <typename PathsFunction>
std::optional<std::pair<vi::Point3, vi::Point3>> DefaultEnds(vtkPolyData* surface, const PathsFunction& centerline)
{
  const std::optional<vi::Point3> proximal = vi::FindLandmark({ surface }, "ProximalPoint");
  const std::optional<vi::Point3> distal = vi::FindLandmark({ surface }, "DistalPoint");
  if (proximal && distal)
  {
    return std::make_pair(*proximal, *distal);
  }
  const std::vector<vi::CenterlinePath> paths = centerline();
  return paths.empty() ? std::nullopt : vi::DefaultDeviceEnds({ surface }, paths);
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
  this->DefaultGraftRadius = 0.0;
  this->DefaultBow = 0.0;
}

bool vtkVirtualBypassGraft::PointsUnset() const
{
  return vi::ReadPointParameter(this->ProximalPoint) == vi::ReadPointParameter(this->DistalPoint);
}

bool vtkVirtualBypassGraft::UpdateDefaults(vtkPolyData* surface, vtkPolyData*)
{
  if (!this->PointsUnset())
  {
    return false; // set: nothing to work out (it may cost a centerline)
  }
  // Port 1 is the graft's path: the centerline is the vessel's own, kept
  // for the update that follows.
  const std::optional<std::pair<vi::Point3, vi::Point3>> ends =
    DefaultEnds(surface, [&]() { return this->Internals->Centerlines.PathsIfAny(surface, nullptr); });
  if (ends)
  {
    vi::StorePointParameter(ends->first, this->DefaultProximalPoint);
    vi::StorePointParameter(ends->second, this->DefaultDistalPoint);
  }
  return true;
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
  parameters.ProximalPoint = vi::ReadPointParameter(this->ProximalPoint);
  parameters.DistalPoint = vi::ReadPointParameter(this->DistalPoint);
  if (parameters.Path.size() < 2 && this->PointsUnset())
  {
    const auto ends = DefaultEnds(triangles, [&]() { return paths; });
    if (!ends)
    {
      vtkErrorMacro("ProximalPoint and DistalPoint are unset (equal) and no path is connected; set them on the "
                    "vessel's wall on either side of the stenosis, or connect the graft's path to port 1.");
      return;
    }
    parameters.ProximalPoint = ends->first;
    parameters.DistalPoint = ends->second;
    vi::StorePointParameter(ends->first, this->DefaultProximalPoint);
    vi::StorePointParameter(ends->second, this->DefaultDistalPoint);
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
  this->DefaultGraftRadius = graft.GraftRadius;
  this->DefaultBow = graft.Bow;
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
  os << indent << "DefaultProximalPoint: " << this->DefaultProximalPoint[0] << ", " << this->DefaultProximalPoint[1]
     << ", " << this->DefaultProximalPoint[2] << "\n";
  os << indent << "DefaultDistalPoint: " << this->DefaultDistalPoint[0] << ", " << this->DefaultDistalPoint[1] << ", "
     << this->DefaultDistalPoint[2] << "\n";
  os << indent << "DefaultGraftRadius: " << this->DefaultGraftRadius << "\n";
  os << indent << "DefaultBow: " << this->DefaultBow << "\n";
  os << indent << "ImmersionDepth: " << this->ImmersionDepth << "\n";
  os << indent << "AnastomosisAngle: " << this->AnastomosisAngle << "\n";
  os << indent << "BooleanMethod: " << (this->BooleanMethod == NEF ? "Nef" : "Corefinement") << "\n";
}
