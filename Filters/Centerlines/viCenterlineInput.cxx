#include "viCenterlineInput.h"

#include "viCenterlines.h"
#include "viOpenings.h"
#include "viSurfaceInput.h"
#include "viTriangleSurface.h"

#include <vtkAlgorithm.h>
#include <vtkPolyData.h>

namespace vi
{

namespace
{

Centerlines ComputeFor(vtkPolyData* surface, const TriangleSurface& triangles)
{
  const std::optional<std::vector<int>> faceIds = ReadModelFaceIds(surface);
  CenterlineOptions options;
  options.ModelFaceIds = faceIds ? &*faceIds : nullptr;
  return ComputeCenterlines(triangles, options);
}

} // namespace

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
  Centerlines computed = ComputeFor(surface, triangles);
  if (computed.Paths.empty())
  {
    vtkErrorWithObjectMacro(
      filter, "No centerline is connected on port 1, and none could be computed: " << computed.Error);
    return {};
  }
  return std::move(computed.Paths);
}

std::vector<CenterlinePath> CenterlinePathsIfAny(vtkPolyData* surface, vtkPolyData* centerline)
{
  if (centerline && centerline->GetNumberOfPoints() > 0)
  {
    return ReadCenterlinePaths(centerline);
  }
  const PreparedSurface prepared = PrepareSurface(surface);
  if (!prepared.Error.empty())
  {
    return {};
  }
  return ComputeFor(prepared.Triangles, ToTriangleSurface(prepared.Triangles)).Paths;
}

bool CenterlineCache::Holds(vtkPolyData* input) const
{
  return input && input == this->Input && input->GetMTime() == this->InputTime && !this->Paths.empty();
}

void CenterlineCache::Keep(vtkPolyData* input, const std::vector<CenterlinePath>& paths)
{
  this->Input = input;
  this->InputTime = input ? input->GetMTime() : 0;
  this->Paths = paths;
}

std::vector<CenterlinePath> CenterlineCache::PathsOrError(vtkAlgorithm* filter, vtkPolyData* input,
  vtkPolyData* surface, const TriangleSurface& triangles, vtkPolyData* centerline)
{
  if (centerline && centerline->GetNumberOfPoints() > 0)
  {
    return CenterlinePathsOrError(filter, surface, triangles, centerline);
  }
  if (!this->Holds(input))
  {
    this->Keep(input, CenterlinePathsOrError(filter, surface, triangles, nullptr));
  }
  return this->Paths;
}

std::vector<CenterlinePath> CenterlineCache::PathsIfAny(vtkPolyData* input, vtkPolyData* centerline)
{
  if (centerline && centerline->GetNumberOfPoints() > 0)
  {
    return ReadCenterlinePaths(centerline);
  }
  if (!this->Holds(input))
  {
    this->Keep(input, CenterlinePathsIfAny(input, nullptr));
  }
  return this->Paths;
}

} // namespace vi
