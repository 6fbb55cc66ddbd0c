#include "viBypassGraft.h"

#include "viBridgeTube.h"
#include "viConventions.h"
#include "viTubularStent.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

namespace vi
{
namespace
{

BypassGraftResult Failure(const std::string& error)
{
  BypassGraftResult result;
  result.Error = error;
  return result;
}

// The vessel as its centerline sees it: how far a point is inside the
// lumen (positive inside, in the vessel's radii there).
struct VesselProbe
{
  const std::vector<CenterlinePath>* Paths = nullptr;
  // The distance from the nearest axis, less the vessel's radius there.
  double OutsideBy(const Point3& p, double* radius = nullptr) const
  {
    const CenterlineLocation at = ProjectOntoCenterlines(*Paths, p);
    const double r = InterpolateAt((*Paths)[at.Path].Radii, at.Location);
    if (radius)
    {
      *radius = r;
    }
    return at.Location.Distance - r;
  }
};

// An anastomosis placed from a point on or in the vessel: the wall point
// beside it on the vessel's circle, the wall's outward normal there, and
// the direction in which a graft heading towards `other` leaves the wall
// at `angle` to the axis.
std::optional<WallEnd> AnastomosisAt(const std::vector<CenterlinePath>& paths, const Point3& point, const Point3& other,
  const Point3& preferredOutward, double angle)
{
  const CenterlineLocation at = ProjectOntoCenterlines(paths, point);
  const CenterlinePath& path = paths[at.Path];
  const double radius = InterpolateAt(path.Radii, at.Location);
  if (!(at.Location.Distance <= 2.0 * radius))
  {
    return std::nullopt;
  }
  const Point3 tangent = TangentAt(path.Points, at.Location);
  Point3 outward = point - at.Location.Point;
  outward -= tangent * tangent.dot(outward);
  if (outward.norm() < 0.1 * radius)
  {
    // A point on the axis says nothing of the side: the graft bows to the
    // side the caller prefers.
    outward = preferredOutward - tangent * tangent.dot(preferredOutward);
  }
  if (!(outward.norm() > 0.0))
  {
    outward = tangent.unitOrthogonal();
  }
  outward.normalize();
  const double towards = (other - point).dot(tangent) >= 0.0 ? 1.0 : -1.0;
  WallEnd end;
  end.VesselRadius = radius;
  end.Outward = outward;
  end.Wall = at.Location.Point + radius * outward;
  end.Leaving = (std::cos(angle) * towards * tangent + std::sin(angle) * outward).normalized();
  return end;
}

// Points from a to b, about `step` apart, b included, a not.
void AppendStraight(std::vector<Point3>& points, const Point3& a, const Point3& b, double step)
{
  const int count = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
  for (int k = 1; k <= count; ++k)
  {
    points.push_back(a + (static_cast<double>(k) / count) * (b - a));
  }
}

// Whether the polyline comes within `clearance` of itself between points
// more than `apart` apart along it.
bool ApproachesItself(const std::vector<Point3>& path, double clearance, double apart)
{
  const std::vector<double> arc = ArcLengths(path);
  for (std::size_t i = 0; i < path.size(); ++i)
  {
    for (std::size_t j = i + 1; j < path.size(); ++j)
    {
      if (arc[j] - arc[i] > apart && (path[i] - path[j]).norm() < clearance)
      {
        return true;
      }
    }
  }
  return false;
}

} // namespace

std::vector<Point3> BypassPath(const WallEnd& proximal, const WallEnd& distal, double bow, std::size_t samples)
{
  // A cubic Bezier curve: each arm leaves its wall point along its leaving
  // direction, and both are lifted away from the vessel by the bow.
  const Point3 lift = (proximal.Outward + distal.Outward).normalized();
  const Point3 b0 = proximal.Wall;
  const Point3 b1 = proximal.Wall + bow * proximal.Leaving + bow * lift;
  const Point3 b2 = distal.Wall + bow * distal.Leaving + bow * lift;
  const Point3 b3 = distal.Wall;
  std::vector<Point3> path;
  for (std::size_t k = 0; k <= samples; ++k)
  {
    const double t = static_cast<double>(k) / static_cast<double>(samples);
    const double u = 1.0 - t;
    path.push_back(u * u * u * b0 + 3.0 * u * u * t * b1 + 3.0 * u * t * t * b2 + t * t * t * b3);
  }
  return path;
}

BypassGraftResult PlaceBypassGraft(const TriangleSurface& surface, const std::vector<CenterlinePath>& centerlines,
  const BypassGraftParameters& parameters, const ProgressCallback& progressReport)
{
  auto progress = [&](double value) { ReportProgress(progressReport, value); };
  bool finite = parameters.ProximalPoint.allFinite() && parameters.DistalPoint.allFinite() &&
    std::isfinite(parameters.GraftRadius) && std::isfinite(parameters.Bow) &&
    std::isfinite(parameters.ImmersionDepth) && std::isfinite(parameters.AnastomosisAngle);
  for (const Point3& p : parameters.Path)
  {
    finite = finite && p.allFinite();
  }
  if (!finite)
  {
    return Failure("ProximalPoint, DistalPoint, the path, GraftRadius, Bow, ImmersionDepth and AnastomosisAngle must "
                   "be finite.");
  }
  if (!(parameters.AnastomosisAngle >= 10.0 && parameters.AnastomosisAngle <= 90.0))
  {
    return Failure("AnastomosisAngle must lie between 10 and 90 degrees; set it inside that range (45 is usual).");
  }
  const VesselProbe vessel{ &centerlines };
  const double angle = parameters.AnastomosisAngle * Pi / 180.0;
  const bool pathGiven = parameters.Path.size() >= 2;
  const Point3 from = pathGiven ? parameters.Path.front() : parameters.ProximalPoint;
  const Point3 to = pathGiven ? parameters.Path.back() : parameters.DistalPoint;
  // Without a path the graft bows to the side of the vessel the points lie
  // on (their mean offset from the axis).
  const CenterlineLocation fromAxis = ProjectOntoCenterlines(centerlines, from);
  Point3 side = (from - fromAxis.Location.Point) + (to - ProjectOntoCenterlines(centerlines, to).Location.Point);
  if (side.norm() < 0.1 * InterpolateAt(centerlines[fromAxis.Path].Radii, fromAxis.Location))
  {
    // Both on the axis: out of the plane in which the vessel bends between
    // them (where its side branches mostly leave).
    side = (to - from).cross(TangentAt(centerlines[fromAxis.Path].Points, fromAxis.Location));
  }
  const std::optional<WallEnd> proximalEnd = AnastomosisAt(centerlines, from, to, side, angle);
  const std::optional<WallEnd> distalEnd = AnastomosisAt(centerlines, to, from, side, angle);
  if (!proximalEnd || !distalEnd)
  {
    return Failure(std::string(!proximalEnd ? (pathGiven ? "The path's first point" : "ProximalPoint")
                                            : (pathGiven ? "The path's last point" : "DistalPoint")) +
      " is more than two vessel radii from the vessel's wall; place it on the vessel where the graft is to join.");
  }
  WallEnd ends[2] = { *proximalEnd, *distalEnd };
  const double graftRadius = parameters.GraftRadius > 0.0
    ? parameters.GraftRadius
    : std::min(ends[0].VesselRadius, ends[1].VesselRadius);
  for (const WallEnd& end : ends)
  {
    if (graftRadius > 0.9 * end.VesselRadius / std::max(std::sin(angle), 0.5))
    {
      std::ostringstream message;
      message << "GraftRadius " << graftRadius << " is too large for the vessel (radius " << end.VesselRadius
              << ") at an anastomosis: its end would not fit inside; make GraftRadius smaller.";
      return Failure(message.str());
    }
  }
  const double edge = MeanEdgeLength(surface);
  const double step = std::min(0.5 * edge, 0.25 * graftRadius);

  // The path between the wall points: given, or bowed.
  std::vector<Point3> path;
  if (pathGiven)
  {
    path = parameters.Path;
    // Each end leaves the vessel along the path.
    ends[0].Leaving = (path[std::min<std::size_t>(1, path.size() - 1)] - path[0]).normalized();
    ends[1].Leaving = (path[path.size() - 2] - path.back()).normalized();
    ends[0].Wall = path.front();
    ends[1].Wall = path.back();
  }
  else
  {
    const double bow = parameters.Bow > 0.0 ? parameters.Bow : 4.0 * graftRadius;
    const double length = (ends[1].Wall - ends[0].Wall).norm() + 4.0 * bow;
    path = BypassPath(ends[0], ends[1], bow, static_cast<std::size_t>(std::ceil(length / step)));
  }
  // Away from its ends the graft stays out of the vessel, by a graft radius.
  const std::vector<double> arc = ArcLengths(path);
  for (std::size_t k = 0; k < path.size(); ++k)
  {
    const double fromEnds = std::min(arc[k], arc.back() - arc[k]);
    double radius = 0.0;
    const double outside = vessel.OutsideBy(path[k], &radius);
    if (fromEnds > 3.0 * (graftRadius + radius) && outside < graftRadius)
    {
      return Failure(pathGiven ? "The path runs through the vessel, or within a graft radius of its wall, away from "
                                 "its ends; route it outside the vessel."
                               : "The bowed path runs within a graft radius of the vessel's wall; increase Bow.");
    }
  }
  if (ApproachesItself(path, 2.0 * graftRadius, 4.0 * graftRadius))
  {
    return Failure("The path crosses or nearly touches itself; give a path that stays two graft radii clear of "
                   "itself.");
  }
  progress(0.1);

  // The axis: from the immersed end inside the vessel out through the
  // wall, along the path, and in again.
  BypassGraftResult result;
  static_cast<TriangleSurface&>(result) = surface;
  result.MakeSourcesExplicit();
  result.CellDataFrom = result.SourceTriangle;
  result.Region.assign(result.Triangles.size(), RegionValue(Region::Untouched));
  std::array<Point3, 2> immersed;
  for (int e = 0; e < 2; ++e)
  {
    const double depth = parameters.ImmersionDepth > 0.0 ? parameters.ImmersionDepth : ends[e].VesselRadius;
    immersed[e] = ends[e].Wall - depth * ends[e].Leaving;
    if (vessel.OutsideBy(immersed[e]) > -0.25 * graftRadius)
    {
      return Failure("The graft's end does not reach into the vessel at an anastomosis; increase ImmersionDepth, or "
                     "make AnastomosisAngle larger.");
    }
  }
  std::vector<Point3> axis{ immersed[0] };
  AppendStraight(axis, immersed[0], path.front(), step);
  for (std::size_t k = 1; k < path.size(); ++k)
  {
    axis.push_back(path[k]);
  }
  AppendStraight(axis, path.back(), immersed[1], step);

  // Both ends closed by discs square to the axis, the tube between them.
  const std::size_t count = std::max<std::size_t>(12, static_cast<std::size_t>(std::lround(2.0 * Pi * graftRadius / edge)));
  auto nearestVertex = [&](const Point3& p) {
    vtkIdType best = 0;
    double nearest = 1e300;
    for (vtkIdType v = 0; v < static_cast<vtkIdType>(surface.Points.size()); ++v)
    {
      const double d = (surface.Points[v] - p).squaredNorm();
      if (d < nearest)
      {
        nearest = d;
        best = v;
      }
    }
    return best;
  };
  const ClosedEnd first =
    AddClosedEnd(result, immersed[0], -ends[0].Leaving, graftRadius, count, false, nearestVertex(ends[0].Wall));
  const ClosedEnd second =
    AddClosedEnd(result, immersed[1], -ends[1].Leaving, graftRadius, count, false, nearestVertex(ends[1].Wall));
  BridgeParameters bridge;
  bridge.First = first.Ring;
  bridge.Second = second.Ring;
  bridge.Axis = axis;
  bridge.FirstRadius = bridge.SecondRadius = graftRadius;
  bridge.FirstCenter = immersed[0];
  bridge.FirstNormal = -ends[0].Leaving;
  bridge.SecondCenter = immersed[1];
  bridge.SecondNormal = -ends[1].Leaving;
  const BridgeResult tube = BuildBridgeTube(result, bridge);
  if (!tube.Error.empty())
  {
    return Failure("The graft: " + tube.Error);
  }
  progress(0.3);

  // Only the graft's two ends go into the exact union, up to where the
  // axis stands three graft radii clear of the wall: its middle cannot meet
  // the vessel, and joins the ends again along their cut after the union
  // (which keeps a branch's openings bit for bit).
  const std::vector<double> axisArc = ArcLengths(tube.Axis);
  double nearEnd = 0.0, nearOtherEnd = axisArc.back();
  for (std::size_t k = 0; k < tube.Axis.size() && vessel.OutsideBy(tube.Axis[k]) < 3.0 * graftRadius; ++k)
  {
    nearEnd = axisArc[k];
  }
  for (std::size_t k = tube.Axis.size(); k-- > 0 && vessel.OutsideBy(tube.Axis[k]) < 3.0 * graftRadius;)
  {
    nearOtherEnd = axisArc[k];
  }
  const double margin = 2.0 * graftRadius;
  // Each tube vertex's place along the axis: its ring's (the closed ends'
  // rings are the first and the last).
  std::vector<double> abscissaOf(result.Points.size(), 0.0);
  for (vtkIdType v : second.Ring)
  {
    abscissaOf[v] = axisArc.back();
  }
  for (std::size_t k = 0; k < tube.NewPoints.size(); ++k)
  {
    abscissaOf[tube.NewPoints[k]] = axisArc[tube.NewPointRings[k]];
  }
  std::vector<Triangle> graftEnds, graftMiddle;
  for (const Triangle& tri : tube.Triangles)
  {
    bool inEnds = true;
    for (vtkIdType v : tri)
    {
      const double s = abscissaOf[v];
      inEnds = inEnds && (s <= nearEnd + margin || s >= nearOtherEnd - margin);
    }
    (inEnds || nearEnd + margin >= nearOtherEnd - margin ? graftEnds : graftMiddle).push_back(tri);
  }
  graftEnds.insert(graftEnds.end(), first.Disc.begin(), first.Disc.end());
  graftEnds.insert(graftEnds.end(), second.Disc.begin(), second.Disc.end());
  const vtkIdType wallCell = result.Triangles.empty() ? -1 : 0;
  const JoinedInPlace joined = JoinIntoSurface(result, result.Region, graftEnds, RegionValue(Region::Graft), wallCell,
    parameters.Join, [&](double value) { progress(0.3 + 0.6 * value); });
  if (!joined.Error.empty())
  {
    return Failure("Joining the graft: " + joined.Error);
  }
  for (Triangle tri : graftMiddle)
  {
    if (joined.BranchTurned)
    {
      std::swap(tri[1], tri[2]); // as the ends now run
    }
    result.Triangles.push_back(tri);
    result.SourceTriangle.push_back(-1);
    result.CellDataFrom.push_back(wallCell);
    result.Region.push_back(RegionValue(Region::Graft));
  }
  if (CountIntersectionsAmong(result, [&](std::size_t t) { return result.Region[t] != RegionValue(Region::Untouched); }) > 0)
  {
    return Failure("The graft cuts through itself or the vessel; increase Bow, or move ProximalPoint and DistalPoint "
                   "farther apart.");
  }
  result.GraftAxis = tube.Axis;
  result.GraftRadius = graftRadius;
  result.Anastomoses = { ends[0].Wall, ends[1].Wall };
  result.ImmersedEnds = immersed;
  result.EndNormals = { -ends[0].Leaving, -ends[1].Leaving };
  result.JunctionPoints = joined.JunctionPoints;
  result.JunctionTriangles = joined.JunctionTriangles;
  progress(1.0);
  return result;
}

} // namespace vi
