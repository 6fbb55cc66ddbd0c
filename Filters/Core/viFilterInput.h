// The VTK side of input checking, shared by every filter's RequestData:
// PrepareSurface's verdict reported on the filter itself, so that its
// ErrorEvent and WarningEvent observers hear it.
#ifndef viFilterInput_h
#define viFilterInput_h

#include "VirtualInterventionFiltersModule.h"
#include "viCenterlineGeometry.h"
#include "viSurfaceInput.h"
#include "viTriangleSurface.h"

#include <vtkSmartPointer.h>

#include <vector>

class vtkAlgorithm;
class vtkInformation;
class vtkPolyData;

namespace vi
{

// The input as triangles, or null after one error sentence on `filter`;
// a warning when other polygons had to be triangulated or triangles
// flipped to agree with their neighbours.
vtkSmartPointer<vtkPolyData> TriangleSurfaceOrError(
  vtkAlgorithm* filter, vtkPolyData* input, Orientation orientation = Orientation::MakeConsistent);

// The boundary loops of `triangles` (`surface` read by ToTriangleSurface)
// whose vertices the point array CutContour marks (the cuts
// vtkSplitByPlane made), each ordered as its triangles run (they use the
// directed edges loop[k] -> loop[k + 1]).
VIRTUALINTERVENTIONFILTERS_EXPORT std::vector<std::vector<vtkIdType>> MarkedContours(
  vtkPolyData* surface, const TriangleSurface& triangles);

// The whole edited surface as vtkPolyData (MakeSurfacePart of every
// triangle), its cells marked with `region` in the cell array
// InterventionRegion where `region` is not 0, keeping values the array had
// (passed through from an earlier filter) elsewhere.
vtkSmartPointer<vtkPolyData> MakeEditedSurface(
  vtkPolyData* input, const TriangleSurface& surface, const std::vector<unsigned char>& region);

// A point parameter (vtkSetVector3Macro's double[3]) read into a Point3,
// and a Point3 written into one (a Default* getter's member).
inline Point3 ReadPointParameter(const double point[3])
{
  return Point3(point[0], point[1], point[2]);
}
inline void StorePointParameter(const Point3& point, double target[3])
{
  for (int k = 0; k < 3; ++k)
  {
    target[k] = point[k];
  }
}

} // namespace vi

#endif
