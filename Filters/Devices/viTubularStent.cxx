#include "viTubularStent.h"

#include "viBridgeTube.h"
#include "viConventions.h"
#include "viDefaultLocations.h"
#include "viMeshIntegrity.h"
#include "viPlaneSplit.h"
#include "viTransitionMorph.h"

#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace vi
{
namespace
{

const char* const SegmentWithAnotherOpening =
  "The segment between ProximalPoint and DistalPoint has another opening (a side branch, or an end of the vessel); a "
  "tubular stent would close it: move the points closer together, onto one stretch between branches, or use a "
  "side-branch stent.";

TubularStentResult Failure(const std::string& error)
{
  TubularStentResult result;
  result.Error = error;
  return result;
}

// How far the contour's vertices are from the circle of their mean radius
// about their centroid, at most: what making it round moves them.
double OutOfRound(const std::vector<Point3>& points, const std::vector<vtkIdType>& loop)
{
  const Point3 center = Centroid(points, loop);
  const double radius = MeanRadius(points, loop);
  double departure = 0.0;
  for (vtkIdType v : loop)
  {
    departure = std::max(departure, std::abs((points[v] - center).norm() - radius));
  }
  return departure;
}

// One side of the stent, for the sentence that says why its transition
// folds.
struct SideMeasures
{
  const char* Side;  // "upstream"
  const char* Point; // "ProximalPoint"
  double ContourRadius = 0.0;
  double OutOfRound = 0.0;
  double Bend = 0.0; // radians the centerline turns over the transition
  // The room to the next opening or branch when it shortened the default
  // transition, else 0.
  double RoomWhenShortened = 0.0;
};

// Why the transition of `side` folds the wall, in one sentence: the room
// that shortened its default length, else the largest of what the blend
// has to do over its length: change the radius, make the contour round,
// or turn the wall with a bend of the centerline (by about its radius
// times the sine of the turn).
std::string FoldSentence(const SideMeasures& side, const TransitionResult& morphed)
{
  std::ostringstream message;
  message << "The transition " << side.Side << " of the stent folds the wall onto itself (";
  const double resize = std::abs(side.ContourRadius - morphed.Radius);
  const double turn = side.ContourRadius * std::sin(std::min(side.Bend, 0.5 * Pi));
  if (side.RoomWhenShortened > 0.0)
  {
    message << "an opening or branch " << side.RoomWhenShortened << " along the centerline from the cut leaves it "
            << morphed.TransitionLength << " instead of the vessel's diameter " << 2.0 * side.ContourRadius << "); move "
            << side.Point << " farther from that opening or branch.";
  }
  else if (resize >= side.OutOfRound && resize >= turn)
  {
    message << "the vessel's radius " << side.ContourRadius << " at the cut blended into the device's "
            << morphed.Radius << " over " << morphed.TransitionLength << "); lengthen TransitionLength, or move "
            << side.Point << " to where the vessel's radius is nearer the device's.";
  }
  else if (side.OutOfRound >= turn)
  {
    message << "the cut's contour, up to " << side.OutOfRound << " out of round at radius " << side.ContourRadius
            << ", made circular over " << morphed.TransitionLength << "); lengthen TransitionLength, or move "
            << side.Point << " to where the vessel is rounder.";
  }
  else
  {
    message << "the centerline turns by " << side.Bend * 180.0 / Pi << " degrees over its "
            << morphed.TransitionLength << " at the vessel's radius " << side.ContourRadius << "); move "
            << side.Point << " onto a straighter stretch of the vessel.";
  }
  return message.str();
}

// The angle between the centerline's tangents at two abscissas.
double TurnBetween(const std::vector<Point3>& points, const std::vector<double>& arc, double from, double to)
{
  const Point3 a = TangentAt(points, LocateAbscissa(points, arc, from));
  const Point3 b = TangentAt(points, LocateAbscissa(points, arc, to));
  return std::acos(std::clamp(a.dot(b), -1.0, 1.0));
}

} // namespace

int PathThroughBoth(const std::vector<CenterlinePath>& paths, const Point3& a, const Point3& b, std::string& error)
{
  int best = -1;
  double bestDistance = 1e300;
  bool aNear = false, bNear = false;
  for (std::size_t p = 0; p < paths.size(); ++p)
  {
    if (paths[p].Points.size() < 2)
    {
      continue;
    }
    const PolylineLocation la = ClosestPointOnPolyline(paths[p].Points, a);
    const PolylineLocation lb = ClosestPointOnPolyline(paths[p].Points, b);
    const bool nearA = la.Distance <= 2.0 * InterpolateAt(paths[p].Radii, la);
    const bool nearB = lb.Distance <= 2.0 * InterpolateAt(paths[p].Radii, lb);
    aNear = aNear || nearA;
    bNear = bNear || nearB;
    if (nearA && nearB && la.Distance + lb.Distance < bestDistance)
    {
      bestDistance = la.Distance + lb.Distance;
      best = static_cast<int>(p);
    }
  }
  if (best < 0)
  {
    if (!aNear || !bNear)
    {
      error = std::string(!aNear ? "ProximalPoint" : "DistalPoint") +
        " is more than two vessel radii from every centerline path; place it in the vessel to be stented.";
    }
    else
    {
      error = "ProximalPoint and DistalPoint lie on different vessel paths (no path from the inlet to an outlet "
              "passes both); place both on one vessel.";
    }
  }
  return best;
}

// Whether an edge of the closed loop `contour` crosses or touches the
// plane (point, normal) within the reach of `section` (its farthest vertex
// from its centroid) from the section's centroid.
bool ContourCrossesSection(const std::vector<Point3>& points, const std::vector<vtkIdType>& contour,
  const std::vector<vtkIdType>& section, const Point3& point, const Point3& normal)
{
  const Point3 center = Centroid(points, section);
  double reach = 0.0;
  for (vtkIdType v : section)
  {
    reach = std::max(reach, (points[v] - center).norm());
  }
  for (std::size_t k = 0; k < contour.size(); ++k)
  {
    const Point3 &a = points[contour[k]], &b = points[contour[(k + 1) % contour.size()]];
    const double ha = normal.dot(a - point), hb = normal.dot(b - point);
    if ((ha > 0.0 && hb > 0.0) || (ha < 0.0 && hb < 0.0))
    {
      continue;
    }
    const Point3 crossing = ha == hb ? a : Point3(a + (ha / (ha - hb)) * (b - a));
    if ((crossing - center).norm() <= reach)
    {
      return true;
    }
  }
  return false;
}

SplitSide SideOf(const PlaneSplitResult& split, unsigned char side, const std::vector<vtkIdType>& sourceOfInput)
{
  SplitSide part;
  for (std::size_t t = 0; t < split.Triangles.size(); ++t)
  {
    if (split.Side[t] == side)
    {
      part.Triangles.push_back(split.Triangles[t]);
      part.Source.push_back(sourceOfInput.empty() ? split.SourceTriangle[t] : sourceOfInput[split.SourceTriangle[t]]);
    }
  }
  return part;
}

std::vector<vtkIdType> OrientedLike(const std::vector<vtkIdType>& loop, const std::vector<Triangle>& part)
{
  const vtkIdType a = loop[0], b = loop[1];
  for (const Triangle& tri : part)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (tri[k] == b && tri[(k + 1) % 3] == a)
      {
        return std::vector<vtkIdType>(loop.rbegin(), loop.rend());
      }
      if (tri[k] == a && tri[(k + 1) % 3] == b)
      {
        return loop;
      }
    }
  }
  return loop;
}

Point3 Centroid(const std::vector<Point3>& points, const std::vector<vtkIdType>& loop)
{
  Point3 center = Point3::Zero();
  for (vtkIdType v : loop)
  {
    center += points[v];
  }
  return center / static_cast<double>(loop.size());
}

double MeanRadius(const std::vector<Point3>& points, const std::vector<vtkIdType>& loop)
{
  const Point3 center = Centroid(points, loop);
  double radius = 0.0;
  for (vtkIdType v : loop)
  {
    radius += (points[v] - center).norm();
  }
  return radius / static_cast<double>(loop.size());
}

std::size_t CountBoundaryEdges(const std::vector<Triangle>& triangles)
{
  // Each edge listed under its lower vertex, in one bucket per vertex: the
  // buckets hold a vertex's valence or so, and sorting them is a third of
  // the time of sorting all edges at once (a 200k-triangle vessel).
  vtkIdType top = -1;
  for (const Triangle& tri : triangles)
  {
    top = std::max({ top, tri[0], tri[1], tri[2] });
  }
  std::vector<std::size_t> first(static_cast<std::size_t>(top + 2), 0);
  for (const Triangle& tri : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++first[static_cast<std::size_t>(std::min(tri[k], tri[(k + 1) % 3])) + 1];
    }
  }
  for (std::size_t v = 1; v < first.size(); ++v)
  {
    first[v] += first[v - 1];
  }
  std::vector<vtkIdType> higher(first.back());
  std::vector<std::size_t> next(first.begin(), first.end() - 1);
  for (const Triangle& tri : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = tri[k], b = tri[(k + 1) % 3];
      higher[next[static_cast<std::size_t>(std::min(a, b))]++] = std::max(a, b);
    }
  }
  std::size_t boundary = 0;
  for (std::size_t v = 0; v + 1 < first.size(); ++v)
  {
    const auto begin = higher.begin() + static_cast<std::ptrdiff_t>(first[v]);
    const auto end = higher.begin() + static_cast<std::ptrdiff_t>(first[v + 1]);
    std::sort(begin, end);
    for (auto k = begin; k != end;)
    {
      const auto same = std::find_if(k, end, [k](vtkIdType w) { return w != *k; });
      boundary += same - k == 1;
      k = same;
    }
  }
  return boundary;
}

vtkIdType CountIntersectionsAmong(const TriangleSurface& surface, const std::function<bool(std::size_t)>& chosen)
{
  TriangleSurface subset;
  std::vector<vtkIdType> local(surface.Points.size(), -1);
  for (std::size_t t = 0; t < surface.Triangles.size(); ++t)
  {
    const Triangle& tri = surface.Triangles[t];
    if (!chosen(t))
    {
      continue;
    }
    Triangle ids;
    for (int k = 0; k < 3; ++k)
    {
      if (local[tri[k]] < 0)
      {
        local[tri[k]] = static_cast<vtkIdType>(subset.Points.size());
        subset.Points.push_back(surface.Points[tri[k]]);
      }
      ids[k] = local[tri[k]];
    }
    subset.Triangles.push_back(ids);
  }
  return CountSelfIntersections(subset);
}

double RoomBeyond(const std::vector<double>& breaks, double at, bool forward)
{
  if (forward)
  {
    const auto next = std::upper_bound(breaks.begin(), breaks.end(), at);
    return next == breaks.end() ? 0.0 : *next - at;
  }
  const auto next = std::lower_bound(breaks.begin(), breaks.end(), at);
  return next == breaks.begin() ? 0.0 : at - *(next - 1);
}

// The second plane of a transition tilts to the least section area, by up
// to 20 degrees, and must cross the vessel as one loop: right at an opening
// or branch it does not; hence the radius to spare.
double DefaultTransitionLength(double radius, double room)
{
  return std::min(2.0 * radius, room - std::min(radius, 0.5 * room));
}

PlaneSplitParameters SquareCut(const std::vector<Point3>& path, const PolylineLocation& at, double radius)
{
  PlaneSplitParameters cut;
  cut.Origin = at.Point;
  cut.Normal = TangentAt(path, at);
  cut.RadiusHint = radius;
  // A device's ends are square to its axis, and its axis is the
  // centerline: the cuts are square to the centerline. (The least-area
  // plane leans into a narrowing, and the tube would have to bend to meet
  // a leaning cut square.)
  cut.OptimizeNormal = false;
  return cut;
}

TransitionResult MorphDeviceEnd(std::vector<Point3>& points, const SplitSide& part, const std::vector<vtkIdType>& contour,
  const DeviceEndParameters& end)
{
  TransitionParameters morph;
  morph.Radius = end.Radius;
  morph.Contour = contour;
  morph.Centerline = end.IntoPart;
  morph.TransitionLength = end.TransitionLength > 0.0 ? end.TransitionLength
                                                      : DefaultTransitionLength(MeanRadius(points, contour), end.Room);
  morph.PointsBeforeCut = end.PointsBeforeCut;
  return MorphTransition(points, part.Triangles, morph);
}

std::vector<CenterlinePath> PathsFromInlet(std::vector<CenterlinePath> paths)
{
  if (paths.size() >= 2 && paths[0].Points.size() >= 2 && paths[1].Points.size() >= 2 &&
    (paths[0].Points.front() - paths[1].Points.front()).norm() >
      (paths[0].Points.back() - paths[1].Points.back()).norm())
  {
    for (CenterlinePath& path : paths)
    {
      std::reverse(path.Points.begin(), path.Points.end());
      std::reverse(path.Radii.begin(), path.Radii.end());
    }
  }
  return paths;
}

OnPath ProjectOntoPath(const CenterlinePath& path, const Point3& point)
{
  OnPath on;
  on.Location = ClosestPointOnPolyline(path.Points, point);
  on.Radius = InterpolateAt(path.Radii, on.Location);
  on.Near = on.Location.Distance <= 2.0 * on.Radius;
  return on;
}

void AppendPart(TriangleSurface& surface, std::vector<unsigned char>& region, const SplitSide& part,
  const std::vector<char>& moved)
{
  for (std::size_t t = 0; t < part.Triangles.size(); ++t)
  {
    const Triangle& tri = part.Triangles[t];
    surface.Triangles.push_back(tri);
    surface.SourceTriangle.push_back(part.Source[t]);
    surface.CellDataFrom.push_back(part.Source[t]);
    region.push_back(moved[tri[0]] || moved[tri[1]] || moved[tri[2]] ? RegionValue(Region::Transition)
                                                                     : RegionValue(Region::Untouched));
  }
}

BridgeParameters BridgeBetweenEnds(const std::vector<Point3>& path, const std::vector<vtkIdType>& first,
  const TransitionResult& firstEnd, const std::vector<vtkIdType>& second, const TransitionResult& secondEnd)
{
  BridgeParameters bridge;
  bridge.First = first;
  bridge.Second = second;
  const double axisStart = ClosestPointOnPolyline(path, firstEnd.FirstCenter).Abscissa;
  const double axisEnd = ClosestPointOnPolyline(path, secondEnd.FirstCenter).Abscissa;
  bridge.Axis = PathBetween(path, axisStart, axisEnd);
  bridge.FirstRadius = firstEnd.Radius;
  bridge.SecondRadius = secondEnd.Radius;
  bridge.FirstCenter = firstEnd.FirstCenter;
  bridge.FirstNormal = firstEnd.FirstNormal;
  bridge.SecondCenter = secondEnd.FirstCenter;
  bridge.SecondNormal = secondEnd.FirstNormal;
  return bridge;
}

ThreeWaySplit SplitThreeWays(const TriangleSurface& surface, const std::array<EndCut, 3>& cuts,
  const std::string& anotherOpening, const ProgressCallback& progress)
{
  ThreeWaySplit result;
  std::array<PlaneSplitResult, 3> splits;
  const TriangleSurface* current = &surface;
  TriangleSurface rest;
  std::vector<vtkIdType> restSource; // empty: the input's own triangles
  for (int c = 0; c < 3; ++c)
  {
    splits[c] = SplitByPlane(*current, SquareCut(*cuts[c].Path, cuts[c].At, cuts[c].VesselRadius));
    if (!splits[c].Error.empty())
    {
      result.Error = std::string("At ") + cuts[c].Point + ": " + splits[c].Error;
      return result;
    }
    const unsigned char kept = c == 0 ? 0 : 1;
    result.Parts[c] = SideOf(splits[c], kept, restSource);
    const SplitSide remaining = SideOf(splits[c], 1 - kept, restSource);
    rest.Points = splits[c].Points;
    rest.Triangles = remaining.Triangles;
    restSource = remaining.Source;
    current = &rest;
    result.Contours[c] = splits[c].Contour;
    result.PlanePoints[c] = splits[c].PlanePoint;
    result.PlaneNormals[c] = splits[c].Normal;
    ReportProgress(progress, (c + 1) / 3.0);
  }
  // The removed part touches none of the surface's openings: its only
  // boundary is the three cuts.
  if (rest.Triangles.empty() ||
    CountBoundaryEdges(rest.Triangles) != splits[0].Contour.size() + splits[1].Contour.size() + splits[2].Contour.size())
  {
    result.Error = anotherOpening;
    return result;
  }
  result.Surface.Points = splits[2].Points;
  for (const PlaneSplitResult& split : splits)
  {
    result.Surface.Inserted.insert(result.Surface.Inserted.end(), split.Inserted.begin(), split.Inserted.end());
  }
  return result;
}

ThreeEnds MorphThreeEnds(std::vector<Point3>& points, const ThreeWaySplit& split, const std::array<EndCut, 3>& cuts,
  double transitionLength, const std::vector<Point3>& pointsBeforeCut)
{
  ThreeEnds result;
  for (int c = 0; c < 3; ++c)
  {
    const double contourRadius = MeanRadius(points, split.Contours[c]);
    const double given = cuts[c].DeviceRadius;
    if (given > 0.0 && (given > 2.5 * contourRadius || given < 0.25 * contourRadius))
    {
      std::ostringstream message;
      message << cuts[c].RadiusName << " " << given << " is far from the vessel's radius " << contourRadius
              << " at " << cuts[c].Point << "; give a radius near it, or 0 to keep it.";
      result.Error = message.str();
      return result;
    }
  }
  for (int c = 0; c < 3; ++c)
  {
    // Into each part, away from the gap: upstream of the first cut,
    // downstream of the others.
    const bool forward = c > 0;
    DeviceEndParameters end;
    end.IntoPart = PathFrom(*cuts[c].Path, cuts[c].At.Abscissa, forward);
    end.Room = RoomBeyond(cuts[c].Breaks, cuts[c].At.Abscissa, forward);
    end.Radius = cuts[c].DeviceRadius;
    end.TransitionLength = transitionLength;
    end.PointsBeforeCut = &pointsBeforeCut;
    result.Morphs[c] = MorphDeviceEnd(points, split.Parts[c], split.Contours[c], end);
    if (!result.Morphs[c].Error.empty())
    {
      result.Error = std::string("At ") + cuts[c].Point + ": " + result.Morphs[c].Error;
      return result;
    }
  }
  return result;
}

TubularStentResult PlaceTubularStent(
  const TriangleSurface& surface, const std::vector<CenterlinePath>& centerlines, const TubularStentParameters& parameters,
  const ProgressCallback& progressReport)
{
  auto progress = [&](double value) { ReportProgress(progressReport, value); };
  if (!parameters.ProximalPoint.allFinite() || !parameters.DistalPoint.allFinite() ||
    !std::isfinite(parameters.StentRadius) || !std::isfinite(parameters.TransitionLength))
  {
    return Failure("ProximalPoint, DistalPoint, StentRadius and TransitionLength must be finite.");
  }
  std::string error;
  const int pathIndex = PathThroughBoth(centerlines, parameters.ProximalPoint, parameters.DistalPoint, error);
  if (pathIndex < 0)
  {
    return Failure(error);
  }
  const CenterlinePath& path = centerlines[pathIndex];
  const std::vector<double> arc = ArcLengths(path.Points);
  PolylineLocation proximal = ClosestPointOnPolyline(path.Points, parameters.ProximalPoint);
  PolylineLocation distal = ClosestPointOnPolyline(path.Points, parameters.DistalPoint);
  if (proximal.Abscissa > distal.Abscissa)
  {
    std::swap(proximal, distal); // the centerline's direction decides which end is upstream
  }
  const double radiusAtProximal = InterpolateAt(path.Radii, proximal);
  const double radiusAtDistal = InterpolateAt(path.Radii, distal);
  if (distal.Abscissa - proximal.Abscissa < radiusAtProximal + radiusAtDistal)
  {
    std::ostringstream message;
    message << "ProximalPoint and DistalPoint are only " << distal.Abscissa - proximal.Abscissa
            << " apart along the centerline; their cuts and transitions would overlap: move them apart to at least "
            << radiusAtProximal + radiusAtDistal << ".";
    return Failure(message.str());
  }

  // A side branch that leaves between the points: seen on the centerline
  // too, for a capped one, whose cap leaves no boundary in the segment.
  const std::vector<double> breaks = BranchAbscissas(centerlines, static_cast<std::size_t>(pathIndex));
  // (They begin with 0 and end with the path's length.)
  const auto pastProximal = std::upper_bound(breaks.begin(), breaks.end(), proximal.Abscissa);
  const auto atDistal = std::lower_bound(breaks.begin(), breaks.end(), distal.Abscissa);
  if (atDistal > pastProximal)
  {
    return Failure(SegmentWithAnotherOpening);
  }
  const double roomUpstream = RoomBeyond(breaks, proximal.Abscissa, false);
  const double roomDownstream = RoomBeyond(breaks, distal.Abscissa, true);

  // Two cuts: upstream part | diseased segment | downstream part.
  PlaneSplitParameters cut = SquareCut(path.Points, proximal, radiusAtProximal);
  const PlaneSplitResult first = SplitByPlane(surface, cut);
  if (!first.Error.empty())
  {
    return Failure("At ProximalPoint: " + first.Error);
  }
  progress(0.2);
  const SplitSide upstream = SideOf(first, 0, {});
  const SplitSide restSide = SideOf(first, 1, {});
  TriangleSurface rest;
  rest.Points = first.Points;
  rest.Triangles = restSide.Triangles;
  cut = SquareCut(path.Points, distal, radiusAtDistal);
  const PlaneSplitResult second = SplitByPlane(rest, cut);
  if (!second.Error.empty())
  {
    return Failure("At DistalPoint: " + second.Error);
  }
  progress(0.4);
  const SplitSide diseased = SideOf(second, 0, restSide.Source);
  const SplitSide downstream = SideOf(second, 1, restSide.Source);
  if (CountBoundaryEdges(diseased.Triangles) != first.Contour.size() + second.Contour.size())
  {
    return Failure(SegmentWithAnotherOpening);
  }
  // The removed segment is a tube when neither cut's section crosses the
  // other's: no edge of one contour passes through the other's plane within
  // that contour's reach. (Beyond it the planes may well cross, as two cuts
  // square to an arch do; the transitions and the device are checked for
  // intersections below.)
  if (ContourCrossesSection(second.Points, second.Contour, first.Contour, first.PlanePoint, first.Normal) ||
    ContourCrossesSection(second.Points, first.Contour, second.Contour, second.PlanePoint, second.Normal))
  {
    return Failure("The cuts at ProximalPoint and DistalPoint cross each other; move the points further apart.");
  }

  TubularStentResult result;
  static_cast<TriangleSurface&>(result).Points = second.Points;
  result.Inserted = first.Inserted;
  result.Inserted.insert(result.Inserted.end(), second.Inserted.begin(), second.Inserted.end());
  std::vector<Point3>& points = result.Points;

  const double proximalContourRadius = MeanRadius(points, first.Contour);
  const double distalContourRadius = MeanRadius(points, second.Contour);
  const double proximalOutOfRound = OutOfRound(points, first.Contour);
  const double distalOutOfRound = OutOfRound(points, second.Contour);
  if (parameters.StentRadius > 0.0 &&
    (parameters.StentRadius > 2.5 * std::max(proximalContourRadius, distalContourRadius) ||
      parameters.StentRadius < 0.25 * std::min(proximalContourRadius, distalContourRadius)))
  {
    std::ostringstream message;
    message << "StentRadius " << parameters.StentRadius << " is far from the vessel's radii at the cuts ("
            << proximalContourRadius << " and " << distalContourRadius
            << "); the device would leave the lumen's neighbourhood: give a radius near theirs, or 0 to keep them.";
    return Failure(message.str());
  }

  // Morph both sides, each into its own part, away from the gap.
  DeviceEndParameters end;
  end.Radius = parameters.StentRadius;
  end.TransitionLength = parameters.TransitionLength;
  end.PointsBeforeCut = &surface.Points;
  end.IntoPart = PathFrom(path.Points, proximal.Abscissa, false);
  end.Room = roomUpstream;
  const TransitionResult upstreamMorph = MorphDeviceEnd(points, upstream, first.Contour, end);
  if (!upstreamMorph.Error.empty())
  {
    return Failure("Upstream of the stent: " + upstreamMorph.Error);
  }
  end.IntoPart = PathFrom(path.Points, distal.Abscissa, true);
  end.Room = roomDownstream;
  const TransitionResult downstreamMorph = MorphDeviceEnd(points, downstream, second.Contour, end);
  if (!downstreamMorph.Error.empty())
  {
    return Failure("Downstream of the stent: " + downstreamMorph.Error);
  }
  progress(0.6);

  // The device along the centerline of the removed segment.
  const BridgeParameters bridge = BridgeBetweenEnds(path.Points, OrientedLike(first.Contour, upstream.Triangles),
    upstreamMorph, OrientedLike(second.Contour, downstream.Triangles), downstreamMorph);
  const BridgeResult tube = BuildBridgeTube(result, bridge);
  if (!tube.Error.empty())
  {
    return Failure(tube.Error);
  }
  progress(0.8);

  // One surface: both parts, then the tube.
  std::vector<char> moved(points.size(), 0);
  for (const TransitionResult* side : { &upstreamMorph, &downstreamMorph })
  {
    for (vtkIdType v : side->Moved)
    {
      moved[v] = 1;
    }
  }
  result.ProximalTransitionPoints = upstreamMorph.Moved;
  result.DistalTransitionPoints = downstreamMorph.Moved;
  AppendPart(result, result.Region, upstream, moved);
  AppendPart(result, result.Region, downstream, moved);
  // A tube triangle takes the cell data of a wall triangle at the upstream
  // cut: the first of the upstream transition's (which addPart put first).
  const auto upstreamEnd = result.Region.begin() + static_cast<std::ptrdiff_t>(upstream.Triangles.size());
  const auto atCut = std::find(result.Region.begin(), upstreamEnd, 1);
  const vtkIdType wallAtCut = atCut != upstreamEnd ? result.SourceTriangle[atCut - result.Region.begin()]
                                                   : (upstream.Source.empty() ? -1 : upstream.Source[0]);
  for (const Triangle& tri : tube.Triangles)
  {
    result.Triangles.push_back(tri);
    result.SourceTriangle.push_back(-1);
    result.CellDataFrom.push_back(wallAtCut);
    result.Region.push_back(RegionValue(Region::Device));
  }
  const std::size_t upstreamCount = upstream.Triangles.size(), partCount = upstreamCount + downstream.Triangles.size();
  const unsigned char transition = RegionValue(Region::Transition);
  auto roomWhenShortened = [&](double radius, double room) {
    return parameters.TransitionLength > 0.0 || DefaultTransitionLength(radius, room) >= 2.0 * radius ? 0.0 : room;
  };
  // Everything the edit made in one pass; only when that meets itself,
  // each transition on its own, to say where.
  if (CountIntersectionsAmong(result, [&](std::size_t t) { return result.Region[t] != RegionValue(Region::Untouched); }) > 0)
  {
    if (CountIntersectionsAmong(result, [&](std::size_t t) { return t < upstreamCount && result.Region[t] == transition; }) > 0)
    {
      const SideMeasures side{ "upstream", "ProximalPoint", proximalContourRadius, proximalOutOfRound,
        TurnBetween(path.Points, arc, proximal.Abscissa - upstreamMorph.TransitionLength, proximal.Abscissa),
        roomWhenShortened(proximalContourRadius, roomUpstream) };
      return Failure(FoldSentence(side, upstreamMorph));
    }
    if (CountIntersectionsAmong(result, [&](std::size_t t) {
          return t >= upstreamCount && t < partCount && result.Region[t] == transition;
        }) > 0)
    {
      const SideMeasures side{ "downstream", "DistalPoint", distalContourRadius, distalOutOfRound,
        TurnBetween(path.Points, arc, distal.Abscissa, distal.Abscissa + downstreamMorph.TransitionLength),
        roomWhenShortened(distalContourRadius, roomDownstream) };
      return Failure(FoldSentence(side, downstreamMorph));
    }
    return Failure("The device cuts through a transition (the vessel bends or narrows too sharply between the "
                   "points for a straight-ended tube); move ProximalPoint and DistalPoint further apart, or onto a "
                   "straighter stretch of the vessel.");
  }
  result.DeviceAxis = tube.Axis;
  result.DeviceRadii = tube.Radii;
  result.DevicePoints = tube.NewPoints;
  result.ProximalContour = bridge.First;
  result.DistalContour = bridge.Second;
  result.ProximalEndPoint = upstreamMorph.SecondPoint;
  result.ProximalEndNormal = upstreamMorph.SecondNormal;
  result.DistalEndPoint = downstreamMorph.SecondPoint;
  result.DistalEndNormal = downstreamMorph.SecondNormal;
  result.ProximalRadius = upstreamMorph.Radius;
  result.DistalRadius = downstreamMorph.Radius;
  result.ProximalTransitionLength = upstreamMorph.TransitionLength;
  result.DistalTransitionLength = downstreamMorph.TransitionLength;
  progress(1.0);
  return result;
}

} // namespace vi
