// Centerline arithmetic shared by the filters: arc length, closest point and
// projection, parallel-transport frames, resampling. Pure geometry on point
// sequences; the vtkPolyData helpers at the end only read and write
// VMTK-style centerlines (polylines with MaximumInscribedSphereRadius).
#ifndef viCenterlineGeometry_h
#define viCenterlineGeometry_h

#include "VirtualInterventionFiltersModule.h"

#include "viTypes.h"

#include <vtkSmartPointer.h>

#include <vector>

class vtkPolyData;

namespace vi
{

// One centerline path: points with a radius each (0 where unknown).
struct CenterlinePath
{
  std::vector<Point3> Points;
  std::vector<double> Radii;
};

// Cumulative arc length: result[0] = 0, result.back() = total length.
VIRTUALINTERVENTIONFILTERS_EXPORT std::vector<double> ArcLengths(const std::vector<Point3>& points);

// Where a point projects onto a polyline.
struct PolylineLocation
{
  std::size_t Segment = 0; // between Points[Segment] and Points[Segment + 1]
  double T = 0.0;          // 0..1 along that segment
  Point3 Point = Point3::Zero();
  double Distance = 0.0;
  double Abscissa = 0.0; // arc length from the first point
};

// Closest point of segment `segment` (Points[segment] to Points[segment +
// 1]) to `query`; its Abscissa is left 0.
VIRTUALINTERVENTIONFILTERS_EXPORT PolylineLocation ClosestPointOnSegment(
  const std::vector<Point3>& points, std::size_t segment, const Point3& query);

// Closest point of the polyline to `query` (a single point is its own
// polyline). Requires at least one point. On the inside of a bend two
// segments can be equally near (a lofted mesh puts whole rings of vertices
// in the plane that bisects a joint); a later segment wins only when it is
// nearer by more than `tie`, so that such vertices all take the earlier one
// instead of whichever rounding favours.
VIRTUALINTERVENTIONFILTERS_EXPORT PolylineLocation ClosestPointOnPolyline(
  const std::vector<Point3>& points, const Point3& query, double tie = 0.0);

// The point at arc length `abscissa` (clamped to the polyline).
VIRTUALINTERVENTIONFILTERS_EXPORT PolylineLocation LocateAbscissa(
  const std::vector<Point3>& points, const std::vector<double>& arcLengths, double abscissa);

// Linear interpolation of a per-point value at a location.
VIRTUALINTERVENTIONFILTERS_EXPORT double InterpolateAt(
  const std::vector<double>& values, const PolylineLocation& location);

// Unit tangents by central differences (one-sided at the ends); repeated
// points take the tangent of their neighbours.
VIRTUALINTERVENTIONFILTERS_EXPORT std::vector<Point3> Tangents(const std::vector<Point3>& points);

// The unit tangent at a location: the Tangents of its segment's two ends,
// interpolated.
VIRTUALINTERVENTIONFILTERS_EXPORT Point3 TangentAt(const std::vector<Point3>& points, const PolylineLocation& location);

// The same from the polyline's Tangents, computed once by a caller that
// asks at many places (TangentAt computes them on every call).
VIRTUALINTERVENTIONFILTERS_EXPORT Point3 InterpolatedTangent(
  const std::vector<Point3>& tangents, const PolylineLocation& location);

// Whether some path has two or more points, and so a direction.
VIRTUALINTERVENTIONFILTERS_EXPORT bool HasDirectedPath(const std::vector<CenterlinePath>& paths);

// Rotation-minimizing (parallel-transport) frame along a polyline, by the
// double-reflection method, so that tubes built on it do not twist.
struct Frame
{
  Point3 Tangent;
  Point3 Normal;
  Point3 Binormal;
};
// `initialNormal` (projected to be perpendicular to the first tangent) fixes
// the frame's rotation; a zero vector picks one.
VIRTUALINTERVENTIONFILTERS_EXPORT std::vector<Frame> ParallelTransportFrames(
  const std::vector<Point3>& points, const Point3& initialNormal = Point3::Zero());

// Points at equal arc-length spacing (the last point is kept exactly), at
// most `spacing` apart; radii are interpolated linearly.
VIRTUALINTERVENTIONFILTERS_EXPORT CenterlinePath ResamplePath(const CenterlinePath& path, double spacing);

// The path between two abscissas (from <= to): the points at both, and the
// path's own points strictly between.
VIRTUALINTERVENTIONFILTERS_EXPORT std::vector<Point3> PathBetween(
  const std::vector<Point3>& points, double from, double to);

// The path's points from `abscissa` on, forward (increasing abscissa) or
// backward, starting with the point at `abscissa` itself.
VIRTUALINTERVENTIONFILTERS_EXPORT std::vector<Point3> PathFrom(
  const std::vector<Point3>& points, double abscissa, bool forward);

// Every polyline cell of `centerlines` as a path; the radius comes from
// `MaximumInscribedSphereRadius` when present.
VIRTUALINTERVENTIONFILTERS_EXPORT std::vector<CenterlinePath> ReadCenterlinePaths(vtkPolyData* centerlines);

// VMTK-style centerlines: one polyline per path, point data
// MaximumInscribedSphereRadius and Abscissa, cell data CenterlineIds.
VIRTUALINTERVENTIONFILTERS_EXPORT vtkSmartPointer<vtkPolyData> MakeCenterlinePolyData(
  const std::vector<CenterlinePath>& paths);

// The closest point over all paths.
struct CenterlineLocation
{
  std::size_t Path = 0;
  PolylineLocation Location;
};
VIRTUALINTERVENTIONFILTERS_EXPORT CenterlineLocation ProjectOntoCenterlines(
  const std::vector<CenterlinePath>& paths, const Point3& query);

} // namespace vi

#endif
