// Where a filter puts a location nobody gave it, written once for every
// filter with a point parameter (and read by ParaView to start the point
// handles on the input): a landmark of the input's field data (a
// one-tuple, three-component array, as vtkVesselPhantomSource writes them),
// or a place on the centerline: along the longest stretch of the longest
// path where no other path branches off.
#ifndef viDefaultLocations_h
#define viDefaultLocations_h

#include "VirtualInterventionFiltersModule.h"

#include "viCenterlineGeometry.h"
#include "viTypes.h"

#include <array>
#include <initializer_list>
#include <optional>
#include <utility>
#include <vector>

class vtkDataObject;

namespace vi
{

// The field array `name` of `data` when it is one finite three-component
// tuple; unset otherwise (no data, no such array, another shape, NaN).
VIRTUALINTERVENTIONFILTERS_EXPORT std::optional<Point3> ReadLandmark(vtkDataObject* data, const char* name);

// The first of `sources` (null entries skipped) that has the landmark.
VIRTUALINTERVENTIONFILTERS_EXPORT std::optional<Point3> FindLandmark(
  std::initializer_list<vtkDataObject*> sources, const char* name);

// An interval of one path's abscissa.
struct PathStretch
{
  std::size_t Path = 0;
  double From = 0.0;
  double To = 0.0;
};

// The abscissas along paths[path] (of two or more points) where it starts
// and ends and where another path parts from it or joins it (where that
// path's points get farther from it than its radius there, or than a
// hundredth of its length where it has no radii), sorted.
VIRTUALINTERVENTIONFILTERS_EXPORT std::vector<double> BranchAbscissas(
  const std::vector<CenterlinePath>& paths, std::size_t path);

// Where `path` parts from `other`: the abscissa along `path` of its first
// point farther from `other` than `clearanceFactor` times other's radius
// there (a hundredth of other's length where it has no radii). Factor 1 is
// where the vessels part; larger factors, where `path` stands clear of the
// other vessel. Unset when no point does.
VIRTUALINTERVENTIONFILTERS_EXPORT std::optional<double> PartingAbscissa(
  const CenterlinePath& path, const CenterlinePath& other, double clearanceFactor);

// The longest stretch of the longest path (by arc length) between its ends
// and the places where other paths part from it (BranchAbscissas). Unset
// without a path of two or more points.
VIRTUALINTERVENTIONFILTERS_EXPORT std::optional<PathStretch> LongestBranchFreeStretch(
  const std::vector<CenterlinePath>& paths);

// The point of a stretch at `fraction` (0..1) of its length, with the
// path's unit tangent there.
struct PathPoint
{
  Point3 Point = Point3::Zero();
  Point3 Tangent = Point3::UnitZ();
};
VIRTUALINTERVENTIONFILTERS_EXPORT PathPoint PointAlongStretch(
  const std::vector<CenterlinePath>& paths, const PathStretch& stretch, double fraction);

// Whether the projections of `a` and `b` onto the paths fall on the
// longest path inside one of its branch-free stretches, with no branch
// between them.
VIRTUALINTERVENTIONFILTERS_EXPORT bool NoBranchBetween(
  const std::vector<CenterlinePath>& paths, const Point3& a, const Point3& b);

// The ends of a tubular device placed without points: the landmarks
// ProximalPoint and DistalPoint of `sources` when there are both and no
// branch leaves between them, else the points at a third and two thirds of
// the longest branch-free stretch. Unset without landmarks or paths.
VIRTUALINTERVENTIONFILTERS_EXPORT std::optional<std::pair<Point3, Point3>> DefaultDeviceEnds(
  std::initializer_list<vtkDataObject*> sources, const std::vector<CenterlinePath>& paths);

// The three points of a bifurcated device placed without points: the
// landmarks ProximalPoint, DistalPoint1 and DistalPoint2 of `sources` when
// there are all three, else on the centerline's widest bifurcation (the
// two paths whose narrower child is widest): six parent radii above where
// the paths part (less where the parent is shorter), and on each child
// where it lies three of the other child's radii from that one. Unset
// without landmarks or two paths that part.
VIRTUALINTERVENTIONFILTERS_EXPORT std::optional<std::array<Point3, 3>> DefaultBifurcationPoints(
  std::initializer_list<vtkDataObject*> sources, const std::vector<CenterlinePath>& paths);

// A place for one cut with its normal: the landmark LesionPoint of
// `sources` (the normal: the centerline's tangent there, or unset without
// paths), else the middle of the longest branch-free stretch.
struct CutPlace
{
  Point3 Origin = Point3::Zero();
  std::optional<Point3> Normal;
};
VIRTUALINTERVENTIONFILTERS_EXPORT std::optional<CutPlace> DefaultCutPlace(
  std::initializer_list<vtkDataObject*> sources, const std::vector<CenterlinePath>& paths);

// Where the path `side` leaves the lumen of `main` (PartingAbscissa with
// factor 1): the abscissa along each, and main's radius there. Unset when
// it never does, or does so at its very start.
struct SideBranchExit
{
  double OnSide = 0.0, OnMain = 0.0;
  double MainRadius = 0.0;
};
VIRTUALINTERVENTIONFILTERS_EXPORT std::optional<SideBranchExit> WhereSideBranchLeaves(
  const CenterlinePath& main, const CenterlinePath& side);

// Where a side-branch stent placed without points may go, best first (the
// filter takes the first that gives a stent): the landmarks ProximalPoint,
// DistalPoint and SideBranchPoint of `sources` alone, when there are all
// three and the side branch leaves the main path between the first two;
// else each side branch narrower than the path it leaves: the main points
// three main radii up and down the main path from where the side branch
// leaves its lumen (less where the next branch is nearer: short of where
// that one leaves by 1.5 radii, or in later placements 1.2 or 0.9), and
// SideBranchPoint where the side branch's axis lies three of its radii
// outside the main vessel's wall; roomier placements first, and the widest
// side branch first among equals, except that a side branch wider than
// 0.85 of the main path's narrower cut (a bifurcation's other child, into
// which a side device rarely fits) comes after the others of its margin.
// Paths that share a trunk propose the same placement; it is listed once.
// Empty without landmarks or such a branch.
VIRTUALINTERVENTIONFILTERS_EXPORT std::vector<std::array<Point3, 3>> DefaultSideBranchPlacements(
  std::initializer_list<vtkDataObject*> sources, const std::vector<CenterlinePath>& paths);

} // namespace vi

#endif
