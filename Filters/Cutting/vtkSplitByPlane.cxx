#include "vtkSplitByPlane.h"
#include "viConventions.h"

#include "viCenterlineGeometry.h"
#include "viCenterlineInput.h"
#include "viDefaultLocations.h"
#include "viFilterInput.h"
#include "viPlaneSplit.h"

#include <vtkCellArray.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>

vtkStandardNewMacro(vtkSplitByPlane);

namespace
{

// The centerline's direction and radius at its point nearest to `origin`;
// false when the centerline has no usable path.
bool CenterlineTangentAt(vtkPolyData* centerline, const vi::Point3& origin, vi::Point3& tangent, double& radius)
{
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(centerline);
  if (!vi::HasDirectedPath(paths))
  {
    return false;
  }
  const vi::CenterlineLocation nearest = vi::ProjectOntoCenterlines(paths, origin);
  const vi::CenterlinePath& path = paths[nearest.Path];
  tangent = vi::TangentAt(path.Points, nearest.Location);
  radius = vi::InterpolateAt(path.Radii, nearest.Location);
  return tangent.allFinite() && tangent.norm() > 0.0;
}

void AddContourMarks(vtkPolyData* part, const std::vector<vtkIdType>& contour, const std::vector<vtkIdType>& idInPart)
{
  auto marks = vtkSmartPointer<vtkUnsignedCharArray>::New();
  marks->SetName(vi::CutContourArray);
  marks->SetNumberOfTuples(part->GetNumberOfPoints());
  marks->FillValue(0);
  for (vtkIdType v : contour)
  {
    marks->SetValue(idInPart[v], 1);
  }
  part->GetPointData()->AddArray(marks);
}

vtkSmartPointer<vtkPolyData> MakeContourPolyline(const vi::PlaneSplitResult& split, vtkIdType inputPoints)
{
  auto contour = vtkSmartPointer<vtkPolyData>::New();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  auto originalIds = vtkSmartPointer<vtkIdTypeArray>::New();
  originalIds->SetName(vi::OriginalPointIdsArray);
  auto line = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType count = static_cast<vtkIdType>(split.Contour.size());
  line->InsertNextCell(count + 1);
  for (vtkIdType k = 0; k < count; ++k)
  {
    const vtkIdType v = split.Contour[k];
    points->InsertNextPoint(split.Points[v].data());
    originalIds->InsertNextValue(v < inputPoints ? v : -1);
    line->InsertCellPoint(k);
  }
  line->InsertCellPoint(0);
  contour->SetPoints(points);
  contour->SetLines(line);
  contour->GetPointData()->AddArray(originalIds);
  return contour;
}

} // namespace

vtkSplitByPlane::vtkSplitByPlane()
  : vtkVesselEditAlgorithm(3)
{
}

void vtkSplitByPlane::ClearResults()
{
  this->CrossSectionArea = this->InitialCrossSectionArea = 0.0;
  this->NumberOfMovedVertices = this->NumberOfSplitEdges = this->NumberOfSplitEdgesForFolds = 0;
  this->NumberOfFlippedEdges = 0;
}

bool vtkSplitByPlane::UpdateDefaults(vtkPolyData* surface, vtkPolyData* line)
{
  if (this->Origin[0] != 0.0 || this->Origin[1] != 0.0 || this->Origin[2] != 0.0)
  {
    return false; // placed: nothing to work out (it may cost a centerline)
  }
  const std::optional<vi::CutPlace> place =
    vi::DefaultCutPlace({ surface, line }, vi::CenterlinePathsIfAny(surface, line));
  if (place)
  {
    const vi::Point3 normal = place->Normal.value_or(vi::Point3::UnitZ());
    for (int k = 0; k < 3; ++k)
    {
      this->DefaultOrigin[k] = place->Origin[k];
      this->DefaultNormal[k] = normal[k];
    }
  }
  return true;
}

void vtkSplitByPlane::EditSurface(vtkPolyData* triangles, vtkPolyData* centerline, vtkInformationVector* outputVector)
{
  vi::PlaneSplitParameters parameters;
  parameters.Origin = vi::ReadPointParameter(this->Origin);
  parameters.Normal = vi::Point3(this->Normal[0], this->Normal[1], this->Normal[2]);
  parameters.OptimizeNormal = this->OptimizeNormal;
  if (!parameters.Origin.allFinite())
  {
    vtkErrorMacro("Origin is not finite; place it on the vessel.");
    return;
  }
  if (centerline && centerline->GetNumberOfPoints() > 0 &&
    !CenterlineTangentAt(centerline, parameters.Origin, parameters.Normal, parameters.RadiusHint))
  {
    vtkErrorMacro("The centerline on port 1 has no polyline of two or more points; connect a centerline or "
                  "disconnect port 1 to use Normal.");
    return;
  }

  const vi::PlaneSplitResult split = vi::SplitByPlane(
    vi::ToTriangleSurface(triangles), parameters, [this](double progress) { this->UpdateProgress(progress); });
  if (!split.Error.empty())
  {
    vtkErrorMacro(<< split.Error);
    return;
  }

  std::vector<char> keep(split.Triangles.size());
  vtkPolyData* parts[2] = { vtkPolyData::GetData(outputVector, 0), vtkPolyData::GetData(outputVector, 1) };
  for (unsigned char side = 0; side < 2; ++side)
  {
    for (std::size_t t = 0; t < keep.size(); ++t)
    {
      keep[t] = split.Side[t] == side;
    }
    std::vector<vtkIdType> idInPart;
    vtkSmartPointer<vtkPolyData> part = vi::MakeSurfacePart(triangles, split, keep, &idInPart);
    AddContourMarks(part, split.Contour, idInPart);
    parts[side]->ShallowCopy(part);
  }
  vtkPolyData::GetData(outputVector, 2)->ShallowCopy(MakeContourPolyline(split, triangles->GetNumberOfPoints()));

  for (int k = 0; k < 3; ++k)
  {
    this->NormalUsed[k] = split.Normal[k];
    this->PlanePoint[k] = split.PlanePoint[k];
  }
  this->CrossSectionArea = split.Area;
  this->InitialCrossSectionArea = split.InitialArea;
  this->NumberOfMovedVertices = static_cast<vtkIdType>(split.MovedVertices);
  this->NumberOfSplitEdges = static_cast<vtkIdType>(split.SplitEdges);
  this->NumberOfSplitEdgesForFolds = static_cast<vtkIdType>(split.SplitEdgesForFolds);
  this->NumberOfFlippedEdges = static_cast<vtkIdType>(split.FlippedEdges);
  this->UpdateProgress(1.0);
}

void vtkSplitByPlane::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Origin: " << this->Origin[0] << ", " << this->Origin[1] << ", " << this->Origin[2] << "\n";
  os << indent << "Normal: " << this->Normal[0] << ", " << this->Normal[1] << ", " << this->Normal[2] << "\n";
  os << indent << "OptimizeNormal: " << this->OptimizeNormal << "\n";
  os << indent << "NormalUsed: " << this->NormalUsed[0] << ", " << this->NormalUsed[1] << ", " << this->NormalUsed[2]
     << "\n";
  os << indent << "PlanePoint: " << this->PlanePoint[0] << ", " << this->PlanePoint[1] << ", " << this->PlanePoint[2]
     << "\n";
  os << indent << "CrossSectionArea: " << this->CrossSectionArea << "\n";
  os << indent << "InitialCrossSectionArea: " << this->InitialCrossSectionArea << "\n";
  os << indent << "NumberOfMovedVertices: " << this->NumberOfMovedVertices << "\n";
  os << indent << "NumberOfSplitEdges: " << this->NumberOfSplitEdges << "\n";
  os << indent << "NumberOfSplitEdgesForFolds: " << this->NumberOfSplitEdgesForFolds << "\n";
  os << indent << "NumberOfFlippedEdges: " << this->NumberOfFlippedEdges << "\n";
}
