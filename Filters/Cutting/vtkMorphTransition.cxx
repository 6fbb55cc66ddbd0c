#include "vtkMorphTransition.h"
#include "viCenterlineGeometry.h"

#include "viCenterlineInput.h"
#include "viBoundaryLoops.h"
#include "viFilterInput.h"
#include "viSurfaceInput.h"
#include "viTransitionMorph.h"
#include "viTriangleSurface.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkMorphTransition);

class vtkMorphTransition::vtkInternals
{
public:
  vi::CenterlineCache Centerlines;
};

vtkMorphTransition::vtkMorphTransition()
  : vtkVesselEditAlgorithm(1)
  , Internals(new vtkInternals)
{
}

vtkMorphTransition::~vtkMorphTransition()
{
  delete this->Internals;
}

bool vtkMorphTransition::UpdateDefaults(vtkPolyData* input, vtkPolyData*)
{
  if (this->ContourPoint[0] != 0.0 || this->ContourPoint[1] != 0.0 || this->ContourPoint[2] != 0.0)
  {
    return false;
  }
  const vi::PreparedSurface prepared = vi::PrepareSurface(input);
  if (!prepared.Error.empty())
  {
    return true;
  }
  const vi::TriangleSurface surface = vi::ToTriangleSurface(prepared.Triangles);
  const std::vector<std::vector<vtkIdType>> contours = vi::MarkedContours(prepared.Triangles, surface);
  if (!contours.empty())
  {
    vi::BoundaryLoop loop;
    loop.PointIds = contours[0];
    vi::MeasureLoop(surface.Points, loop);
    for (int k = 0; k < 3; ++k)
    {
      this->DefaultContourPoint[k] = loop.Centroid[k];
    }
  }
  return true;
}

void vtkMorphTransition::EditSurface(
  vtkPolyData* triangles, vtkPolyData* centerline, vtkInformationVector* outputVector)
{
  const vi::TriangleSurface surface = vi::ToTriangleSurface(triangles);
  std::vector<std::vector<vtkIdType>> contours = vi::MarkedContours(triangles, surface);
  if (contours.size() > 1 && this->UseContourPoint)
  {
    // Keep the contour with the vertex nearest to ContourPoint.
    const vi::Point3 point(this->ContourPoint[0], this->ContourPoint[1], this->ContourPoint[2]);
    contours = { contours[vi::NearestContour(surface.Points, contours, point)] };
  }
  if (contours.size() != 1)
  {
    vtkErrorMacro("The part has " << contours.size()
                                  << " cut contours (open loops marked by the point array CutContour); connect one "
                                     "part of vtkSplitByPlane, which has exactly one, or choose one with "
                                     "ContourPoint and UseContourPoint.");
    return;
  }
  if (!std::isfinite(this->TransitionLength) || this->TransitionLength < 0.0 || !std::isfinite(this->Radius))
  {
    vtkErrorMacro("TransitionLength must be 0 (one vessel diameter) or positive, and Radius finite.");
    return;
  }
  const std::vector<vi::CenterlinePath> paths = this->Internals->Centerlines.PathsOrError(
    this, vtkPolyData::SafeDownCast(this->GetInputDataObject(0, 0)), triangles, surface, centerline);
  if (paths.empty())
  {
    return;
  }
  this->UpdateProgress(0.3);

  const vi::MorphedPart part =
    vi::MorphCutContour(surface, paths, contours[0], this->Radius, this->TransitionLength);
  if (!part.Error.empty())
  {
    vtkErrorMacro(<< part.Error);
    return;
  }
  vtkPolyData::GetData(outputVector, 0)->ShallowCopy(vi::MakeEditedSurface(triangles, part, part.Region));
  this->UpdateProgress(1.0);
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
