#include "vtkVirtualBifurcatedStentGraft.h"

#include "viBifurcatedStentGraft.h"
#include "viCenterlineInput.h"
#include "viDefaultLocations.h"
#include "viFilterInput.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <array>
#include <optional>

vtkStandardNewMacro(vtkVirtualBifurcatedStentGraft);

namespace
{

const char* const LandmarkNames[3] = { "ProximalPoint", "DistalPoint1", "DistalPoint2" };

// The three landmarks of the first source that has each; unset unless
// all three are found.
std::optional<std::array<vi::Point3, 3>> FindLandmarks(vtkPolyData* surface, vtkPolyData* line)
{
  std::array<vi::Point3, 3> points;
  for (int k = 0; k < 3; ++k)
  {
    const std::optional<vi::Point3> found = vi::FindLandmark({ surface, line }, LandmarkNames[k]);
    if (!found)
    {
      return std::nullopt;
    }
    points[k] = *found;
  }
  return points;
}

} // namespace

class vtkVirtualBifurcatedStentGraft::vtkInternals
{
public:
  vi::CenterlineCache Centerlines;
};

vtkVirtualBifurcatedStentGraft::vtkVirtualBifurcatedStentGraft()
  : vtkVesselEditAlgorithm(1)
  , Internals(new vtkInternals)
{
}

vtkVirtualBifurcatedStentGraft::~vtkVirtualBifurcatedStentGraft()
{
  delete this->Internals;
}

bool vtkVirtualBifurcatedStentGraft::PointsUnset() const
{
  const vi::Point3 distal1 = vi::ReadPointParameter(this->DistalPoint1);
  return vi::ReadPointParameter(this->ProximalPoint) == distal1 &&
    distal1 == vi::ReadPointParameter(this->DistalPoint2);
}

bool vtkVirtualBifurcatedStentGraft::UpdateDefaults(vtkPolyData* surface, vtkPolyData* line)
{
  if (!this->PointsUnset())
  {
    return false;
  }
  if (const auto landmarks = FindLandmarks(surface, line))
  {
    vi::StorePointParameter((*landmarks)[0], this->DefaultProximalPoint);
    vi::StorePointParameter((*landmarks)[1], this->DefaultDistalPoint1);
    vi::StorePointParameter((*landmarks)[2], this->DefaultDistalPoint2);
  }
  return true;
}

void vtkVirtualBifurcatedStentGraft::EditSurface(
  vtkPolyData* triangles, vtkPolyData* centerline, vtkInformationVector* outputVector)
{
  const vi::TriangleSurface surface = vi::ToTriangleSurface(triangles);
  const std::vector<vi::CenterlinePath> paths = this->Internals->Centerlines.PathsOrError(
    this, vtkPolyData::SafeDownCast(this->GetInputDataObject(0, 0)), triangles, surface, centerline);
  if (paths.empty())
  {
    return;
  }
  vi::BifurcatedStentGraftParameters parameters;
  parameters.ProximalPoint = vi::ReadPointParameter(this->ProximalPoint);
  parameters.DistalPoint1 = vi::ReadPointParameter(this->DistalPoint1);
  parameters.DistalPoint2 = vi::ReadPointParameter(this->DistalPoint2);
  if (this->PointsUnset())
  {
    const auto defaults = vi::DefaultBifurcationPoints({ triangles, centerline }, paths);
    if (!defaults)
    {
      vtkErrorMacro("ProximalPoint, DistalPoint1 and DistalPoint2 are unset (equal), and the input has neither "
                    "landmarks of those names nor a centerline that divides; set them on the parent above the "
                    "aneurysm and on each child below it.");
      return;
    }
    parameters.ProximalPoint = (*defaults)[0];
    parameters.DistalPoint1 = (*defaults)[1];
    parameters.DistalPoint2 = (*defaults)[2];
    vi::StorePointParameter((*defaults)[0], this->DefaultProximalPoint);
    vi::StorePointParameter((*defaults)[1], this->DefaultDistalPoint1);
    vi::StorePointParameter((*defaults)[2], this->DefaultDistalPoint2);
  }
  this->UpdateProgress(0.2);
  parameters.MainRadius = this->MainRadius;
  parameters.LimbRadius1 = this->LimbRadius1;
  parameters.LimbRadius2 = this->LimbRadius2;
  parameters.TransitionLength = this->TransitionLength;
  parameters.BisectionPosition = this->BisectionPosition;
  const vi::BifurcatedStentGraftResult graft = vi::PlaceBifurcatedStentGraft(surface, paths, parameters,
    [this](double progress) { this->UpdateProgress(0.2 + 0.7 * progress); });
  if (!graft.Error.empty())
  {
    vtkErrorMacro(<< graft.Error);
    return;
  }
  if (!graft.Device.Warning.empty())
  {
    vtkWarningMacro(<< graft.Device.Warning);
  }
  vtkPolyData::GetData(outputVector, 0)->ShallowCopy(vi::MakeEditedSurface(triangles, graft, graft.Region));
  this->UpdateProgress(1.0);
}

void vtkVirtualBifurcatedStentGraft::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto print = [&](const char* name, const double p[3]) {
    os << indent << name << ": " << p[0] << ", " << p[1] << ", " << p[2] << "\n";
  };
  print("ProximalPoint", this->ProximalPoint);
  print("DistalPoint1", this->DistalPoint1);
  print("DistalPoint2", this->DistalPoint2);
  os << indent << "MainRadius: " << this->MainRadius << "\n";
  os << indent << "LimbRadius1: " << this->LimbRadius1 << "\n";
  os << indent << "LimbRadius2: " << this->LimbRadius2 << "\n";
  os << indent << "TransitionLength: " << this->TransitionLength << "\n";
  os << indent << "BisectionPosition: " << this->BisectionPosition << "\n";
}
