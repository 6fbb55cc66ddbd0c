// Ordered boundary loops of a triangle surface: the openings of a vessel
// (inlets, outlets) and the cut contours that the interventions create.
// Not wrapped; shared by every filter that needs to find an opening.
#ifndef viBoundaryLoops_h
#define viBoundaryLoops_h

#include "VirtualInterventionFiltersModule.h"

#include "viTriangleSurface.h"

#include <vector>

namespace vi
{

struct BoundaryLoop
{
  // Point ids in the order that follows the orientation of the adjacent
  // triangles; the loop is closed implicitly (last connects to first).
  std::vector<vtkIdType> PointIds;
  // Edge-length weighted, so that uneven vertex spacing does not bias it.
  Eigen::Vector3d Centroid = Eigen::Vector3d::Zero();
  // Length-weighted mean distance from the centroid to the loop.
  double MeanRadius = 0.0;
  // Least-squares plane through the loop; the normal follows the loop's
  // orientation (right-hand rule). Loops run as their triangles do, so at an
  // opening of an outward-oriented surface it points into the vessel.
  Eigen::Vector3d PlaneNormal = Eigen::Vector3d::UnitZ();
  // Largest distance of a loop vertex from the best-fit plane.
  double PlaneDeviation = 0.0;
  double Perimeter = 0.0;
  // Area of the loop's vector area, i.e. of its projection onto the plane.
  double Area = 0.0;
};

// All boundary loops of the triangles of `surface`.
// An edge is on the boundary when exactly one triangle uses it. Where a
// vertex is pinched (several boundary edges leave it), loops are still
// closed, taking the outgoing edges in the order found.
VIRTUALINTERVENTIONFILTERS_EXPORT std::vector<BoundaryLoop> ExtractBoundaryLoops(const TriangleSurface& surface);

// Centroid, radius, plane and area of a loop given by its ordered points.
VIRTUALINTERVENTIONFILTERS_EXPORT BoundaryLoop MeasureLoop(
  const std::vector<Eigen::Vector3d>& points);

// The same, for a loop whose PointIds index `points`.
VIRTUALINTERVENTIONFILTERS_EXPORT void MeasureLoop(const std::vector<Point3>& points, BoundaryLoop& loop);

} // namespace vi

#endif
