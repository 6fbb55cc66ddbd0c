// Section 9.2: adaptive sqrt(3) subdivision (Kobbelt, SIGGRAPH 2000) of the
// stented wall where struts run. A selected triangle gets a vertex at its
// centroid (three triangles in place of one), and every old edge between
// two triangles refined in the same step is flipped to join their
// centroids. An old edge beside an unrefined triangle waits (Kobbelt's
// odd state): it is flipped when that neighbour is refined, and the piece
// beside it is refined only together with the neighbour, so that pieces
// are not cut again and again along a long edge into slivers. Centroid
// insertion never splits an edge, so the mesh stays conforming beside
// unrefined triangles (no T-junctions, no cracks).
#ifndef viStrutRefinement_h
#define viStrutRefinement_h

#include "VirtualInterventionFiltersModule.h"

#include "viStrutMapping.h"
#include "viStrutPattern.h"
#include "viTriangleSurface.h"

#include <vector>

namespace vi
{

// Whether triangle (a, b, c) of pattern coordinates meets a pixel that is
// not 0 (pixels as closed axis-aligned rectangles: a vertex in a pixel, a
// pixel corner in the triangle, or crossing edges). Coordinates may lie
// beyond the image: it repeats.
VIRTUALINTERVENTIONFILTERS_EXPORT bool MeetsStrut(const StrutPattern& pattern, const Eigen::Vector2d& a,
  const Eigen::Vector2d& b, const Eigen::Vector2d& c);

struct StrutRefinementParameters
{
  int Steps = 3;
  // A triangle is refined only while the edges it would get (the edge of
  // an equilateral triangle of its area, over sqrt 3) are at least this
  // long; measured by area, a sliver counts as small.
  double MinimumEdgeLength = 0.0;
};

struct StrutRefinementResult
{
  std::vector<vtkIdType> RefinedPerStep; // triangles given a centroid in each step
  std::vector<vtkIdType> FlippedPerStep;
};

// Refines `surface` in place: only triangles with stented[t], never moving
// a vertex; `stented` grows with the triangles. `coordinates` holds every
// stented vertex's WallCoordinates (others unread) and receives the new
// vertices'. New vertices sit at their triangle's centroid pushed out to
// the mean distance of its corners from the axis, so that a round tube
// stays round. New triangles take their parent's cell data (CellDataFrom)
// and no source triangle (SourceTriangle -1).
VIRTUALINTERVENTIONFILTERS_EXPORT StrutRefinementResult RefineAlongStruts(TriangleSurface& surface,
  std::vector<char>& stented, std::vector<WallCoordinates>& coordinates, const StrutMapping& mapping,
  const StrutPattern& pattern, const StrutRefinementParameters& parameters, const ProgressCallback& progress = {});

// The pattern coordinates of a triangle's corners, the ones across the phi
// seam moved by one period so that the triangle is whole.
VIRTUALINTERVENTIONFILTERS_EXPORT std::array<Eigen::Vector2d, 3> TriangleInPattern(
  const StrutMapping& mapping, const WallCoordinates& a, const WallCoordinates& b, const WallCoordinates& c);

} // namespace vi

#endif
