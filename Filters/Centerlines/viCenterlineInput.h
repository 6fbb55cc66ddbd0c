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

// The same without a word: the paths of `centerline` when it has points,
// else the ones computed for `surface` (any vtkPolyData; checked and
// triangulated here); empty when there are none. For the defaults that
// filters work out before they run (RequestInformation), where a failure
// is not the user's business yet.
std::vector<CenterlinePath> CenterlinePathsIfAny(vtkPolyData* surface, vtkPolyData* centerline);

} // namespace vi

#endif
