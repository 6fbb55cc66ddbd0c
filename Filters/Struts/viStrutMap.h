// Section 9.4, the complete algorithm behind vtkStrutMap: the stented
// region's axis and mapping (9.1), refinement along the struts (9.2), the
// struts pressed in and faired (9.3). Everything outside the region keeps
// its vertices bit for bit and its triangles as they were.
#ifndef viStrutMap_h
#define viStrutMap_h

#include "VirtualInterventionFiltersModule.h"

#include "viCenterlineGeometry.h"
#include "viStrutMapping.h"
#include "viStrutPattern.h"
#include "viTriangleSurface.h"

#include <string>
#include <vector>

namespace vi
{

struct StrutMapParameters
{
  double StrutDepth = 0.0;        // <= 0: 3 % of the region's mean radius
  int RefinementSteps = 3;
  double MinimumEdgeLength = 0.0; // <= 0: one pixel of the pattern on the wall
  int SmoothingIterations = 1;
  bool UniformLaplacian = false;
  double RepeatsAround = 1.0, RepeatsAlong = 1.0;
  double Phase = 0.0; // degrees
  Point3 ReferenceNormal = Point3::Zero(); // phi = 0 at the axis's start (zero: any)
  // Instead of the given region: the triangles whose corners all project
  // onto the first path between these abscissas.
  bool UseAbscissaRange = false;
  double AbscissaRange[2] = { 0.0, 0.0 };
};

struct StrutMapResult : TriangleSurface
{
  std::vector<char> Stented;          // per output triangle
  std::vector<double> Depth;          // per output point, before smoothing
  std::vector<Point3> RefinedPoints;  // the points before displacement
  StrutMapping Mapping;               // of the first part
  std::vector<StrutMapping> Parts;    // one per path the region lies along
  std::vector<vtkIdType> RefinedPerStep;
  double StrutDepthUsed = 0.0, MinimumEdgeLengthUsed = 0.0;
  std::string Error;
};

// The triangles whose three corners lie, on paths[0], between `from` and
// `to`, and nearer no other path (a shared trunk counts as path 0's).
VIRTUALINTERVENTIONFILTERS_EXPORT std::vector<char> TrianglesInAbscissaRange(
  const TriangleSurface& surface, const std::vector<CenterlinePath>& paths, double from, double to);

// `stented` marks the region's triangles (read unless UseAbscissaRange).
// A region along several paths (a bifurcated graft's trunk and limbs) is
// mapped part by part, each along its own path from its own start.
VIRTUALINTERVENTIONFILTERS_EXPORT StrutMapResult MapStruts(const TriangleSurface& surface,
  const std::vector<char>& stented, const std::vector<CenterlinePath>& paths, const StrutPattern& pattern,
  const StrutMapParameters& parameters, const ProgressCallback& progress = {});

} // namespace vi

#endif
