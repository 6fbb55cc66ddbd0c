#include "viFilterInput.h"

#include "viSurfaceInput.h"

#include <vtkAlgorithm.h>
#include <vtkPolyData.h>

namespace vi
{

vtkSmartPointer<vtkPolyData> TriangleSurfaceOrError(vtkAlgorithm* filter, vtkPolyData* input)
{
  PreparedSurface surface = PrepareSurface(input);
  if (!surface.Error.empty())
  {
    vtkErrorWithObjectMacro(filter, << surface.Error);
    return nullptr;
  }
  if (surface.WasTriangulated)
  {
    vtkWarningWithObjectMacro(filter, "The input has polygons other than triangles; they were triangulated.");
  }
  return surface.Triangles;
}

} // namespace vi
