#include "vtkMorphTransition.h"
#include "viConventions.h"
#include "viCenterlineGeometry.h"

#include "viFilterInput.h"
#include "viTransitionMorph.h"
#include "viTriangleSurface.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <numeric>

vtkStandardNewMacro(vtkMorphTransition);

namespace
{
// The centerline from the contour into the part: the path nearest to the
// contour's centre, run in the direction in which the part lies.
std::vector<vi::Point3> CenterlineIntoPart(const std::vector<vi::CenterlinePath>& paths,
  const vi::TriangleSurface& part, const std::vector<vtkIdType>& contour)
{
  vi::Point3 center = vi::Point3::Zero();
  for (vtkIdType v : contour)
  {
    center += part.Points[v];
  }
  center /= static_cast<double>(contour.size());
  const vi::CenterlineLocation at = vi::ProjectOntoCenterlines(paths, center);
  const std::vector<vi::Point3>& points = paths[at.Path].Points;
  // The part's side: where the vertices next to the contour are.
  std::vector<char> onContour(part.Points.size(), 0);
  for (vtkIdType v : contour)
  {
    onContour[v] = 1;
  }
  vi::Point3 beside = vi::Point3::Zero();
  int count = 0;
  for (const vi::Triangle& tri : part.Triangles)
  {
    if (onContour[tri[0]] || onContour[tri[1]] || onContour[tri[2]])
    {
      for (vtkIdType v : tri)
      {
        if (!onContour[v])
        {
          beside += part.Points[v];
          ++count;
        }
      }
    }
  }
  beside /= std::max(1, count);
  const std::size_t s = std::min(at.Location.Segment, points.size() - 2);
  const vi::Point3 tangent = points[s + 1] - points[s];
  return vi::PathFrom(points, at.Location.Abscissa, tangent.dot(beside - center) > 0.0);
}
} // namespace

vtkMorphTransition::vtkMorphTransition()
  : vtkVesselEditAlgorithm(1)
{
}

int vtkMorphTransition::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* centerline = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();

  vtkSmartPointer<vtkPolyData> triangles = vi::TriangleSurfaceOrError(this, input);
  if (!triangles)
  {
    return 1;
  }
  std::vector<std::vector<vtkIdType>> contours = vi::MarkedContours(triangles);
  if (contours.size() > 1 && this->UseContourPoint)
  {
    // Keep the contour with the vertex nearest to ContourPoint.
    const vi::Point3 point(this->ContourPoint[0], this->ContourPoint[1], this->ContourPoint[2]);
    auto distance = [&](const std::vector<vtkIdType>& loop) {
      double nearest = VTK_DOUBLE_MAX;
      for (vtkIdType v : loop)
      {
        double p[3];
        triangles->GetPoint(v, p);
        nearest = std::min(nearest, (vi::Point3(p[0], p[1], p[2]) - point).norm());
      }
      return nearest;
    };
    std::sort(contours.begin(), contours.end(),
      [&](const std::vector<vtkIdType>& a, const std::vector<vtkIdType>& b) { return distance(a) < distance(b); });
    contours.resize(1);
  }
  if (contours.size() != 1)
  {
    vtkErrorMacro("The part has " << contours.size()
                                  << " cut contours (open loops marked by the point array CutContour); connect one "
                                     "part of vtkSplitByPlane, which has exactly one, or choose one with "
                                     "ContourPoint and UseContourPoint.");
    return 1;
  }
  if (!std::isfinite(this->TransitionLength) || this->TransitionLength < 0.0 || !std::isfinite(this->Radius))
  {
    vtkErrorMacro("TransitionLength must be 0 (one vessel diameter) or positive, and Radius finite.");
    return 1;
  }
  const std::vector<vi::CenterlinePath> paths = vi::CenterlinePathsOrError(this, triangles, centerline);
  if (paths.empty())
  {
    return 1;
  }
  this->UpdateProgress(0.3);

  vi::TriangleSurface flat = vi::ToTriangleSurface(triangles);
  vi::TransitionParameters parameters;
  parameters.Contour = contours[0];
  parameters.Centerline = CenterlineIntoPart(paths, flat, contours[0]);
  parameters.Radius = this->Radius;
  parameters.TransitionLength = this->TransitionLength;
  vi::TriangleSurface part;
  part.Points = std::move(flat.Points);
  part.Triangles = std::move(flat.Triangles);
  const vi::TransitionResult morph = vi::MorphTransition(part.Points, part.Triangles, parameters);
  if (!morph.Error.empty())
  {
    vtkErrorMacro(<< morph.Error);
    return 1;
  }
  std::vector<char> moved(part.Points.size(), 0);
  for (vtkIdType v : morph.Moved)
  {
    moved[v] = 1;
  }
  std::vector<unsigned char> region(part.Triangles.size(), 0);
  for (std::size_t t = 0; t < part.Triangles.size(); ++t)
  {
    const vi::Triangle& tri = part.Triangles[t];
    region[t] = moved[tri[0]] || moved[tri[1]] || moved[tri[2]] ? vi::RegionValue(vi::Region::Transition)
                                                                : vi::RegionValue(vi::Region::Untouched);
  }
  vtkSmartPointer<vtkPolyData> result = vi::MakeSurfacePart(triangles, part, std::vector<char>(region.size(), 1));
  vi::MarkInterventionRegion(result, region);
  output->ShallowCopy(result);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMorphTransition::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TransitionLength: " << this->TransitionLength << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "ContourPoint: " << this->ContourPoint[0] << ", " << this->ContourPoint[1] << ", "
     << this->ContourPoint[2] << "\n";
  os << indent << "UseContourPoint: " << this->UseContourPoint << "\n";
}
