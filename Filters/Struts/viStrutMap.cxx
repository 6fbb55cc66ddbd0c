#include "viStrutMap.h"

#include "viStrutDisplacement.h"
#include "viStrutRefinement.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace vi
{

std::vector<char> TrianglesInAbscissaRange(
  const TriangleSurface& surface, const std::vector<CenterlinePath>& paths, double from, double to)
{
  std::vector<char> inside(surface.Triangles.size(), 0);
  if (paths.empty() || paths[0].Points.size() < 2)
  {
    return inside;
  }
  std::vector<char> pointInside(surface.Points.size(), 0);
  std::vector<char> used(surface.Points.size(), 0);
  for (const Triangle& tri : surface.Triangles)
  {
    for (vtkIdType v : tri)
    {
      used[v] = 1;
    }
  }
  for (std::size_t v = 0; v < surface.Points.size(); ++v)
  {
    if (!used[v])
    {
      continue;
    }
    const PolylineLocation onFirst = ClosestPointOnPolyline(paths[0].Points, surface.Points[v]);
    if (onFirst.Abscissa < from || onFirst.Abscissa > to)
    {
      continue;
    }
    const CenterlineLocation nearest = ProjectOntoCenterlines(paths, surface.Points[v]);
    pointInside[v] = onFirst.Distance <= nearest.Location.Distance * (1.0 + 1e-9) ? 1 : 0;
  }
  for (std::size_t t = 0; t < surface.Triangles.size(); ++t)
  {
    const Triangle& tri = surface.Triangles[t];
    inside[t] = pointInside[tri[0]] && pointInside[tri[1]] && pointInside[tri[2]];
  }
  return inside;
}

StrutMapResult MapStruts(const TriangleSurface& surface, const std::vector<char>& stented,
  const std::vector<CenterlinePath>& paths, const StrutPattern& pattern, const StrutMapParameters& parameters,
  const ProgressCallback& progress)
{
  StrutMapResult result;
  std::ostringstream error;
  if (pattern.Empty() || pattern.Intensity.size() != static_cast<std::size_t>(pattern.Width) * pattern.Height)
  {
    result.Error = "The strut pattern is empty; give a 2D image with struts not 0 (vtkStrutPatternSource makes one).";
    return result;
  }
  if (!(parameters.RepeatsAround > 0.0) || !(parameters.RepeatsAlong > 0.0) ||
    !std::isfinite(parameters.RepeatsAround) || !std::isfinite(parameters.RepeatsAlong))
  {
    error << "PatternRepeats is " << parameters.RepeatsAround << ", " << parameters.RepeatsAlong
          << "; set both to positive numbers of pattern images around and along the stent.";
    result.Error = error.str();
    return result;
  }
  if (parameters.RefinementSteps < 0 || parameters.SmoothingIterations < 0)
  {
    error << "RefinementSteps is " << parameters.RefinementSteps << " and SmoothingIterations "
          << parameters.SmoothingIterations << "; set both to 0 or more.";
    result.Error = error.str();
    return result;
  }
  if (!HasDirectedPath(paths))
  {
    result.Error = "The centerline has no path of two or more points; connect a centerline along the stent.";
    return result;
  }

  static_cast<TriangleSurface&>(result) = surface;
  result.Stented = parameters.UseAbscissaRange
    ? TrianglesInAbscissaRange(surface, paths, parameters.AbscissaRange[0], parameters.AbscissaRange[1])
    : stented;
  result.Stented.resize(surface.Triangles.size(), 0);
  std::vector<char> inRegion(surface.Points.size(), 0);
  std::vector<Point3> regionPoints;
  for (std::size_t t = 0; t < surface.Triangles.size(); ++t)
  {
    if (result.Stented[t])
    {
      for (vtkIdType v : surface.Triangles[t])
      {
        if (!inRegion[v])
        {
          inRegion[v] = 1;
          regionPoints.push_back(surface.Points[v]);
        }
      }
    }
  }
  if (regionPoints.empty())
  {
    result.Error = parameters.UseAbscissaRange
      ? "No triangle lies within AbscissaRange along the first centerline path; set the range inside the path's "
        "length."
      : "The surface has no stented triangles (InterventionRegion 2); run vtkVirtualStent first, or turn "
        "UseAbscissaRange on and set AbscissaRange.";
    static_cast<TriangleSurface&>(result) = TriangleSurface();
    return result;
  }

  StrutMapping& mapping = result.Mapping;
  mapping.Axis = MakeStentAxis(paths, regionPoints, parameters.ReferenceNormal, parameters.UseAbscissaRange ? 0 : -1);
  mapping.Width = pattern.Width;
  mapping.Height = pattern.Height;
  mapping.RepeatsAround = parameters.RepeatsAround;
  mapping.RepeatsAlong = parameters.RepeatsAlong;
  mapping.Phase = parameters.Phase * Pi / 180.0;
  std::vector<WallCoordinates> coordinates(surface.Points.size());
  double from = 1e300, to = -1e300;
  for (std::size_t v = 0; v < surface.Points.size(); ++v)
  {
    if (inRegion[v])
    {
      coordinates[v] = LocateOnAxis(mapping.Axis, surface.Points[v]);
      from = std::min(from, coordinates[v].Abscissa);
      to = std::max(to, coordinates[v].Abscissa);
    }
  }
  if (parameters.UseAbscissaRange)
  {
    from = parameters.AbscissaRange[0];
    to = parameters.AbscissaRange[1];
  }
  mapping.Start = from;
  mapping.Length = to - from;
  if (!(mapping.Length > 0.0))
  {
    result.Error = "The stented region has no length along the centerline; mark a longer region (InterventionRegion "
                   "2) or widen AbscissaRange.";
    static_cast<TriangleSurface&>(result) = TriangleSurface();
    return result;
  }
  ReportProgress(progress, 0.1);

  StrutRefinementParameters refinement;
  refinement.Steps = parameters.RefinementSteps;
  result.MinimumEdgeLengthUsed = parameters.MinimumEdgeLength > 0.0 ? parameters.MinimumEdgeLength : mapping.PixelSize();
  refinement.MinimumEdgeLength = result.MinimumEdgeLengthUsed;
  const StrutRefinementResult refined = RefineAlongStruts(result, result.Stented, coordinates, mapping, pattern,
    refinement, [&progress](double f) { ReportProgress(progress, 0.1 + 0.6 * f); });
  result.RefinedPerStep = refined.RefinedPerStep;
  result.RefinedPoints = result.Points;

  result.StrutDepthUsed = parameters.StrutDepth > 0.0 ? parameters.StrutDepth : 0.03 * mapping.Axis.MeanRadius;
  result.Depth = DisplaceStruts(result, result.Stented, coordinates, mapping, pattern, result.StrutDepthUsed);
  ReportProgress(progress, 0.8);
  if (parameters.SmoothingIterations > 0)
  {
    std::vector<char> moved(result.Points.size(), 0);
    for (std::size_t v = 0; v < moved.size(); ++v)
    {
      moved[v] = result.Depth[v] > 0.0 ? 1 : 0;
    }
    FairPoints(result, moved, parameters.SmoothingIterations, parameters.UniformLaplacian);
  }
  ReportProgress(progress, 1.0);
  return result;
}

} // namespace vi
