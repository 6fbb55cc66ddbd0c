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

namespace
{

// The region's vertices grouped by the path they lie along: the first
// path within a quarter of the nearest one's distance, so that a trunk
// which several paths share (VMTK's paths run side by side there, not on
// one line) stays with the first of them. -1 off the region.
std::vector<int> PathOfEachVertex(
  const TriangleSurface& surface, const std::vector<char>& inRegion, const std::vector<CenterlinePath>& paths)
{
  std::vector<int> path(surface.Points.size(), -1);
  if (paths.size() == 1)
  {
    for (std::size_t v = 0; v < surface.Points.size(); ++v)
    {
      path[v] = inRegion[v] ? 0 : -1;
    }
    return path;
  }
  for (std::size_t v = 0; v < surface.Points.size(); ++v)
  {
    if (!inRegion[v])
    {
      continue;
    }
    std::vector<double> distances(paths.size(), 1e300);
    double nearest = 1e300;
    for (std::size_t k = 0; k < paths.size(); ++k)
    {
      if (!paths[k].Points.empty())
      {
        distances[k] = ClosestPointOnPolyline(paths[k].Points, surface.Points[v]).Distance;
        nearest = std::min(nearest, distances[k]);
      }
    }
    for (std::size_t k = 0; k < paths.size(); ++k)
    {
      if (distances[k] <= 1.25 * nearest)
      {
        path[v] = static_cast<int>(k);
        break;
      }
    }
  }
  return path;
}

// Maps, refines and displaces the triangles with part[t] of `result`
// along path `pathId` (-1: the one most of them lie along), in place.
// False (and Error set) when the part has no length along it.
bool MapPart(StrutMapResult& result, std::vector<char>& part, const std::vector<CenterlinePath>& paths,
  const StrutPattern& pattern, const StrutMapParameters& parameters, int pathId, const ProgressCallback& progress)
{
  std::vector<char> inRegion(result.Points.size(), 0);
  std::vector<Point3> regionPoints;
  for (std::size_t t = 0; t < result.Triangles.size(); ++t)
  {
    if (part[t])
    {
      for (vtkIdType v : result.Triangles[t])
      {
        if (!inRegion[v])
        {
          inRegion[v] = 1;
          regionPoints.push_back(result.Points[v]);
        }
      }
    }
  }
  StrutMapping mapping;
  mapping.Axis = MakeStentAxis(paths, regionPoints, parameters.ReferenceNormal, pathId);
  mapping.Width = pattern.Width;
  mapping.Height = pattern.Height;
  mapping.RepeatsAround = parameters.RepeatsAround;
  mapping.RepeatsAlong = parameters.RepeatsAlong;
  mapping.Phase = parameters.Phase * Pi / 180.0;
  std::vector<WallCoordinates> coordinates(result.Points.size());
  double from = 1e300, to = -1e300;
  for (std::size_t v = 0; v < result.Points.size(); ++v)
  {
    if (inRegion[v])
    {
      coordinates[v] = LocateOnAxis(mapping.Axis, result.Points[v]);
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
    return false;
  }
  ReportProgress(progress, 0.1);

  StrutRefinementParameters refinement;
  refinement.Steps = parameters.RefinementSteps;
  const double minimumEdge = parameters.MinimumEdgeLength > 0.0 ? parameters.MinimumEdgeLength : mapping.PixelSize();
  result.MinimumEdgeLengthUsed = std::max(result.MinimumEdgeLengthUsed, minimumEdge);
  refinement.MinimumEdgeLength = minimumEdge;
  const StrutRefinementResult refined = RefineAlongStruts(result, part, coordinates, mapping, pattern, refinement,
    [&progress](double f) { ReportProgress(progress, 0.1 + 0.6 * f); });
  for (std::size_t s = 0; s < refined.RefinedPerStep.size(); ++s)
  {
    if (result.RefinedPerStep.size() <= s)
    {
      result.RefinedPerStep.push_back(0);
    }
    result.RefinedPerStep[s] += refined.RefinedPerStep[s];
  }
  const std::size_t before = result.RefinedPoints.size();
  result.RefinedPoints.insert(
    result.RefinedPoints.end(), result.Points.begin() + static_cast<std::ptrdiff_t>(before), result.Points.end());
  std::vector<Point3> undisplaced = result.Points;

  const double depth = parameters.StrutDepth > 0.0 ? parameters.StrutDepth : 0.03 * mapping.Axis.MeanRadius;
  result.StrutDepthUsed = std::max(result.StrutDepthUsed, depth);
  const std::vector<double> partDepth = DisplaceStruts(result, part, coordinates, mapping, pattern, depth);
  result.Depth.resize(result.Points.size(), 0.0);
  std::vector<char> moved(result.Points.size(), 0);
  for (std::size_t v = 0; v < moved.size(); ++v)
  {
    if (partDepth[v] > 0.0)
    {
      moved[v] = 1;
      result.Depth[v] = partDepth[v];
      result.RefinedPoints[v] = undisplaced[v];
    }
  }
  ReportProgress(progress, 0.8);
  if (parameters.SmoothingIterations > 0)
  {
    FairPoints(result, moved, parameters.SmoothingIterations, parameters.UniformLaplacian);
  }
  result.Parts.push_back(mapping);
  ReportProgress(progress, 1.0);
  return true;
}

} // namespace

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
  bool any = false;
  for (std::size_t t = 0; t < surface.Triangles.size(); ++t)
  {
    if (result.Stented[t])
    {
      any = true;
      for (vtkIdType v : surface.Triangles[t])
      {
        inRegion[v] = 1;
      }
    }
  }
  if (!any)
  {
    result.Error = parameters.UseAbscissaRange
      ? "No triangle lies within AbscissaRange along the first centerline path; set the range inside the path's "
        "length."
      : "The surface has no stented triangles (InterventionRegion 2); run vtkVirtualStent first, or turn "
        "UseAbscissaRange on and set AbscissaRange.";
    static_cast<TriangleSurface&>(result) = TriangleSurface();
    return result;
  }
  result.RefinedPoints = surface.Points;
  result.Depth.assign(surface.Points.size(), 0.0);

  // One tubular part per path the region lies along (section 9.4: a
  // bifurcated device's trunk and limbs, each mapped on its own); a
  // triangle whose corners lie along different paths (the crotch) stays as
  // it is, and so does its vertices' depth. A range is one part, on the
  // first path.
  std::vector<std::vector<char>> parts;
  std::vector<int> partPath;
  if (parameters.UseAbscissaRange)
  {
    parts.push_back(result.Stented);
    partPath.push_back(0);
  }
  else
  {
    const std::vector<int> pathOf = PathOfEachVertex(surface, inRegion, paths);
    for (std::size_t k = 0; k < paths.size(); ++k)
    {
      std::vector<char> part(surface.Triangles.size(), 0);
      std::size_t count = 0;
      for (std::size_t t = 0; t < surface.Triangles.size(); ++t)
      {
        const Triangle& tri = surface.Triangles[t];
        const int p = pathOf[tri[0]];
        part[t] = result.Stented[t] && p == static_cast<int>(k) && pathOf[tri[1]] == p && pathOf[tri[2]] == p;
        count += part[t];
      }
      if (count > 0)
      {
        parts.push_back(part);
        partPath.push_back(static_cast<int>(k));
      }
    }
  }
  for (std::size_t k = 0; k < parts.size(); ++k)
  {
    std::vector<char>& part = parts[k];
    const double start = static_cast<double>(k) / parts.size(), span = 1.0 / parts.size();
    // Earlier parts' new triangles belong to none of the later ones.
    part.resize(result.Triangles.size(), 0);
    if (!MapPart(result, part, paths, pattern, parameters, partPath[k],
          [&progress, start, span](double f) { ReportProgress(progress, start + span * f); }))
    {
      static_cast<TriangleSurface&>(result) = TriangleSurface();
      return result;
    }
    result.Stented.resize(result.Triangles.size(), 1); // new triangles are stented
  }
  result.Mapping = result.Parts.front();
  ReportProgress(progress, 1.0);
  return result;
}

} // namespace vi
