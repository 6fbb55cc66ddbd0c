#include "viBypassGraft.h"

#include "viBridgeTube.h"
#include "viConventions.h"
#include "viTubularStent.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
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
// lumen (positive inside, in the vessel's radii there). The path's search
// and the graft's ends ask this of every sample of a path, thousands of
// times; runs of segments whose bounding sphere lies farther than the
// nearest point found so far are passed over, which gives
// ProjectOntoCenterlines' answer (the first nearest segment) in a tenth
// of its time.
class VesselProbe
{
public:
  explicit VesselProbe(const std::vector<CenterlinePath>& paths)
    : Paths(paths)
  {
    for (std::size_t p = 0; p < paths.size(); ++p)
    {
      const std::vector<Point3>& points = paths[p].Points;
      for (std::size_t first = 0; first + 1 < points.size(); first += RunLength)
      {
        const std::size_t last = std::min(first + RunLength, points.size() - 1);
        Eigen::AlignedBox3d box;
        for (std::size_t i = first; i <= last; ++i)
        {
          box.extend(points[i]);
        }
        Run run{ p, first, last, box.center(), 0.0 };
        for (std::size_t i = first; i <= last; ++i)
        {
          run.Radius = std::max(run.Radius, (points[i] - run.Centre).norm());
        }
        this->Runs.push_back(run);
      }
    }
  }

  // The distance from the nearest axis, less the vessel's radius there.
  double OutsideBy(const Point3& q, double* radius = nullptr) const
  {
    const CenterlineLocation at = this->Nearest(q);
    const double r = InterpolateAt(this->Paths[at.Path].Radii, at.Location);
    if (radius)
    {
      *radius = r;
    }
    return at.Location.Distance - r;
  }

private:
  static constexpr std::size_t RunLength = 16;
  struct Run
  {
    std::size_t Path, First, Last; // segments First .. Last - 1
    Point3 Centre;
    double Radius;
  };

  // As ProjectOntoCenterlines: on each path the first segment nearest q,
  // starting from its first point; of the paths, the first nearest.
  CenterlineLocation Nearest(const Point3& q) const
  {
    CenterlineLocation best;
    best.Location.Distance = std::numeric_limits<double>::infinity();
    std::size_t path = this->Paths.size();
    PolylineLocation onPath;
    auto finishPath = [&]() {
      if (path < this->Paths.size() && onPath.Distance < best.Location.Distance)
      {
        best.Path = path;
        best.Location = onPath;
      }
    };
    for (const Run& run : this->Runs)
    {
      const std::vector<Point3>& points = this->Paths[run.Path].Points;
      if (run.Path != path)
      {
        finishPath();
        path = run.Path;
        onPath = PolylineLocation();
        onPath.Point = points.front();
        onPath.Distance = (q - points.front()).norm();
      }
      // A run that cannot hold a nearer point than either answer so far;
      // the margin covers the rounding of the distances compared.
      const double bound = std::min(onPath.Distance, best.Location.Distance);
      if ((q - run.Centre).norm() - run.Radius > bound * (1.0 + 1e-12))
      {
        continue;
      }
      for (std::size_t i = run.First; i < run.Last; ++i)
      {
        const PolylineLocation at = ClosestPointOnSegment(points, i, q);
        if (at.Distance < onPath.Distance)
        {
          onPath = at;
        }
      }
    }
    finishPath();
    return best;
  }

  const std::vector<CenterlinePath>& Paths;
  std::vector<Run> Runs;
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
  // A quartic Bezier curve: its first and last arms lie along the leaving
  // directions, so that the path goes on straight from the immersed ends
  // (a kink at the wall would crowd the graft's rings where the join cuts
  // them), and its middle control point lifts it to the bow. The arms stop
  // short of each other along the chord: crossing, they would loop.
  const Point3 chord = distal.Wall - proximal.Wall;
  const double span = chord.norm();
  const Point3 along = span > 0.0 ? Point3(chord / span) : Point3::Zero();
  const double forward = std::max({ proximal.Leaving.dot(along), -distal.Leaving.dot(along), 1e-3 });
  const double arm = std::min(bow, 0.4 * span / forward);
  const Point3 lift = (proximal.Outward + distal.Outward).normalized();
  const Point3 middle = 0.5 * (proximal.Wall + distal.Wall);
  // The curve's middle is (b0 + 4 b1 + 6 b2 + 4 b3 + b4) / 16: `bow` above
  // the chord's middle.
  const double raise = (16.0 * bow - 4.0 * arm * (proximal.Leaving + distal.Leaving).dot(lift)) / 6.0;
  const Point3 b[5] = { proximal.Wall, proximal.Wall + arm * proximal.Leaving, middle + raise * lift,
    distal.Wall + arm * distal.Leaving, distal.Wall };
  std::vector<Point3> path;
  for (std::size_t k = 0; k <= samples; ++k)
  {
    const double t = static_cast<double>(k) / static_cast<double>(samples);
    const double u = 1.0 - t;
    path.push_back(u * u * u * u * b[0] + 4.0 * u * u * u * t * b[1] + 6.0 * u * u * t * t * b[2] +
      4.0 * u * t * t * t * b[3] + t * t * t * t * b[4]);
  }
  return path;
}

double LargestCurvature(const std::vector<Point3>& path)
{
  double largest = 0.0;
  for (std::size_t k = 1; k + 1 < path.size(); ++k)
  {
    const Point3 in = path[k] - path[k - 1], out = path[k + 1] - path[k];
    const double lengths = 0.5 * (in.norm() + out.norm());
    if (lengths > 0.0)
    {
      largest = std::max(largest, std::atan2(in.cross(out).norm(), in.dot(out)) / lengths);
    }
  }
  return largest;
}

namespace
{

BypassGraftResult PlaceAtGraftRadius(const TriangleSurface& surface, const std::vector<CenterlinePath>& centerlines,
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
  const VesselProbe vessel(centerlines);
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

  // Away from its ends the graft stays out of the vessel, by a graft
  // radius; an empty answer is a path that does.
  auto throughVessel = [&](const std::vector<Point3>& candidate) {
    const std::vector<double> arc = ArcLengths(candidate);
    for (std::size_t k = 0; k < candidate.size(); ++k)
    {
      const double fromEnds = std::min(arc[k], arc.back() - arc[k]);
      double radius = 0.0;
      const double outside = vessel.OutsideBy(candidate[k], &radius);
      if (fromEnds > 3.0 * (graftRadius + radius) && outside < graftRadius)
      {
        return true;
      }
    }
    return false;
  };
  // The bridge needs a bend no tighter than the graft's radius; half of
  // that leaves room for its smoothing of the axis.
  const double tightestBend = 2.0 * graftRadius;
  auto crossesItself = [&](const std::vector<Point3>& candidate) {
    return ApproachesItself(candidate, 2.0 * graftRadius, 4.0 * graftRadius);
  };

  // The path between the wall points: given, or bowed.
  std::vector<Point3> path;
  double bow = 0.0;
  if (pathGiven)
  {
    path = parameters.Path;
    // Each end leaves the vessel along the path.
    ends[0].Leaving = (path[std::min<std::size_t>(1, path.size() - 1)] - path[0]).normalized();
    ends[1].Leaving = (path[path.size() - 2] - path.back()).normalized();
    ends[0].Wall = path.front();
    ends[1].Wall = path.back();
    if (throughVessel(path))
    {
      return Failure("The path runs through the vessel, or within a graft radius of its wall, away from its ends; "
                     "route it outside the vessel.");
    }
    if (crossesItself(path))
    {
      return Failure("The path crosses or nearly touches itself; give a path that stays two graft radii clear of "
                     "itself.");
    }
  }
  else
  {
    const double span = (ends[1].Wall - ends[0].Wall).norm();
    auto bowed = [&](double height) {
      const double length = span + 4.0 * height;
      return BypassPath(ends[0], ends[1], height, static_cast<std::size_t>(std::ceil(length / step)));
    };
    auto feasible = [&](const std::vector<Point3>& candidate) {
      return LargestCurvature(candidate) * tightestBend <= 1.0 && !crossesItself(candidate) &&
        !throughVessel(candidate);
    };
    if (parameters.Bow > 0.0)
    {
      bow = parameters.Bow;
      path = bowed(bow);
      if (LargestCurvature(path) * tightestBend > 1.0)
      {
        // Too low a bow turns sharply at the ends, too high one at the top.
        const bool higher = LargestCurvature(bowed(1.5 * bow)) < LargestCurvature(bowed(bow / 1.5));
        std::ostringstream message;
        message << "Bow " << bow << " bends the graft's path tighter than GraftRadius " << graftRadius
                << " allows; make Bow " << (higher ? "larger" : "smaller") << ".";
        return Failure(message.str());
      }
      if (throughVessel(path))
      {
        return Failure("The bowed path runs within a graft radius of the vessel's wall; make Bow larger.");
      }
      if (crossesItself(path))
      {
        return Failure("The bowed path nearly touches itself; move ProximalPoint and DistalPoint farther apart.");
      }
    }
    else
    {
      // Four graft radii, or the nearest height to it that suits the graft
      // and the span: higher first (a long span turns gently only when
      // high), then lower, down to the circular arc's (a short span turns
      // tightly at the top of a high bow).
      const Point3 along = (ends[1].Wall - ends[0].Wall).normalized();
      const double tilt = std::acos(std::clamp(0.5 * (ends[0].Leaving.dot(along) - ends[1].Leaving.dot(along)), -1.0, 1.0));
      const double arc = 0.5 * span * std::tan(0.5 * tilt);
      std::vector<double> heights;
      for (double factor : { 1.0, 1.25, 1.5, 2.0, 2.5, 3.0, 4.0, 0.8, 0.6, 0.45, 0.35, 0.25 })
      {
        if (4.0 * graftRadius * factor > arc)
        {
          heights.push_back(4.0 * graftRadius * factor);
        }
      }
      heights.push_back(arc);
      for (double height : heights)
      {
        std::vector<Point3> candidate = bowed(height);
        if (feasible(candidate))
        {
          bow = height;
          path = std::move(candidate);
          break;
        }
      }
      if (path.empty())
      {
        std::ostringstream message;
        message << "No bowed path between ProximalPoint and DistalPoint (" << span << " apart) bends gently enough "
                << "for GraftRadius " << graftRadius << " and stays clear of the vessel; make GraftRadius smaller.";
        BypassGraftResult failed = Failure(message.str());
        failed.GraftRadius = graftRadius;
        failed.NoGentlePath = true;
        return failed;
      }
    }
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

  // Only the graft's two ends go into the exact union, up to a graft
  // radius past where the axis stands one and a half graft radii clear of
  // the wall: its middle cannot meet the vessel, and joins the ends again
  // along their cut after the union (which keeps a branch's openings bit
  // for bit). The exact union's work grows with what it unites, so each
  // length of graft kept out of it is time saved.
  const std::vector<double> axisArc = ArcLengths(tube.Axis);
  double nearEnd = 0.0, nearOtherEnd = axisArc.back();
  for (std::size_t k = 0; k < tube.Axis.size() && vessel.OutsideBy(tube.Axis[k]) < 1.5 * graftRadius; ++k)
  {
    nearEnd = axisArc[k];
  }
  for (std::size_t k = tube.Axis.size(); k-- > 0 && vessel.OutsideBy(tube.Axis[k]) < 1.5 * graftRadius;)
  {
    nearOtherEnd = axisArc[k];
  }
  const double margin = 1.0 * graftRadius;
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
  result.Bow = bow;
  result.Anastomoses = { ends[0].Wall, ends[1].Wall };
  result.ImmersedEnds = immersed;
  result.EndNormals = { -ends[0].Leaving, -ends[1].Leaving };
  result.JunctionPoints = joined.JunctionPoints;
  result.JunctionTriangles = joined.JunctionTriangles;
  progress(1.0);
  return result;
}

} // namespace

BypassGraftResult PlaceBypassGraft(const TriangleSurface& surface, const std::vector<CenterlinePath>& centerlines,
  const BypassGraftParameters& parameters, const ProgressCallback& progress)
{
  BypassGraftResult result = PlaceAtGraftRadius(surface, centerlines, parameters, progress);
  // Left at its default, the graft is as wide as the narrower vessel at
  // its ends; where those stand too close for so wide a graft to bend out
  // of the vessel and back (an aorta's default points, two radii apart),
  // narrower grafts are tried, down to half that width, as a surgeon would
  // take a smaller conduit. GraftRadius given is kept as given.
  if (parameters.GraftRadius > 0.0 || !result.NoGentlePath)
  {
    return result;
  }
  const double vesselWide = result.GraftRadius;
  for (double fraction : { 0.75, 0.5 })
  {
    BypassGraftParameters narrower = parameters;
    narrower.GraftRadius = fraction * vesselWide;
    result = PlaceAtGraftRadius(surface, centerlines, narrower, progress);
    if (!result.NoGentlePath)
    {
      break;
    }
  }
  return result;
}

} // namespace vi
