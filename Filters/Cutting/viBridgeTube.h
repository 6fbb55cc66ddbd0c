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
#include "viRingStitch.h"
#include "viTriangleSurface.h"

#include <functional>

#include <string>
#include <vector>

namespace vi
{

// The pieces of the tube that the bisected device (viBisectBifurcation)
// builds its body and limbs from.

// A contour's circle: centroid, the normal its order turns about
// (right-hand rule), mean radius, and whether it is a circle already (to
// the precision the morph leaves it at).
struct LoopCircle
{
  Point3 Center = Point3::Zero();
  Point3 Normal = Point3::UnitZ();
  double Radius = 0.0;
  bool IsCircle = false;
};
VIRTUALINTERVENTIONFILTERS_EXPORT LoopCircle MeasureCircle(
  const std::vector<Point3>& points, const std::vector<vtkIdType>& loop);

// Even spacing along the contour, vertex 0 fixed: by angle on a circle (so
// that it stays one), by arc length along the polygon otherwise (so that
// its shape stays). A vertex goes only part of the way, or stays, where the
// whole way would turn one of its `triangles` by more than 45 degrees.
VIRTUALINTERVENTIONFILTERS_EXPORT void Redistribute(std::vector<Point3>& points, const std::vector<Triangle>& triangles,
  const std::vector<vtkIdType>& loop, const LoopCircle& circle);

// Angle of p about the axis point c in the frame (x, y).
VIRTUALINTERVENTIONFILTERS_EXPORT double AngleIn(const Point3& p, const Point3& c, const Point3& x, const Point3& y);

// Angles unwrapped to increase from the first.
VIRTUALINTERVENTIONFILTERS_EXPORT std::vector<double> Unwrapped(std::vector<double> angles);

// The device's axis: the given path, resampled at half an edge and smoothed
// with its ends held, over a length of about half the tube's radius: a
// centerline's wiggles at that scale would tilt neighbouring rings against
// each other, and on the inside of an S-bend bring the wall closer to the
// axis than the radius. Each pass spreads a kink by about half an edge, so
// n passes smooth over sqrt(n) half-edges; where the radius exceeds 20
// edges, the same spread is taken at a spacing of radius / 40 in fewer
// passes.
VIRTUALINTERVENTIONFILTERS_EXPORT std::vector<Point3> SmoothedAxis(
  const std::vector<Point3>& axis, double edge, double radius);

// The axis starts at the first contour's centre square to its plane and
// ends at the second's square to its plane. The given path (a centerline,
// which passes the cuts near but not exactly at the centres, and not
// exactly square to them) gets a correction at each end that moves its end
// point onto the centre and turns its tangent into the plane's normal. Both
// parts fade out over four radii (or less on a short axis) with profiles
// whose second derivative vanishes where they end, so that the correction
// bends the tube no tighter than it must: a turn of d radians over a length
// b curves it by about 6 d / b.
VIRTUALINTERVENTIONFILTERS_EXPORT std::vector<Point3> AlignedEnds(const std::vector<Point3>& path,
  const Point3& firstCenter, Point3 firstNormal, const Point3& secondCenter, Point3 secondNormal, double radius);

// How sharply the axis (arc: its ArcLengths) bends at abscissa s, over
// `reach` each way (a radius: the scale at which a tube cuts into itself).
VIRTUALINTERVENTIONFILTERS_EXPORT double AxisCurvature(
  const std::vector<Point3>& axis, const std::vector<double>& arc, double s, double reach);

// Abscissae of the rings along the axis, from 0 to its length: one ring
// edge apart (ringEdgeAt), wider where the axis bends by the tube's
// radiusAt (measured over `reach`).
VIRTUALINTERVENTIONFILTERS_EXPORT std::vector<double> RingStations(const std::vector<Point3>& axis,
  const std::vector<double>& arc, const std::function<double(double)>& radiusAt,
  const std::function<double(double)>& ringEdgeAt, double reach);

// A contour as the last ring of a tube whose rings run in the frame (x, y)
// about `center`: from the vertex nearest center + radius x, against the
// contour's order (so that the band meets the surface beyond it
// consistently). Sets `error` when the contour runs the other way.
VIRTUALINTERVENTIONFILTERS_EXPORT Ring ClosingRing(const std::vector<Point3>& points,
  const std::vector<vtkIdType>& contour, const Point3& center, const Point3& x, const Point3& y, double radius,
  std::string& error);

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
  std::vector<std::size_t> NewPointRings; // the ring (index into Axis) of each of them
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

// Appends a device's triangles to `surface` (whose first `inputTriangles`
// are the input's): new (no source triangle), InterventionRegion Device in
// `region` (Untouched before them), taking the cell data of the first wall
// triangle at `contour`. Shared by the bridge and the bisection.
VIRTUALINTERVENTIONFILTERS_EXPORT void AppendDevice(TriangleSurface& surface, std::vector<unsigned char>& region,
  std::size_t inputTriangles, const std::vector<Triangle>& device, const std::vector<vtkIdType>& contour);

// BuildBridgeTube on a surface read from the input (no provenance yet); the
// axis, when given, is first run from the first contour to the second.
VIRTUALINTERVENTIONFILTERS_EXPORT BridgedSurface BridgeCutContours(
  const TriangleSurface& surface, BridgeParameters parameters);

// A tube's closed end (section 7.1's Π4, a bypass graft's immersed ends):
// a ring of `count` vertices on the circle (center, normal, radius),
// appended to `surface` (each inserted from the point `dataFrom`), and a
// planar fan about its centre that uses the directed edges
// Ring[k] -> Ring[k + 1], so that the ring is a contour for
// BuildBridgeTube. The ring runs counterclockwise about `normal`, or
// clockwise with `clockwise` (as an inward-facing surface's contours run).
struct ClosedEnd
{
  std::vector<vtkIdType> Ring;
  std::vector<Triangle> Disc;
};
VIRTUALINTERVENTIONFILTERS_EXPORT ClosedEnd AddClosedEnd(TriangleSurface& surface, const Point3& center,
  const Point3& normal, double radius, std::size_t count, bool clockwise, vtkIdType dataFrom);

} // namespace vi

#endif
