#include "viCenterlineInput.h"

#include "viCenterlines.h"
#include "viOpenings.h"
#include "viTriangleSurface.h"

#include <vtkAlgorithm.h>
#include <vtkPolyData.h>

namespace vi
{

std::vector<CenterlinePath> CenterlinePathsOrError(
  vtkAlgorithm* filter, vtkPolyData* surface, const TriangleSurface& triangles, vtkPolyData* centerline)
{
  if (centerline && centerline->GetNumberOfPoints() > 0)
  {
    std::vector<CenterlinePath> paths = ReadCenterlinePaths(centerline);
    if (!HasDirectedPath(paths))
    {
      vtkErrorWithObjectMacro(filter, "The centerline on port 1 has no polyline of two or more points; connect a "
                                      "centerline, or disconnect port 1 to have one computed.");
      return {};
    }
    return paths;
  }
  const std::optional<std::vector<int>> faceIds = ReadModelFaceIds(surface);
  CenterlineOptions options;
  options.ModelFaceIds = faceIds ? &*faceIds : nullptr;
  Centerlines computed = ComputeCenterlines(triangles, options);
  if (computed.Paths.empty())
  {
    vtkErrorWithObjectMacro(
      filter, "No centerline is connected on port 1, and none could be computed: " << computed.Error);
    return {};
  }
  return std::move(computed.Paths);
}

} // namespace vi
