#include "viBisectBifurcation.h"

#include "viBridgeTube.h"
#include "viCenterlineGeometry.h"
#include "viConventions.h"
#include "viRingStitch.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace vi
{
namespace
{

// The septum's depth below its circles (the sagitta of the common chord)
// and the gap between each limb's inner side and the septum's plane on the
// first ring after it, in edges: small enough that the strips across them
// keep their angles, large enough that the limbs part at once.
constexpr double SeptumSagitta = 0.35;
constexpr double LimbClearance = 0.3;

const char* SideBranchAdvice = "bisection is for limbs at a small angle; a branch leaving at a wider angle is the "
                               "side-branch case (section 7) that vtkJoinBranch handles.";

struct Path
{
  std::vector<Point3> Points;
  std::vector<double> Arc;
  std::vector<Point3> Tangents;
  Point3 At(double s) const { return LocateAbscissa(this->Points, this->Arc, s).Point; }
  Point3 TangentAt(double s) const
  {
    return InterpolatedTangent(this->Tangents, LocateAbscissa(this->Points, this->Arc, s));
  }
  double Length() const { return this->Arc.back(); }
};

Path MakePath(std::vector<Point3> points)
{
  Path path;
  path.Points = std::move(points);
  path.Arc = ArcLengths(path.Points);
  path.Tangents = vi::Tangents(path.Points);
  return path;
}

vtkIdType Nearest(const std::vector<Point3>& points, const std::vector<vtkIdType>& loop, const Point3& p)
{
  vtkIdType best = loop.front();
  for (vtkIdType v : loop)
  {
    if ((points[v] - p).squaredNorm() < (points[best] - p).squaredNorm())
    {
      best = v;
    }
  }
  return best;
}

// The vertex of a contour nearest to each of a run of points that move
// along the device a little at a time: a walk along the contour from the
// last answer while the distance falls. A cut contour is a convex section
// of the vessel, along which the distance from a point inside the device
// falls to one minimum, so the walk ends where a scan of the whole contour
// would, in a few steps instead of one per contour vertex.
class NearestOnContour
{
public:
  NearestOnContour(const std::vector<Point3>& points, const std::vector<vtkIdType>& loop)
    : Points(points)
    , Loop(loop)
  {
  }
  vtkIdType operator()(const Point3& p)
  {
    const std::size_t n = this->Loop.size();
    auto distance = [&](std::size_t k) { return (this->Points[this->Loop[k]] - p).squaredNorm(); };
    for (bool moved = true; moved;)
    {
      moved = false;
      for (const std::size_t next : { (this->Hint + 1) % n, (this->Hint + n - 1) % n })
      {
        if (distance(next) < distance(this->Hint))
        {
          this->Hint = next;
          moved = true;
        }
      }
    }
    return this->Loop[this->Hint];
  }

private:
  const std::vector<Point3>& Points;
  const std::vector<vtkIdType>& Loop;
  std::size_t Hint = 0;
};

// The wall's mean edge beside each contour: over the triangles within two
// radii of its centre that touch no contour (those that do are cut, and a
// plane's section leaves some of them a hair thin).
std::array<double, 3> WallEdgesBeside(const std::vector<Point3>& points, const std::vector<Triangle>& triangles,
  const std::array<const std::vector<vtkIdType>*, 3>& contours, const std::array<const LoopCircle*, 3>& circles,
  const std::array<double, 3>& fallback)
{
  std::vector<char> on(points.size(), 0);
  for (const std::vector<vtkIdType>* contour : contours)
  {
    for (vtkIdType v : *contour)
    {
      on[v] = 1;
    }
  }
  std::array<double, 3> sum{}, count{};
  for (const Triangle& tri : triangles)
  {
    if (on[tri[0]] || on[tri[1]] || on[tri[2]])
    {
      continue;
    }
    for (int c = 0; c < 3; ++c)
    {
      if ((points[tri[0]] - circles[c]->Center).squaredNorm() < 4.0 * circles[c]->Radius * circles[c]->Radius)
      {
        sum[c] += (points[tri[0]] - points[tri[1]]).norm() + (points[tri[1]] - points[tri[2]]).norm() +
          (points[tri[2]] - points[tri[0]]).norm();
        count[c] += 3.0;
      }
    }
  }
  std::array<double, 3> edges = fallback;
  for (int c = 0; c < 3; ++c)
  {
    if (count[c] > 0.0)
    {
      edges[c] = sum[c] / count[c];
    }
  }
  return edges;
}

// The device's edge at `distance` along its axis from an end whose own
// edge is `near`: from there to `far` linearly over about two rings, or
// over as many as keep the change to a sixth of the edge per ring (rings
// lie one edge apart), so that the vertex count changes ring by ring and
// the stitching between rings of different counts keeps its angles.
double RampedEdge(double distance, double near, double far)
{
  const double ramp = std::max(near + far, 6.0 * std::abs(far - near));
  return far + (near - far) * std::max(0.0, 1.0 - distance / ramp);
}

// A limb's axis past the septum: `path` (from Pi3 on) moved at its start
// onto `start` and turned there square to the septum's plane (`normal`):
// the move fading out over `shiftLength`, the turn over `turnLength`, from
// the path's own tangent at its start, as AlignedEnds does it at the
// contours.
std::vector<Point3> LeaveSeptum(
  std::vector<Point3> path, const Point3& start, const Point3& normal, double shiftLength, double turnLength)
{
  const std::vector<double> arc = ArcLengths(path);
  const Point3 tangent = Tangents(path).front();
  const Point3 offset = start - path.front();
  for (std::size_t k = 0; k < path.size(); ++k)
  {
    const double u = std::min(1.0, arc[k] / shiftLength), w = std::min(1.0, arc[k] / turnLength);
    const double shift = 1.0 - u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
    const double turn = arc[k] * (1.0 - w) * (1.0 - w) * (1.0 - w);
    path[k] += shift * offset + turn * (normal - tangent);
  }
  path.front() = start;
  return path;
}

// A short limb's axis past the septum: `path` (from Pi3 on) moved as a
// whole onto `start`, and turned there square to the septum's plane
// (`normal`), the turn fading over `turned` (set here: a limb radius
// `radius`, longer for a wider turn so that its curvature stays under
// a third of the radius's inverse and the rings on its inner side keep
// two thirds of their spacing); the move and what the turn leaves fade over the last
// `bendLength`, the bend onto the child's circle. Unlike LeaveSeptum,
// the limb takes its path's direction from where the turn ends, not
// from where the move has faded.
std::vector<Point3> FollowFromSeptum(std::vector<Point3> path, const Point3& start, const Point3& normal,
  double radius, double bendLength, double& turned)
{
  const std::vector<double> arc = ArcLengths(path);
  const double length = arc.back();
  const Point3 tangent = (LocateAbscissa(path, arc, std::min(radius, 0.5 * length)).Point - path.front()).normalized();
  const double angle = std::acos(std::clamp(tangent.dot(normal), -1.0, 1.0));
  turned = std::max(radius, 4.5 * angle * radius);
  const Point3 offset = start - path.front();
  for (std::size_t k = 0; k < path.size(); ++k)
  {
    // H(w) = w - w^3 + w^4 / 2: H' = 1 at the septum (the axis leaves it
    // along `normal`), 0 from w = 1 on, H'' = -6 w (1 - w).
    const double w = std::min(1.0, arc[k] / turned);
    const double turn = turned * (w - w * w * w + 0.5 * w * w * w * w);
    const double u = std::clamp((arc[k] - (length - bendLength)) / bendLength, 0.0, 1.0);
    const double kept = 1.0 - u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
    path[k] += kept * (offset + turn * (normal - tangent));
  }
  path.front() = start;
  return path;
}

// A limb's path held at least `clear` off the plane between the limbs
// (through `origin`, `outward` its normal towards this limb): where the
// path's own distance h from it exceeds clear + width it is left as it is,
// below clear - width it is moved out to clear, and between the two the
// distance blends from one to the other with a continuous curvature
// (clear + width F((h - clear) / width), F' a smoothstep from 0 to 1).
// Near the septum both limbs of a Y run closer than their radii allow;
// moving them out only there, rather than bending each whole limb from
// its place at the septum to its child, keeps them parallel to the Y's
// limbs from where those stand apart.
std::vector<Point3> HeldClear(
  std::vector<Point3> path, const Point3& origin, const Point3& outward, double clear, double width)
{
  for (Point3& p : path)
  {
    const double h = outward.dot(p - origin);
    const double t = std::clamp(0.5 * ((h - clear) / width + 1.0), 0.0, 1.0);
    const double held = t < 1.0 ? clear + width * t * t * t * (2.0 - t) : h;
    p += (held - h) * outward;
  }
  return path;
}

} // namespace

BisectionResult BuildBisection(TriangleSurface& surface, const BisectionParameters& parameters)
{
  BisectionResult result;
  std::vector<Point3>& points = surface.Points;
  const std::vector<vtkIdType>& parent = parameters.Parent;
  const std::array<std::vector<vtkIdType>, 2>& children = parameters.Children;
  if (parent.size() < 3 || children[0].size() < 3 || children[1].size() < 3)
  {
    result.Error = "A contour to bisect has fewer than three vertices; cut the vessel where it is open all round.";
    return result;
  }
  const double t3 = parameters.BisectionPosition;
  if (!(t3 > 0.0 && t3 < 1.0))
  {
    result.Error = "BisectionPosition must lie between 0 and 1 (a fraction of the way from the parent's contour to "
                   "the children's); set it inside that range.";
    return result;
  }
  const LoopCircle main = MeasureCircle(points, parent);
  const std::array<LoopCircle, 2> ends{ MeasureCircle(points, children[0]), MeasureCircle(points, children[1]) };
  Redistribute(points, surface.Triangles, parent, main);
  Redistribute(points, surface.Triangles, children[0], ends[0]);
  Redistribute(points, surface.Triangles, children[1], ends[1]);
  const double mainRadius = parameters.MainRadius > 0.0 ? parameters.MainRadius : main.Radius;
  std::array<double, 2> limbRadius{};
  std::array<double, 2> endEdge{};
  for (int i = 0; i < 2; ++i)
  {
    limbRadius[i] = parameters.LimbRadii[i] > 0.0 ? parameters.LimbRadii[i] : ends[i].Radius;
    endEdge[i] = 2.0 * ends[i].Radius * std::sin(Pi / static_cast<double>(children[i].size()));
  }
  const double mainEdge = 2.0 * main.Radius * std::sin(Pi / static_cast<double>(parent.size()));
  // Between its ends the device takes the wall's edge where that is
  // coarser than the contours': a plane's section is finer than the wall
  // it crosses (1.25 times on the segmented phantom, 2.5 on a lofted one),
  // and the device often spans more wall than the parts it joins.
  const std::array<double, 3> wallEdge = WallEdgesBeside(points, surface.Triangles,
    { &parent, &children[0], &children[1] }, { &main, &ends[0], &ends[1] }, { mainEdge, endEdge[0], endEdge[1] });
  const double mainTarget = std::max(mainEdge, wallEdge[0]);
  const std::array<double, 2> limbTarget{ std::max(endEdge[0], wallEdge[1]), std::max(endEdge[1], wallEdge[2]) };

  // Directions: the parent's normal towards the children, each child's
  // along its limb (away from the parent).
  const Point3 childMiddle = 0.5 * (ends[0].Center + ends[1].Center);
  const Point3 mainNormal = main.Normal.dot(childMiddle - main.Center) >= 0.0 ? main.Normal : Point3(-main.Normal);
  std::array<Point3, 2> limbDirection;
  for (int i = 0; i < 2; ++i)
  {
    const Point3 away = ends[i].Center - main.Center;
    limbDirection[i] = ends[i].Normal.dot(away) >= 0.0 ? ends[i].Normal : Point3(-ends[i].Normal);
    if (!(mainNormal.dot(away) > 0.0) || !(limbDirection[i].dot(mainNormal) > std::cos(MaximumLimbAngle)))
    {
      result.Error = std::string("A child's contour faces away from the parent's; ") + SideBranchAdvice;
      return result;
    }
  }
  const double limbAngle = std::acos(std::clamp(limbDirection[0].dot(limbDirection[1]), -1.0, 1.0));
  if (limbAngle > MaximumLimbAngle)
  {
    std::ostringstream message;
    message << "The children's contours face " << limbAngle * 180.0 / Pi << " degrees apart (at most "
            << MaximumLimbAngle * 180.0 / Pi << "); " << SideBranchAdvice;
    result.Error = message.str();
    return result;
  }

  // The two full paths, parent to child: given, or a Y whose branch point
  // lies on its trunk at BisectionPosition of the way from the parent's
  // centre to the children's (along the trunk, then straight on). Its limbs
  // are moved to start beside the septum below, once the septum stands.
  std::array<std::vector<Point3>, 2> given = parameters.Paths;
  const bool defaultY = given[0].size() < 2 || given[1].size() < 2;
  std::vector<Point3> trunk = parameters.Trunk;
  double branchAbscissa = 0.0;
  if (defaultY)
  {
    if (trunk.size() < 2)
    {
      trunk = { main.Center, main.Center + (childMiddle - main.Center).dot(mainNormal) * mainNormal };
    }
    else if ((trunk.back() - main.Center).norm() < (trunk.front() - main.Center).norm())
    {
      std::reverse(trunk.begin(), trunk.end());
    }
    const std::vector<double> trunkArc = ArcLengths(trunk);
    double low = 0.0, high = trunkArc.back();
    for (int iteration = 0; iteration < 60; ++iteration)
    {
      const double tau = 0.5 * (low + high);
      const Point3 branch = LocateAbscissa(trunk, trunkArc, tau).Point;
      const double rest = 0.5 * ((ends[0].Center - branch).norm() + (ends[1].Center - branch).norm());
      (tau / (tau + rest) < t3 ? low : high) = tau;
    }
    branchAbscissa = 0.5 * (low + high);
    trunk = PathBetween(trunk, 0.0, branchAbscissa);
    for (int i = 0; i < 2; ++i)
    {
      given[i] = trunk;
      given[i].push_back(ends[i].Center);
    }
  }
  const double edge = std::min({ mainEdge, endEdge[0], endEdge[1] });
  std::array<Path, 2> full, limbPath;
  for (int i = 0; i < 2; ++i)
  {
    if ((given[i].back() - main.Center).norm() < (given[i].front() - main.Center).norm())
    {
      std::reverse(given[i].begin(), given[i].end());
    }
    result.Paths[i] = given[i];
    // Smoothed over about the main radius (twice the bridge's reach): where
    // a centerline turns into a limb within a radius, the limb's rings
    // would fan out on the septum's side.
    const std::vector<Point3> smoothed = SmoothedAxis(given[i], edge, 2.0 * mainRadius);
    full[i] = MakePath(AlignedEnds(smoothed, main.Center, mainNormal, ends[i].Center, limbDirection[i],
      std::max(main.Radius, ends[i].Radius)));
    // The limb bends onto its child's circle over a length of its own
    // radius (four), not the body's: over four main radii the bend would
    // take most of a limb, and its direction with it.
    limbPath[i] = MakePath(AlignedEnds(smoothed, main.Center, mainNormal, ends[i].Center, limbDirection[i],
      ends[i].Radius));
  }

  // The body's axis: midway between the two paths at equal distances
  // along them (where they run together, on both), up to Pi3, at
  // BisectionPosition of their mean length; there each limb's path starts
  // at the same distance.
  const double septumAbscissa = t3 * 0.5 * (full[0].Length() + full[1].Length());
  if (!(septumAbscissa < std::min(full[0].Length(), full[1].Length())))
  {
    result.Error = "The septum would lie beyond a child's contour; make BisectionPosition smaller.";
    return result;
  }
  const double sampling = 0.25 * edge;
  const std::size_t samples = std::max<std::size_t>(8, static_cast<std::size_t>(std::ceil(septumAbscissa / sampling)));
  std::vector<Point3> middle;
  for (std::size_t k = 0; k <= samples; ++k)
  {
    const double s = septumAbscissa * static_cast<double>(k) / static_cast<double>(samples);
    middle.push_back(0.5 * (full[0].At(s) + full[1].At(s)));
  }
  const Path body = MakePath(middle);
  const double bodyLength = body.Length();
  // The sense the parent's contour runs about the axis: the rings' angles
  // increase that way.
  const double sense = main.Normal.dot(mainNormal) >= 0.0 ? 1.0 : -1.0;
  const Point3 apart = ends[1].Center - ends[0].Center;
  struct BodyFrame
  {
    Point3 Center, Tangent, U, V; // U towards limb 2's circle, V = sense Tangent x U
  };
  auto frameAt = [&](double s) {
    BodyFrame frame;
    frame.Center = body.At(s);
    frame.Tangent = body.TangentAt(s);
    frame.U = (apart - frame.Tangent * frame.Tangent.dot(apart)).normalized();
    frame.V = sense * frame.Tangent.cross(frame.U);
    return frame;
  };

  // The circles: radii linear from the main radius to each limb's; their
  // common chord (half length c) from the full circle to the septum's,
  // quadratically, so that the circles part from the start at a rate that
  // grows to Pi3; each centre sqrt(r^2 - c^2) off the body's axis.
  const double septumEdge = mainEdge + (0.5 * (endEdge[0] + endEdge[1]) - mainEdge) * t3;
  const double narrowest = std::min(limbRadius[0], limbRadius[1]);
  if (SeptumSagitta * septumEdge >= 0.5 * narrowest)
  {
    result.Error = "The limbs are too narrow for the contours' edges to form a septum; give LimbRadius1 and "
                   "LimbRadius2 larger values or cut where the vessels are finer meshed.";
    return result;
  }
  const double septumChord = std::sqrt(narrowest * narrowest - std::pow(narrowest - SeptumSagitta * septumEdge, 2));
  auto circleRadius = [&](int i, double t) { return mainRadius + (limbRadius[i] - mainRadius) * t; };
  auto chordAt = [&](double t) {
    const double r = std::min(circleRadius(0, t), circleRadius(1, t));
    return r * (1.0 - (1.0 - septumChord / narrowest) * t * t);
  };
  auto offsetAt = [&](int i, double t) {
    const double r = circleRadius(i, t), c = chordAt(t);
    return std::sqrt(std::max(0.0, r * r - c * c));
  };
  // The body's edge: the contours' at the parent and, a ring either side,
  // at the septum (so that the strips at Pi3, whose edges run longest and
  // whose angles are narrowest, keep the proportions they were made for),
  // the wall's between them.
  const double septumTarget = mainTarget + (0.5 * (limbTarget[0] + limbTarget[1]) - mainTarget) * t3;
  auto bodyEdgeAt = [&](double s) {
    const double far = mainTarget + (septumTarget - mainTarget) * s / bodyLength;
    return std::min(
      RampedEdge(s, mainEdge, far), RampedEdge(std::max(0.0, bodyLength - s - septumEdge), septumEdge, far));
  };
  const std::vector<double> bodyStations = RingStations(
    body.Points, body.Arc,
    [&](double s) {
      const double t = s / bodyLength;
      return std::max(offsetAt(0, t) + circleRadius(0, t), offsetAt(1, t) + circleRadius(1, t));
    },
    bodyEdgeAt, mainRadius);

  // Room for the device at its finest edge (an overestimate costs address
  // space only): the vectors then grow without copying what they hold.
  {
    const double bodyWidth = std::max(mainRadius, limbRadius[0] + limbRadius[1]);
    double area = 2.0 * Pi * bodyWidth * bodyLength;
    for (int i = 0; i < 2; ++i)
    {
      area += 2.0 * Pi * limbRadius[i] * (full[i].Length() - septumAbscissa);
    }
    const std::size_t estimate = static_cast<std::size_t>(area / (edge * edge));
    points.reserve(points.size() + estimate);
    surface.Inserted.reserve(surface.Inserted.size() + estimate);
    result.NewPoints.reserve(estimate);
    result.Triangles.reserve(2 * estimate);
  }

  // The new points interpolate the nearest parent vertex and the nearest
  // vertex of each child they lead to, by how far along they are.
  NearestOnContour nearestOnParent(points, parent);
  std::array<NearestOnContour, 2> nearestOnChild{ NearestOnContour(points, children[0]),
    NearestOnContour(points, children[1]) };
  auto addPoint = [&](const Point3& p, double progress, int limb) {
    const vtkIdType id = static_cast<vtkIdType>(points.size());
    InsertedPoint origin;
    origin.From.reserve(3);
    origin.Weights.reserve(3);
    origin.From.push_back(nearestOnParent(p));
    origin.Weights.push_back(1.0 - progress);
    for (int i = 0; i < 2; ++i)
    {
      if (limb == i || limb < 0)
      {
        origin.From.push_back(nearestOnChild[i](p));
        origin.Weights.push_back(limb < 0 ? 0.5 * progress : progress);
      }
    }
    points.push_back(p);
    surface.Inserted.push_back(std::move(origin));
    result.NewPoints.push_back(id);
    return id;
  };

  // Rings of the body, as two halves: halves[i][j] runs from a to b over
  // circle 1 (i = 0) or from b to a over circle 2, its Angles the fraction
  // of the way.
  const std::size_t bodyRings = bodyStations.size();
  std::array<std::vector<Ring>, 2> halves{ std::vector<Ring>(bodyRings), std::vector<Ring>(bodyRings) };
  {
    // a and b where the circles part: across the parent's plane from the
    // children's separation.
    const Point3 u = (apart - mainNormal * mainNormal.dot(apart)).normalized();
    const Point3 v = sense * mainNormal.cross(u);
    const vtkIdType a = Nearest(points, parent, main.Center + main.Radius * v);
    const vtkIdType b = Nearest(points, parent, main.Center - main.Radius * v);
    const std::size_t n = parent.size();
    const std::size_t ia = static_cast<std::size_t>(std::find(parent.begin(), parent.end(), a) - parent.begin());
    const std::size_t ib = static_cast<std::size_t>(std::find(parent.begin(), parent.end(), b) - parent.begin());
    for (int i = 0; i < 2; ++i)
    {
      const std::size_t from = i == 0 ? ia : ib, to = i == 0 ? ib : ia;
      std::vector<double> angles;
      for (std::size_t k = from;; k = (k + 1) % n)
      {
        halves[i][0].Ids.push_back(parent[k]);
        angles.push_back(AngleIn(points[parent[k]], main.Center, u, v));
        if (k == to)
        {
          break;
        }
      }
      angles = Unwrapped(angles);
      const double from0 = angles.front(), span = angles.back() - angles.front();
      for (double& angle : angles)
      {
        angle = (angle - from0) / span;
      }
      halves[i][0].Angles = angles;
      if (halves[i][0].Ids.size() < 3)
      {
        result.Error = "The parent's contour has too few vertices to be split in two; cut it where it is finer.";
        return result;
      }
    }
  }
  const double totalLength = bodyLength + 0.5 * (full[0].Length() + full[1].Length()) - septumAbscissa;
  BodyFrame septum = frameAt(bodyLength);
  std::array<double, 2> septumOffset{};
  for (std::size_t j = 1; j < bodyRings; ++j)
  {
    const double s = bodyStations[j], t = s / bodyLength;
    const BodyFrame frame = frameAt(s);
    const double progress = s / totalLength;
    const double c = chordAt(t);
    const double ringEdge = bodyEdgeAt(s);
    const vtkIdType a = addPoint(frame.Center + c * frame.V, progress, -1);
    const vtkIdType b = addPoint(frame.Center - c * frame.V, progress, -1);
    result.BodyAxis.push_back(frame.Center);
    result.BodyCircleCenters.emplace_back();
    result.BodyCircleRadii.emplace_back();
    for (int i = 0; i < 2; ++i)
    {
      const double r = circleRadius(i, t), x = offsetAt(i, t);
      const double gamma = std::acos(std::clamp(x / r, -1.0, 1.0));
      const Point3 centre = frame.Center + (i == 0 ? -x : x) * frame.U;
      result.BodyCircleCenters.back()[i] = centre;
      result.BodyCircleRadii.back()[i] = r;
      const double first = i == 0 ? gamma : Pi + gamma;
      const double span = 2.0 * Pi - 2.0 * gamma;
      const std::size_t count = std::max<std::size_t>(2, static_cast<std::size_t>(std::lround(r * span / ringEdge)));
      Ring& half = halves[i][j];
      half.Ids.push_back(i == 0 ? a : b);
      for (std::size_t k = 1; k < count; ++k)
      {
        const double psi = first + span * static_cast<double>(k) / static_cast<double>(count);
        half.Ids.push_back(addPoint(centre + r * (std::cos(psi) * frame.U + std::sin(psi) * frame.V), progress, i));
      }
      half.Ids.push_back(i == 0 ? b : a);
      for (std::size_t k = 0; k <= count; ++k)
      {
        half.Angles.push_back(static_cast<double>(k) / static_cast<double>(count));
      }
      septumOffset[i] = x;
    }
    septum = frame;
  }
  for (std::size_t j = 0; j < bodyRings; ++j)
  {
    result.BodyHalves.push_back({ halves[0][j].Ids, halves[1][j].Ids });
  }
  for (int i = 0; i < 2; ++i)
  {
    for (std::size_t j = 0; j + 1 < bodyRings; ++j)
    {
      const std::vector<Triangle> strip = StitchArcs(halves[i][j], halves[i][j + 1]);
      result.Triangles.insert(result.Triangles.end(), strip.begin(), strip.end());
    }
  }

  // The septum: the chord from a to b on the last body ring.
  const vtkIdType septumA = halves[0].back().Ids.front(), septumB = halves[0].back().Ids.back();
  const std::size_t chordSegments =
    std::max<std::size_t>(1, static_cast<std::size_t>(std::lround((points[septumA] - points[septumB]).norm() / septumEdge)));
  result.Septum.push_back(septumA);
  for (std::size_t k = 1; k < chordSegments; ++k)
  {
    const double f = static_cast<double>(k) / static_cast<double>(chordSegments);
    result.Septum.push_back(addPoint((1.0 - f) * points[septumA] + f * points[septumB], bodyLength / totalLength, -1));
  }
  result.Septum.push_back(septumB);
  result.SeptumCenter = septum.Center;
  result.SeptumNormal = septum.Tangent;

  // The limbs: each a tube from its closed ring at Pi3 (outer arc, then the
  // septum back to where the arc began) along its path past Pi3, moved at
  // Pi3 to stand clear of the septum's plane and turned square to it there,
  // to the child's contour.
  for (int i = 0; i < 2; ++i)
  {
    const double r = limbRadius[i];
    const double side = i == 0 ? -1.0 : 1.0;
    const Point3 septumCentre = septum.Center + side * septumOffset[i] * septum.U;
    const Point3 x0 = side * septum.U, y0 = side * septum.V; // x0 points at the septum
    // The ring at Pi3, from the septum's middle round.
    std::vector<vtkIdType> closed = halves[i].back().Ids;
    if (i == 0)
    {
      closed.insert(closed.end(), result.Septum.rbegin() + 1, result.Septum.rend() - 1);
    }
    else
    {
      closed.insert(closed.end(), result.Septum.begin() + 1, result.Septum.end() - 1);
    }
    Ring first;
    {
      std::size_t start = 0;
      double best = 1e300;
      for (std::size_t k = 0; k < closed.size(); ++k)
      {
        const double angle = std::abs(AngleIn(points[closed[k]], septumCentre, x0, y0));
        if (angle < best)
        {
          best = angle;
          start = k;
        }
      }
      std::rotate(closed.begin(), closed.begin() + static_cast<long>(start), closed.end());
      std::vector<double> angles;
      for (vtkIdType v : closed)
      {
        angles.push_back(AngleIn(points[v], septumCentre, x0, y0));
      }
      first.Ids = closed;
      first.Angles = Unwrapped(angles);
    }
    // The limb's axis: its path past Pi3, held clear of the other limb,
    // then moved at Pi3 (by what is left: the paths' offset from the
    // septum's centre across U) and turned square to the septum there. The
    // hold leaves the child's centre where it is, so it needs the child to
    // stand a limb radius beyond the clearance; where it does not (limbs
    // nearly as wide as their children are apart, a child that leaves
    // across the septum's plane), the whole limb bends from its place at
    // the septum to its child instead, and parts at a smaller angle than
    // its path: moved out beside the septum at the path's angle, it would
    // fold in the bend back onto its child (a given path; the default Y's
    // limb then starts beside the septum itself). Where the hold leaves no free
    // stretch (short limbs), the limb is moved out whole instead (see
    // below).
    const double clear = r + LimbClearance * septumEdge;
    const Point3 outward = side * septum.U;
    const Point3 start = septum.Center + clear * outward;
    const double childClear = outward.dot(ends[i].Center - septum.Center) - clear;
    const bool hold = childClear >= r;
    Path limb;
    if (defaultY && !hold)
    {
      // The default Y's limb where the child stands too close to the
      // clearance for the hold, from its start beside the septum to the
      // child's centre: where it is long enough to turn square to the
      // septum at one end and onto the child's normal at the other over
      // four limb radii each and still run two straight between, a straight
      // line that the device follows with those turns (as a bridge's axis
      // at its contours); shorter, the cubic that leaves the septum square
      // to it and reaches the child along its normal, spreading both turns
      // over the whole limb, and the device follows that. Either way the Y
      // takes the line the device's limb can keep as its own limb: a limb
      // from the Y's branch point would leave the septum's plane a limb
      // radius inside where the device's limb must start, and the device
      // could not part at its angle (in the bend back onto the child's
      // centre it would fold).
      const Point3 target = ends[i].Center;
      const double span = (target - start).norm();
      const std::size_t steps = std::max<std::size_t>(8, static_cast<std::size_t>(std::ceil(span / sampling)));
      const bool straight = span >= 10.0 * r;
      std::vector<Point3> line;
      for (std::size_t k = 0; k <= steps; ++k)
      {
        const double u = static_cast<double>(k) / static_cast<double>(steps);
        if (straight)
        {
          line.push_back(start + u * (target - start));
          continue;
        }
        const double h00 = (1.0 + 2.0 * u) * (1.0 - u) * (1.0 - u), h10 = u * (1.0 - u) * (1.0 - u);
        const double h01 = u * u * (3.0 - 2.0 * u), h11 = u * u * (u - 1.0);
        line.push_back(h00 * start + h01 * target + span * (h10 * septum.Tangent + h11 * limbDirection[i]));
      }
      result.Paths[i] = trunk;
      result.Paths[i].insert(result.Paths[i].end(), line.begin(), line.end());
      limb = MakePath(straight ? AlignedEnds(line, start, septum.Tangent, target, limbDirection[i], r) : line);
      result.LimbFreeStretch[i] = straight ? std::array<double, 2>{ 4.0 * r, limb.Length() - 4.0 * r }
                                           : std::array<double, 2>{ limb.Length(), limb.Length() };
    }
    else
    {
      if (!hold && result.Warning.empty())
      {
        result.Warning = "Limb " + std::to_string(i + 1) +
          "'s child stands too close to the septum for the limb to follow the device centerline, so the limbs "
          "part at a smaller angle than its limbs; cut the children farther from the bifurcation, make the limbs "
          "narrower, or connect no centerline to get a default Y that the limbs follow.";
      }
      const double holdWidth = 0.5 * r;
      const Path& source = hold ? limbPath[i] : full[i];
      const double fromSeptum = ClosestPointOnPolyline(source.Points, full[i].At(septumAbscissa)).Abscissa;
      std::vector<Point3> rest = PathBetween(source.Points, fromSeptum, source.Length());
      if (hold)
      {
        rest = HeldClear(rest, septum.Center, outward, clear, holdWidth);
      }
      const std::vector<double> restArc = ArcLengths(rest);
      const double restLength = restArc.back();
      const double turnLength = std::min(4.0 * r, restLength / 2.2);
      const double bendLength = std::min(4.0 * ends[i].Radius, source.Length() / 2.2);
      limb =
        MakePath(LeaveSeptum(rest, start, septum.Tangent, hold ? turnLength : restLength / 1.1, turnLength));
      // Free from where the path stands clear of the plane between the limbs
      // (and the turn at Pi3 has faded) to where the bend onto the child's
      // circle begins; without the hold, nowhere.
      double held = hold ? 0.0 : limb.Length();
      for (std::size_t k = 0; hold && k < rest.size(); ++k)
      {
        if (outward.dot(rest[k] - septum.Center) < clear + holdWidth)
        {
          held = restArc[k];
        }
      }
      result.LimbFreeStretch[i] = { std::max(held, turnLength), std::max(held, limb.Length() - bendLength) };
      if (hold && result.LimbFreeStretch[i][1] - result.LimbFreeStretch[i][0] < 2.0 * r)
      {
        // Too short for the hold to leave the limbs a stretch at their
        // path's angle: the limb follows its path (as given, smoothed over
        // half its own radius only, so that a Y's corner at the septum stays
        // one) moved as a whole onto its place beside the septum, turned
        // there from square to the septum onto the path's direction within
        // a limb radius or so, and brought back onto the child's circle by
        // the bend at its end.
        const std::vector<Point3> sharp = AlignedEnds(SmoothedAxis(result.Paths[i], edge, r), main.Center, mainNormal,
          ends[i].Center, limbDirection[i], ends[i].Radius);
        const double from = ClosestPointOnPolyline(sharp, full[i].At(septumAbscissa)).Abscissa;
        std::vector<Point3> own = PathBetween(sharp, from, ArcLengths(sharp).back());
        {
          // The path's first limb radius straightened along its direction
          // there: a Y's corner at or just past the septum, even smoothed,
          // would otherwise turn the limb's first rings inward and then out
          // again within an edge or two.
          const Path bent = MakePath(own);
          const double reach = std::min(r, 0.5 * bent.Length());
          const Point3 joint = bent.At(reach), along = bent.TangentAt(reach);
          for (std::size_t k = 0; k < own.size() && bent.Arc[k] < reach; ++k)
          {
            own[k] = joint - (reach - bent.Arc[k]) * along;
          }
        }
        const double ownLength = ArcLengths(own).back();
        const double ownBend = std::min(4.0 * ends[i].Radius, ownLength / 2.2);
        double turned = 0.0;
        limb = MakePath(FollowFromSeptum(own, start, septum.Tangent, r, ownBend, turned));
        // The bend onto the child's circle (four of its radii) reaches back
        // into the turn: no stretch runs free of both.
        result.LimbFreeStretch[i] = { limb.Length(), limb.Length() };
      }
    }
    const double length = limb.Length();
    // The septum's edge for a ring past Pi3, the child contour's at its
    // end, the wall's between.
    auto countAt = [&](double s) {
      const double far = septumTarget + (limbTarget[i] - septumTarget) * s / length;
      const double edgeHere = std::min(
        RampedEdge(std::max(0.0, s - septumEdge), septumEdge, far), RampedEdge(length - s, endEdge[i], far));
      return std::max<std::size_t>(3, static_cast<std::size_t>(std::lround(2.0 * Pi * r / edgeHere)));
    };
    const std::vector<double> stations = RingStations(
      limb.Points, limb.Arc, [&](double) { return r; },
      [&](double s) { return 2.0 * r * std::sin(Pi / static_cast<double>(countAt(s))); }, r);
    const std::size_t segments = stations.size() - 1;
    if (segments < 2)
    {
      result.Error = "The limbs are too short for the septum's place; make BisectionPosition smaller.";
      return result;
    }
    std::vector<Ring> rings(segments + 1);
    rings[0] = first;
    Point3 x = x0, y = y0, normal = septum.Tangent;
    for (std::size_t k = 1; k <= segments; ++k)
    {
      const Point3 centre = k == segments ? ends[i].Center : limb.At(stations[k]);
      Point3 tangent = limb.TangentAt(stations[k]);
      if (k == segments)
      {
        tangent = limbDirection[i];
      }
      const Point3 carried = normal.cross(x).cross(tangent);
      x = (carried - tangent * tangent.dot(carried)).normalized();
      y = sense * tangent.cross(x);
      normal = tangent;
      if (k < segments)
      {
        const double bend = 1.0 / std::max(1e-300, AxisCurvature(limb.Points, limb.Arc, stations[k], r));
        if (r >= bend)
        {
          result.Error = "A limb's radius is larger than the bend of its axis allows; give it a smaller LimbRadius "
                         "or a straighter device centerline.";
          return result;
        }
      }
      result.LimbAxes[i].push_back(centre);
      result.LimbAbscissas[i].push_back(stations[k]);
      result.LimbRingRadii[i].push_back(r);
      if (k == segments)
      {
        rings[k] = ClosingRing(points, children[i], centre, x, y, r, result.Error);
        if (!result.Error.empty())
        {
          return result;
        }
        break;
      }
      const std::size_t count = countAt(stations[k]);
      const double progress = (bodyLength + (full[i].Length() - septumAbscissa) * stations[k] / length) / totalLength;
      for (std::size_t m = 0; m < count; ++m)
      {
        const double angle =
          2.0 * Pi * (static_cast<double>(m) + 0.5 * static_cast<double>(k % 2)) / static_cast<double>(count);
        rings[k].Ids.push_back(
          addPoint(centre + r * (std::cos(angle) * x + std::sin(angle) * y), std::min(1.0, progress), i));
        rings[k].Angles.push_back(angle);
      }
      result.LimbRings[i].push_back(rings[k].Ids);
    }
    for (std::size_t k = 0; k < segments; ++k)
    {
      const std::vector<Triangle> band = StitchRings(rings[k], rings[k + 1]);
      result.Triangles.insert(result.Triangles.end(), band.begin(), band.end());
    }
  }

  // The limbs must stand apart everywhere past the septum: each ring's
  // centre farther from the other limb's axis than their radii together.
  for (int i = 0; i < 2; ++i)
  {
    const std::vector<Point3>& other = result.LimbAxes[1 - i];
    for (std::size_t k = 0; k + 1 < result.LimbAxes[i].size(); ++k)
    {
      const double distance = ClosestPointOnPolyline(other, result.LimbAxes[i][k]).Distance;
      if (distance <= limbRadius[0] + limbRadius[1])
      {
        std::ostringstream message;
        message << "The limbs overlap beyond the septum (axes " << distance << " apart, radii " << limbRadius[0]
                << " and " << limbRadius[1]
                << "); make LimbRadius1 and LimbRadius2 smaller or move the septum towards the children with a "
                   "larger BisectionPosition.";
        result.Error = message.str();
        result.Triangles.clear();
        return result;
      }
    }
  }
  return result;
}

BisectedSurface BisectCutContours(
  const TriangleSurface& surface, const std::vector<std::vector<vtkIdType>>& contours, BisectionParameters parameters)
{
  BisectedSurface result;
  if (contours.size() != 3)
  {
    result.Error = "The surface has " + std::to_string(contours.size()) +
      " cut contours (open loops marked by the point array CutContour); bisection needs exactly three, the parent's "
      "and the two children's.";
    return result;
  }
  std::vector<LoopCircle> circles;
  for (const std::vector<vtkIdType>& contour : contours)
  {
    circles.push_back(MeasureCircle(surface.Points, contour));
  }
  const bool withPaths = parameters.Paths[0].size() >= 2 && parameters.Paths[1].size() >= 2;
  std::size_t parentIndex = 0;
  for (std::size_t c = 1; c < 3; ++c)
  {
    if (withPaths)
    {
      // The parent is where both paths meet an end.
      auto shared = [&](std::size_t k) {
        double d = 0.0;
        for (const std::vector<Point3>& path : parameters.Paths)
        {
          d = std::max(d, std::min((path.front() - circles[k].Center).norm(), (path.back() - circles[k].Center).norm()));
        }
        return d;
      };
      if (shared(c) < shared(parentIndex))
      {
        parentIndex = c;
      }
    }
    else if (circles[c].Radius > circles[parentIndex].Radius)
    {
      parentIndex = c;
    }
  }
  parameters.Parent = contours[parentIndex];
  std::vector<std::size_t> childIndex;
  for (std::size_t c = 0; c < 3; ++c)
  {
    if (c != parentIndex)
    {
      childIndex.push_back(c);
    }
  }
  if (withPaths)
  {
    // Children[i] is the one Paths[i] ends nearer to.
    auto far = [&](const std::vector<Point3>& path, std::size_t k) {
      return std::min((path.front() - circles[k].Center).norm(), (path.back() - circles[k].Center).norm());
    };
    if (far(parameters.Paths[0], childIndex[0]) + far(parameters.Paths[1], childIndex[1]) >
      far(parameters.Paths[0], childIndex[1]) + far(parameters.Paths[1], childIndex[0]))
    {
      std::swap(childIndex[0], childIndex[1]);
    }
  }
  parameters.Children = { contours[childIndex[0]], contours[childIndex[1]] };

  static_cast<TriangleSurface&>(result) = surface;
  result.MakeSourcesExplicit();
  result.CellDataFrom = result.SourceTriangle;
  result.Device = BuildBisection(result, parameters);
  if (!result.Device.Error.empty())
  {
    BisectedSurface failure;
    failure.Error = result.Device.Error;
    return failure;
  }
  AppendDevice(result, result.Region, surface.Triangles.size(), result.Device.Triangles, parameters.Parent);
  return result;
}

} // namespace vi
