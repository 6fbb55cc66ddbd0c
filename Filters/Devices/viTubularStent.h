// Case 1 of the paper end to end (section 5.4): split the vessel at two
// points of one centerline path, remove the diseased segment between them,
// morph both remaining sides into circles over a transition, and bridge the
// gap with the device tube along the centerline of the removed segment.
#ifndef viTubularStent_h
#define viTubularStent_h

#include "VirtualInterventionFiltersModule.h"
#include "viBridgeTube.h"
#include "viCenterlineGeometry.h"
#include "viPlaneSplit.h"
#include "viTransitionMorph.h"
#include "viTriangleSurface.h"

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace vi
{

struct TubularStentParameters
{
  Point3 ProximalPoint = Point3::Zero();
  Point3 DistalPoint = Point3::Zero(); // either order: the centerline decides which is upstream
  double StentRadius = 0.0;      // <= 0: each end keeps its contour's radius, linear in between
  // <= 0: at each end one vessel diameter, or where that does not fit
  // before the next opening or branch, the room there less a radius
  double TransitionLength = 0.0;
};

// The post-operative surface in the input's index space (see
// TriangleSurface), with each triangle's InterventionRegion (0 untouched, 1
// transition, 2 device) and what was built, for checks and pictures.
struct TubularStentResult : TriangleSurface
{
  std::string Error;
  std::vector<unsigned char> Region;
  std::vector<Point3> DeviceAxis;  // from the proximal circle's centre to the distal one's
  std::vector<double> DeviceRadii; // per axis point
  std::vector<vtkIdType> DevicePoints; // the tube's own vertices (not the contours')
  std::vector<vtkIdType> ProximalContour, DistalContour; // the circles on the cut planes
  double ProximalRadius = 0.0, DistalRadius = 0.0;
  // Along the centerline, as used (TransitionLength, or its default).
  double ProximalTransitionLength = 0.0, DistalTransitionLength = 0.0;
  // Every vertex each morph moved, its contour included.
  std::vector<vtkIdType> ProximalTransitionPoints, DistalTransitionPoints;
  // Where each transition ends (plane 2): a point on it and its normal,
  // pointing away from the device. Nothing beyond it moved.
  Point3 ProximalEndPoint = Point3::Zero(), ProximalEndNormal = Point3::UnitZ();
  Point3 DistalEndPoint = Point3::Zero(), DistalEndNormal = Point3::UnitZ();
};

// Requires a triangle surface and its centerline paths (inlet to outlets).
VIRTUALINTERVENTIONFILTERS_EXPORT TubularStentResult PlaceTubularStent(const TriangleSurface& surface,
  const std::vector<CenterlinePath>& centerlines, const TubularStentParameters& parameters,
  const ProgressCallback& progress = {});

// The pieces of a device's ends, shared by the tubular stent and the
// bifurcated stent graft (viBifurcatedStentGraft): each end is a cut
// square to the centerline, the part beyond it, and its contour morphed
// into a circle over a transition.

// The triangles of one side of a split, in the split's index space, with
// the input triangle each came from (through `sourceOfInput` when the split
// itself cut a part of an earlier split).
struct SplitSide
{
  std::vector<Triangle> Triangles;
  std::vector<vtkIdType> Source;
};
VIRTUALINTERVENTIONFILTERS_EXPORT SplitSide SideOf(
  const PlaneSplitResult& split, unsigned char side, const std::vector<vtkIdType>& sourceOfInput);

// The split at `at` on `path`, square to it (a device's ends are square to
// its axis, the centerline); `radius` is the vessel's there.
VIRTUALINTERVENTIONFILTERS_EXPORT PlaneSplitParameters SquareCut(
  const std::vector<Point3>& path, const PolylineLocation& at, double radius);

// The contour ordered as the part's triangles run along it: the part uses
// the directed edges loop[k] -> loop[k + 1], as at an opening.
VIRTUALINTERVENTIONFILTERS_EXPORT std::vector<vtkIdType> OrientedLike(
  const std::vector<vtkIdType>& loop, const std::vector<Triangle>& part);

// The mean of a loop's vertices.
VIRTUALINTERVENTIONFILTERS_EXPORT Point3 Centroid(const std::vector<Point3>& points, const std::vector<vtkIdType>& loop);

// The loop's mean distance from its centroid.
VIRTUALINTERVENTIONFILTERS_EXPORT double MeanRadius(const std::vector<Point3>& points, const std::vector<vtkIdType>& loop);

// Edges that occur once among the triangles.
VIRTUALINTERVENTIONFILTERS_EXPORT std::size_t CountBoundaryEdges(const std::vector<Triangle>& triangles);

// Intersecting pairs among the triangles of `surface` that `chosen` picks
// (by index): where a transition folds the wall, or the device cuts
// through a transition.
VIRTUALINTERVENTIONFILTERS_EXPORT vtkIdType CountIntersectionsAmong(
  const TriangleSurface& surface, const std::function<bool(std::size_t)>& chosen);

// An end's transition when TransitionLength is 0: one vessel diameter (twice
// the cut contour's mean radius `radius`), or, where that does not fit in
// the `room` along the centerline between the cut and the next opening or
// branch, the room less a radius to spare (less half the room, where that
// is less than a radius).
VIRTUALINTERVENTIONFILTERS_EXPORT double DefaultTransitionLength(double radius, double room);

// The room for a transition beyond the cut at abscissa `at` of a path whose
// openings and branches lie at `breaks` (BranchAbscissas, sorted): to the
// first break after it (`forward`, downstream) or the last before it.
VIRTUALINTERVENTIONFILTERS_EXPORT double RoomBeyond(const std::vector<double>& breaks, double at, bool forward);

struct DeviceEndParameters
{
  std::vector<Point3> IntoPart; // the centerline from the cut into the part
  double Radius = 0.0;           // <= 0: the contour's
  double TransitionLength = 0.0; // <= 0: DefaultTransitionLength in Room
  double Room = 0.0;
  const std::vector<Point3>* PointsBeforeCut = nullptr; // see TransitionParameters
};

// The part's cut contour made circular and blended into the part
// (MorphTransition), moving `points`.
VIRTUALINTERVENTIONFILTERS_EXPORT TransitionResult MorphDeviceEnd(std::vector<Point3>& points, const SplitSide& part,
  const std::vector<vtkIdType>& contour, const DeviceEndParameters& end);

// The ends of a device with three (the bifurcated stent graft's, the
// side-branch stent's): three cuts square to the centerline, the part
// before the first and those beyond the second and the third kept, what
// lies between them removed, and each kept part's contour morphed into a
// circle.
struct EndCut
{
  const std::vector<Point3>* Path = nullptr; // the centerline path the cut is square to
  PolylineLocation At;
  double VesselRadius = 0.0;  // the centerline's radius there
  const char* Point = "";     // the parameter that placed it, for sentences
  const char* RadiusName = ""; // the parameter that gives the device's radius there
  double DeviceRadius = 0.0;  // <= 0: the contour's
  std::vector<double> Breaks; // the path's BranchAbscissas: the room for the transition
};

struct ThreeWaySplit
{
  std::string Error;
  TriangleSurface Surface; // the points (and their provenance) of all three splits; no triangles
  std::array<SplitSide, 3> Parts; // before the first cut, beyond the second, beyond the third
  std::array<std::vector<vtkIdType>, 3> Contours; // as cut, in the order of the cuts
  std::array<Point3, 3> PlanePoints, PlaneNormals;
};

// The three splits (the first cut keeps its side 0, the others their side
// 1); an error when one fails, or when the removed part has another
// opening than the three cuts (`anotherOpening` is then the sentence).
VIRTUALINTERVENTIONFILTERS_EXPORT ThreeWaySplit SplitThreeWays(const TriangleSurface& surface,
  const std::array<EndCut, 3>& cuts, const std::string& anotherOpening, const ProgressCallback& progress = {});

// Each part's contour made circular and blended into it (MorphDeviceEnd)
// over `transitionLength` (<= 0: the default in the room before the next
// break), moving `points`; `pointsBeforeCut` as DeviceEndParameters. A
// given device radius far from the contour's, or a morph's error, is an
// error that names the cut.
struct ThreeEnds
{
  std::string Error;
  std::array<TransitionResult, 3> Morphs;
};
VIRTUALINTERVENTIONFILTERS_EXPORT ThreeEnds MorphThreeEnds(std::vector<Point3>& points, const ThreeWaySplit& split,
  const std::array<EndCut, 3>& cuts, double transitionLength, const std::vector<Point3>& pointsBeforeCut);

// The paths run from the inlet: a centerline may come outlet first, and
// then its paths share their last points rather than their first.
VIRTUALINTERVENTIONFILTERS_EXPORT std::vector<CenterlinePath> PathsFromInlet(std::vector<CenterlinePath> paths);

// A point projected onto a path, and whether it lies within two vessel
// radii of it (in the vessel that the path runs through).
struct OnPath
{
  PolylineLocation Location;
  double Radius = 0.0;
  bool Near = false;
};
VIRTUALINTERVENTIONFILTERS_EXPORT OnPath ProjectOntoPath(const CenterlinePath& path, const Point3& point);

// The path that holds both points (each within two local radii of it),
// nearest overall; -1 with an error sentence naming the point otherwise.
VIRTUALINTERVENTIONFILTERS_EXPORT int PathThroughBoth(
  const std::vector<CenterlinePath>& paths, const Point3& a, const Point3& b, std::string& error);

// Whether an edge of the closed loop `contour` crosses or touches the
// plane (point, normal) within the reach of `section` (its farthest vertex
// from its centroid) from the section's centroid: two cuts whose sections
// cross leave no tube between them.
VIRTUALINTERVENTIONFILTERS_EXPORT bool ContourCrossesSection(const std::vector<Point3>& points,
  const std::vector<vtkIdType>& contour, const std::vector<vtkIdType>& section, const Point3& point,
  const Point3& normal);

// Appends a part's triangles to `surface` with their sources, each in the
// Transition region where one of its vertices `moved`, Untouched elsewhere.
VIRTUALINTERVENTIONFILTERS_EXPORT void AppendPart(TriangleSurface& surface, std::vector<unsigned char>& region,
  const SplitSide& part, const std::vector<char>& moved);

// The device tube between two morphed ends (their contours oriented like
// their parts) along `path`, the centerline between where it meets the
// two circles' centres.
VIRTUALINTERVENTIONFILTERS_EXPORT BridgeParameters BridgeBetweenEnds(const std::vector<Point3>& path,
  const std::vector<vtkIdType>& first, const TransitionResult& firstEnd, const std::vector<vtkIdType>& second,
  const TransitionResult& secondEnd);

} // namespace vi

#endif
