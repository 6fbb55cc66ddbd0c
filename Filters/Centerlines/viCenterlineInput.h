// The centerline a filter works along, on the VTK side: the one connected
// to its optional port, or, when none is, the one the centerline core
// computes. Here rather than in Core because it calls the Centerlines core.
#ifndef viCenterlineInput_h
#define viCenterlineInput_h

#include "viCenterlineGeometry.h"
#include "viTriangleSurface.h"

#include <vector>

class vtkAlgorithm;
class vtkPolyData;

namespace vi
{

// The paths of the centerline on a filter's optional port, or, when nothing
// is connected there, the ones ComputeCenterlines (the core behind
// vtkVesselCenterline) computes for `surface`.
// `triangles` is `surface` read by ToTriangleSurface (read once by the
// caller); `surface` gives the cap labels. Empty after one error sentence
// on `filter`.
std::vector<CenterlinePath> CenterlinePathsOrError(
  vtkAlgorithm* filter, vtkPolyData* surface, const TriangleSurface& triangles, vtkPolyData* centerline);

} // namespace vi

#endif
