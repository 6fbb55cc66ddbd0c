// The VTK side of input checking, shared by every filter's RequestData:
// PrepareSurface's verdict reported on the filter itself, so that its
// ErrorEvent and WarningEvent observers hear it.
#ifndef viFilterInput_h
#define viFilterInput_h

#include "viCenterlineGeometry.h"

#include <vtkSmartPointer.h>

#include <vector>

class vtkAlgorithm;
class vtkPolyData;

namespace vi
{

// The input as triangles, or null after one error sentence on `filter`;
// a warning when other polygons had to be triangulated.
vtkSmartPointer<vtkPolyData> TriangleSurfaceOrError(vtkAlgorithm* filter, vtkPolyData* input);

// The paths of the centerline on a filter's optional port, or, when nothing
// is connected there, the ones vtkVesselCenterline computes for `surface`.
// Empty after one error sentence on `filter`.
std::vector<CenterlinePath> CenterlinePathsOrError(vtkAlgorithm* filter, vtkPolyData* surface, vtkPolyData* centerline);

} // namespace vi

#endif
