#include "vtkVirtualSideBranchStent.h"

#include "viCenterlineInput.h"
#include "viDefaultLocations.h"
#include "viFilterInput.h"
#include "viSideBranchStent.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <array>
#include <optional>

vtkStandardNewMacro(vtkVirtualSideBranchStent);

class vtkVirtualSideBranchStent::vtkInternals
{
public:
  vi::CenterlineCache Centerlines;
};

vtkVirtualSideBranchStent::vtkVirtualSideBranchStent()
  : vtkVesselEditAlgorithm(1)
  , Internals(new vtkInternals)
{
}

vtkVirtualSideBranchStent::~vtkVirtualSideBranchStent()
{
  delete this->Internals;
}

const char* vtkVirtualSideBranchStent::GetBooleanMethodAsString()
{
  return this->BooleanMethod == NEF ? "Nef" : "Corefinement";
}

bool vtkVirtualSideBranchStent::PointsUnset() const
{
  const vi::Point3 distal = vi::ReadPointParameter(this->DistalPoint);
  return vi::ReadPointParameter(this->ProximalPoint) == distal &&
    distal == vi::ReadPointParameter(this->SideBranchPoint);
}

void vtkVirtualSideBranchStent::ClearResults()
{
  this->NumberOfJunctionTriangles = 0;
}

bool vtkVirtualSideBranchStent::UpdateDefaults(vtkPolyData* surface, vtkPolyData* line)
{
  if (!this->PointsUnset())
  {
    return false;
  }
  // Before an update only the landmarks are known (the centerline's
  // defaults need the centerline computed).
  const std::optional<vi::Point3> landmarks[3] = { vi::FindLandmark({ surface, line }, "ProximalPoint"),
    vi::FindLandmark({ surface, line }, "DistalPoint"), vi::FindLandmark({ surface, line }, "SideBranchPoint") };
  if (landmarks[0] && landmarks[1] && landmarks[2])
  {
    vi::StorePointParameter(*landmarks[0], this->DefaultProximalPoint);
    vi::StorePointParameter(*landmarks[1], this->DefaultDistalPoint);
    vi::StorePointParameter(*landmarks[2], this->DefaultSideBranchPoint);
  }
  return true;
}

void vtkVirtualSideBranchStent::EditSurface(
  vtkPolyData* triangles, vtkPolyData* centerline, vtkInformationVector* outputVector)
{
  const vi::TriangleSurface surface = vi::ToTriangleSurface(triangles);
  const std::vector<vi::CenterlinePath> paths = this->Internals->Centerlines.PathsOrError(
    this, vtkPolyData::SafeDownCast(this->GetInputDataObject(0, 0)), triangles, surface, centerline);
  if (paths.empty())
  {
    return;
  }
  vi::SideBranchStentParameters parameters;
  parameters.ProximalPoint = vi::ReadPointParameter(this->ProximalPoint);
  parameters.DistalPoint = vi::ReadPointParameter(this->DistalPoint);
  parameters.SideBranchPoint = vi::ReadPointParameter(this->SideBranchPoint);
  parameters.StentRadius = this->StentRadius;
  parameters.SideBranchRadius = this->SideBranchRadius;
  parameters.TransitionLength = this->TransitionLength;
  parameters.Join.Method = this->BooleanMethod == NEF ? vi::BooleanMethod::Nef : vi::BooleanMethod::Corefinement;
  parameters.Join.SmoothJunction = this->JunctionSmoothing;
  this->UpdateProgress(0.2);
  auto progress = [this](double value) { this->UpdateProgress(0.2 + 0.7 * value); };
  vi::SideBranchStentResult stent;
  if (this->PointsUnset())
  {
    const std::vector<std::array<vi::Point3, 3>> placements =
      vi::DefaultSideBranchPlacements({ triangles, centerline }, paths);
    if (placements.empty())
    {
      vtkErrorMacro("ProximalPoint, DistalPoint and SideBranchPoint are unset (equal), and the input has neither "
                    "landmarks of those names nor a side branch with room around it on its centerline; set "
                    "ProximalPoint and DistalPoint on the main vessel on either side of the side branch's ostium, "
                    "and SideBranchPoint in the side branch.");
      return;
    }
    std::size_t used = 0;
    stent = vi::PlaceSideBranchStentAtFirstOf(surface, paths, placements, parameters, 10, &used, progress);
    vi::StorePointParameter(placements[used][0], this->DefaultProximalPoint);
    vi::StorePointParameter(placements[used][1], this->DefaultDistalPoint);
    vi::StorePointParameter(placements[used][2], this->DefaultSideBranchPoint);
  }
  else
  {
    stent = vi::PlaceSideBranchStent(surface, paths, parameters, progress);
  }
  if (!stent.Error.empty())
  {
    vtkErrorMacro(<< stent.Error);
    return;
  }
  this->NumberOfJunctionTriangles = stent.JunctionTriangles;
  vtkPolyData::GetData(outputVector, 0)->ShallowCopy(vi::MakeEditedSurface(triangles, stent, stent.Region));
  this->UpdateProgress(1.0);
}

void vtkVirtualSideBranchStent::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto print = [&](const char* name, const double p[3]) {
    os << indent << name << ": " << p[0] << ", " << p[1] << ", " << p[2] << "\n";
  };
  print("ProximalPoint", this->ProximalPoint);
  print("DistalPoint", this->DistalPoint);
  print("SideBranchPoint", this->SideBranchPoint);
  os << indent << "StentRadius: " << this->StentRadius << "\n";
  os << indent << "SideBranchRadius: " << this->SideBranchRadius << "\n";
  os << indent << "TransitionLength: " << this->TransitionLength << "\n";
  os << indent << "BooleanMethod: " << this->GetBooleanMethodAsString() << "\n";
  os << indent << "JunctionSmoothing: " << this->JunctionSmoothing << "\n";
}
