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

// The two above for a filter that asks more than once for the same input:
// ParaView asks once for the point handles' defaults (RequestInformation)
// and once to run (RequestData), and again on every change of a parameter,
// while a computed centerline depends on the surface alone (a second on a
// large aorta). The computed paths are kept while `input` (the filter's
// port 0 data object) is the same object, unmodified; a connected
// centerline is read each time.
class CenterlineCache
{
public:
  std::vector<CenterlinePath> PathsOrError(vtkAlgorithm* filter, vtkPolyData* input, vtkPolyData* surface,
    const TriangleSurface& triangles, vtkPolyData* centerline);
  std::vector<CenterlinePath> PathsIfAny(vtkPolyData* input, vtkPolyData* centerline);

private:
  bool Holds(vtkPolyData* input) const;
  void Keep(vtkPolyData* input, const std::vector<CenterlinePath>& paths);

  const vtkPolyData* Input = nullptr; // compared, never dereferenced
  unsigned long long InputTime = 0;
  std::vector<CenterlinePath> Paths;
};

} // namespace vi

#endif
