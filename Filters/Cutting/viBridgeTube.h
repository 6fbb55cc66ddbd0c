// The device tube of section 5.3: rings of evenly spaced vertices along an
// axis between two open contours, their radius and vertex count varying
// linearly from one contour to the other, the reference vertex carried from
// ring to ring by the paper's formula so that the tube does not twist, and
// neighbouring rings stitched by angular distance. The contours' own
// vertices are the first and last rings, so the tube is watertight with the
// surface around it.
#ifndef viBridgeTube_h
#define viBridgeTube_h

#include "VirtualInterventionFiltersModule.h"
#include "viTriangleSurface.h"

#include <string>
#include <vector>

namespace vi
{

struct BridgeParameters
{
  // The two contours, each ordered so that the surface beside it uses the
  // directed edges Loop[k] -> Loop[k + 1] (as an opening's boundary loop
  // runs). First is where the axis starts.
  std::vector<vtkIdType> First;
  std::vector<vtkIdType> Second;
  // The tube's axis, for example the centerline between the cuts; near its
  // ends it is bent onto the contours' centres and normals. Fewer than two
  // points: a straight axis between the centres.
  std::vector<Point3> Axis;
  // Radii at the two ends (<= 0: the contour's mean distance from its
  // centroid).
  double FirstRadius = 0.0;
  double SecondRadius = 0.0;
  // Where a contour is a circle already (the morph's), its centre and the
  // normal of its plane: the tube keeps the contour on that circle and
  // starts its axis there. Unset (zero normal): measured from the contour.
  Point3 FirstCenter = Point3::Zero(), FirstNormal = Point3::Zero();
  Point3 SecondCenter = Point3::Zero(), SecondNormal = Point3::Zero();
};

struct BridgeResult
{
  std::string Error;
  std::vector<Point3> Axis; // as used: from the first centroid to the second
  std::vector<double> Radii; // per axis point
  std::vector<Triangle> Triangles;
  std::vector<vtkIdType> NewPoints; // ids of the ring vertices the tube added
  std::size_t Rings = 0;
};

// Adds the tube's vertices to `surface` (Points and Inserted: each ring
// vertex interpolates the contour vertices at its angle at both ends) and
// returns its triangles; the contours' vertices are moved along their
// contour to even spacing. Inserted must be complete for the points before
// (the new points are appended to both).
VIRTUALINTERVENTIONFILTERS_EXPORT BridgeResult BuildBridgeTube(
  TriangleSurface& surface, const BridgeParameters& parameters);

// A surface with a tube stitched in between its two cut contours: the
// input's triangles, then the tube's (InterventionRegion Device, taking
// the cell data of a wall triangle at the first contour).
struct BridgedSurface : TriangleSurface
{
  std::string Error;
  std::vector<unsigned char> Region;
  BridgeResult Tube;
};

// BuildBridgeTube on a surface read from the input (no provenance yet); the
// axis, when given, is first run from the first contour to the second.
VIRTUALINTERVENTIONFILTERS_EXPORT BridgedSurface BridgeCutContours(
  const TriangleSurface& surface, BridgeParameters parameters);

} // namespace vi

#endif
