// What every filter demands of an input surface, checked once: a non-empty
// vtkPolyData with polygons and finite coordinates, returned as triangles,
// consistently oriented unless the caller measures the orientation itself.
#ifndef viSurfaceInput_h
#define viSurfaceInput_h

#include "VirtualInterventionFiltersModule.h"

#include <vtkSmartPointer.h>

#include <cstddef>
#include <string>

class vtkPolyData;

namespace vi
{

struct PreparedSurface
{
  vtkSmartPointer<vtkPolyData> Triangles; // null when Error is set
  std::string Error;                      // one sentence that says what to change
  bool WasTriangulated = false;           // other polygons were split
  std::size_t FlippedTriangles = 0;       // turned to agree with their neighbours
};

enum class Orientation
{
  MakeConsistent, // triangles that face against their neighbours are flipped
  Keep            // as the input has it (for vtkSurfaceIntegrity, which reports it)
};

VIRTUALINTERVENTIONFILTERS_EXPORT PreparedSurface PrepareSurface(
  vtkPolyData* input, Orientation orientation = Orientation::MakeConsistent);

} // namespace vi

#endif
