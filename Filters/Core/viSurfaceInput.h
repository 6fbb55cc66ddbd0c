// What every filter demands of an input surface, checked once: a non-empty
// vtkPolyData with polygons and finite coordinates, returned as triangles.
#ifndef viSurfaceInput_h
#define viSurfaceInput_h

#include "VirtualInterventionFiltersModule.h"

#include <vtkSmartPointer.h>

#include <string>

class vtkPolyData;

namespace vi
{

struct PreparedSurface
{
  vtkSmartPointer<vtkPolyData> Triangles; // null when Error is set
  std::string Error;                      // one sentence that says what to change
  bool WasTriangulated = false;           // other polygons were split
};

VIRTUALINTERVENTIONFILTERS_EXPORT PreparedSurface PrepareSurface(vtkPolyData* input);

} // namespace vi

#endif
