#include "viBridgeTube.h"

#include "viConventions.h"
#include "viCenterlineGeometry.h"

#include "viRingStitch.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

namespace vi
{

LoopCircle MeasureCircle(const std::vector<Point3>& points, const std::vector<vtkIdType>& loop)
{
  LoopCircle circle;
  for (vtkIdType v : loop)
  {
    circle.Center += points[v];
  }
  circle.Center /= static_cast<double>(loop.size());
  Point3 newell = Point3::Zero();
  for (std::size_t k = 0; k < loop.size(); ++k)
  {
    newell += (points[loop[k]] - circle.Center).cross(points[loop[(k + 1) % loop.size()]] - circle.Center);
  }
  circle.Normal = newell.normalized();
  for (vtkIdType v : loop)
  {
    circle.Radius += (points[v] - circle.Center).norm();
  }
  circle.Radius /= static_cast<double>(loop.size());
  // A circle to the precision the morph leaves it at.
  circle.IsCircle = true;
  for (vtkIdType v : loop)
  {
    const Point3 d = points[v] - circle.Center;
    circle.IsCircle = circle.IsCircle && std::abs(d.norm() - circle.Radius) <= 1e-9 * circle.Radius &&
      std::abs(d.dot(circle.Normal)) <= 1e-9 * circle.Radius;
  }
  return circle;
}

void Redistribute(std::vector<Point3>& points, const std::vector<Triangle>& triangles,
  const std::vector<vtkIdType>& loop, const LoopCircle& circle)
{
  // placeAt(k, f): vertex k moved the fraction f of the way from where it
  // is to its even place, along the circle or along the polygon.
  const std::size_t n = loop.size();
  std::function<Point3(std::size_t, double)> placeAt;
  std::vector<Point3> polygon;
  std::vector<double> arc;
  Point3 ex = Point3::Zero(), ey = Point3::Zero();
  if (circle.IsCircle)
  {
    ex = points[loop[0]] - circle.Center;
    ex = (ex - circle.Normal * circle.Normal.dot(ex)).normalized();
    ey = circle.Normal.cross(ex);
    placeAt = [&](std::size_t k, double fraction) {
      const double target = 2.0 * Pi * static_cast<double>(k) / static_cast<double>(n);
      const double now = AngleIn(polygon[k], circle.Center, ex, ey);
      const double turn = std::remainder(target - now, 2.0 * Pi);
      const double angle = fraction == 1.0 ? target : now + fraction * turn;
      return Point3(circle.Center + circle.Radius * (std::cos(angle) * ex + std::sin(angle) * ey));
    };
  }
  else
  {
    placeAt = [&](std::size_t k, double fraction) {
      const double target = arc.back() * static_cast<double>(k) / static_cast<double>(n);
      return LocateAbscissa(polygon, arc, arc[k] + fraction * (target - arc[k])).Point;
    };
  }
  for (vtkIdType v : loop)
  {
    polygon.push_back(points[v]);
  }
  polygon.push_back(points[loop[0]]);
  arc = ArcLengths(polygon);

  // A vertex slides along the contour only as far as its wall triangles
  // keep facing the way they did: on an uneven cut (a plane section of a
  // segmentation puts vertices a hair apart, then an edge apart) the full
  // slide can carry it past the wall triangle beyond, folding the wall.
  std::vector<int> slot(points.size(), -1);
  for (std::size_t k = 0; k < n; ++k)
  {
    slot[loop[k]] = static_cast<int>(k);
  }
  std::vector<std::vector<std::size_t>> around(n);
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    for (vtkIdType v : triangles[t])
    {
      if (v < static_cast<vtkIdType>(slot.size()) && slot[v] >= 0)
      {
        around[slot[v]].push_back(t);
      }
    }
  }
  auto normalOf = [&](const Triangle& t) {
    return Point3((points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]]));
  };
  std::vector<std::vector<Point3>> facing(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    for (std::size_t t : around[k])
    {
      facing[k].push_back(normalOf(triangles[t]));
    }
  }
  constexpr double LeastFacing = 0.0; // cosine of the largest turn a wall triangle may take
  for (std::size_t k = circle.IsCircle ? 0 : 1; k < n; ++k)
  {
    const Point3 start = points[loop[k]];
    for (double fraction = 1.0; fraction > 0.1; fraction *= 0.5)
    {
      points[loop[k]] = placeAt(k, fraction);
      bool keepsFacing = true;
      for (std::size_t j = 0; j < around[k].size() && keepsFacing; ++j)
      {
        const Point3 now = normalOf(triangles[around[k][j]]);
        keepsFacing = now.dot(facing[k][j]) > LeastFacing * now.norm() * facing[k][j].norm();
      }
      if (keepsFacing)
      {
        break;
      }
      points[loop[k]] = start;
    }
  }
}

double AngleIn(const Point3& p, const Point3& c, const Point3& x, const Point3& y)
{
  const Point3 d = p - c;
  return std::atan2(d.dot(y), d.dot(x));
}

std::vector<double> Unwrapped(std::vector<double> angles)
{
  for (std::size_t k = 1; k < angles.size(); ++k)
  {
    while (angles[k] <= angles[k - 1])
    {
      angles[k] += 2.0 * Pi;
    }
  }
  return angles;
}

std::vector<Point3> SmoothedAxis(const std::vector<Point3>& axis, double edge, double radius)
{
  // The smoothing is diffusion: a pass at spacing h spreads by variance
  // h^2 / 2, so (radius / edge)^2 passes at half an edge spread over a
  // length that does not depend on the edge. A fine mesh (small edge)
  // would pay for it in points times passes; the same spread is reached at
  // a spacing of radius / 40, and far fewer passes, wherever that spacing
  // is coarser than half an edge.
  const double halfEdge = 0.5 * edge;
  const double scale = radius / edge; // half the radius, in half edges
  const double spread = std::clamp(scale * scale, 40.0, 4000.0) * halfEdge * halfEdge / 2.0;
  const double spacing = std::max(halfEdge, radius / 40.0);
  const int passes = std::max(1, static_cast<int>(std::lround(2.0 * spread / (spacing * spacing))));
  CenterlinePath path;
  path.Points = axis;
  path.Radii.assign(axis.size(), 0.0);
  std::vector<Point3> points = ResamplePath(path, spacing).Points;
  std::vector<Point3> next = points;
  for (int iteration = 0; iteration < passes; ++iteration)
  {
    for (std::size_t k = 1; k + 1 < points.size(); ++k)
    {
      next[k] = 0.5 * points[k] + 0.25 * (points[k - 1] + points[k + 1]);
    }
    points.swap(next);
  }
  return points;
}

std::vector<Point3> AlignedEnds(const std::vector<Point3>& path, const Point3& firstCenter, Point3 firstNormal,
  const Point3& secondCenter, Point3 secondNormal, double radius)
{
  std::vector<Point3> axis = path;
  const std::vector<double> arc = ArcLengths(axis);
  const double length = arc.back();
  const double blend = std::min(4.0 * radius, length / 2.2);
  const double probe = std::min(0.5 * radius, 0.2 * length);
  const Point3 startTangent = (LocateAbscissa(axis, arc, probe).Point - axis.front()).normalized();
  const Point3 endTangent = (axis.back() - LocateAbscissa(axis, arc, length - probe).Point).normalized();
  if (startTangent.dot(firstNormal) < 0.0)
  {
    firstNormal = -firstNormal;
  }
  if (endTangent.dot(secondNormal) < 0.0)
  {
    secondNormal = -secondNormal;
  }
  // shift(t): 1 at t = 0, flat there and at t = blend (smootherstep);
  // turn(t) = t (1 - t/blend)^3: slope 1 at t = 0, none at blend.
  auto shift = [&](double t) {
    const double u = std::min(1.0, t / blend);
    return 1.0 - u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
  };
  auto turn = [&](double t) {
    const double u = std::min(1.0, t / blend);
    return t * (1.0 - u) * (1.0 - u) * (1.0 - u);
  };
  const Point3 startOffset = firstCenter - axis.front(), endOffset = secondCenter - axis.back();
  for (std::size_t k = 0; k < axis.size(); ++k)
  {
    const double s = arc[k], t = length - s;
    axis[k] += shift(s) * startOffset + turn(s) * (firstNormal - startTangent);
    axis[k] += shift(t) * endOffset - turn(t) * (secondNormal - endTangent);
  }
  axis.front() = firstCenter;
  axis.back() = secondCenter;
  return axis;
}

double AxisCurvature(const std::vector<Point3>& axis, const std::vector<double>& arc, double s, double reach)
{
  const double length = arc.back();
  s = std::clamp(s, std::min(reach, 0.5 * length), std::max(length - reach, 0.5 * length));
  const Point3 a = LocateAbscissa(axis, arc, std::max(0.0, s - reach)).Point;
  const Point3 b = LocateAbscissa(axis, arc, s).Point;
  const Point3 c = LocateAbscissa(axis, arc, std::min(length, s + reach)).Point;
  const double product = (b - a).norm() * (c - b).norm() * (c - a).norm();
  return product > 0.0 ? 2.0 * (b - a).cross(c - a).norm() / product : 0.0;
}

std::vector<double> RingStations(const std::vector<Point3>& axis, const std::vector<double>& arc,
  const std::function<double(double)>& radiusAt, const std::function<double(double)>& ringEdgeAt, double reach)
{
  const double length = arc.back();
  const std::vector<Point3> tangents = Tangents(axis);
  auto tangentAt = [&](double s) { return InterpolatedTangent(tangents, LocateAbscissa(axis, arc, s)); };
  // Rings one ring edge apart on a straight tube (with every other ring
  // turned by half a step, near equilateral triangles): the edge of the
  // ring where they are, since contours of unlike vertex counts give the
  // ends unlike edges, and one spacing for both would stretch the triangles
  // at the finer end. Where the axis bends, rings crowd on the inside by
  // 1 - r k and spread on the outside by 1 + r k; the spacing grows by
  // 1 / sqrt(1 - (r k)^2), so that both sides stay equally far from the
  // edge length, in ratio, but never so far that the outside opens beyond
  // 1.8 ring edges (its stitched edges would pass twice the ring's, from
  // r k = 0.55 on). The bend is the larger of the one over a radius and
  // the turn over the step itself: near the ends, where the axis is bent
  // onto the contours' normals, it turns more sharply than a radius-wide
  // measure sees.
  std::vector<double> stations{ 0.0 };
  while (stations.back() < length)
  {
    const double s = stations.back();
    const double ringEdge = ringEdgeAt(s);
    double step = ringEdge;
    for (int iteration = 0; iteration < 3; ++iteration)
    {
      const double turn = std::acos(std::clamp(tangentAt(s).dot(tangentAt(std::min(length, s + step))), -1.0, 1.0));
      const double crowding = std::min(0.8, radiusAt(s) * std::max(AxisCurvature(axis, arc, s, reach), turn / step));
      step = ringEdge * std::min(1.0 / std::sqrt(1.0 - crowding * crowding), 1.8 / (1.0 + crowding));
    }
    stations.push_back(s + step);
  }
  const double overshoot = stations.back() - length, lastStep = stations.back() - stations[stations.size() - 2];
  if (overshoot > 0.5 * lastStep && stations.size() > 2)
  {
    stations.pop_back();
  }
  const double scale = length / stations.back();
  for (double& station : stations)
  {
    station *= scale;
  }
  return stations;
}

Ring ClosingRing(const std::vector<Point3>& points, const std::vector<vtkIdType>& contour, const Point3& center,
  const Point3& x, const Point3& y, double radius, std::string& error)
{
  Ring ring;
  const std::size_t n = contour.size();
  const Point3 reference = center + radius * x;
  std::size_t start = 0;
  for (std::size_t k = 1; k < n; ++k)
  {
    if ((points[contour[k]] - reference).squaredNorm() < (points[contour[start]] - reference).squaredNorm())
    {
      start = k;
    }
  }
  // Angles must increase against the contour's order, for the band to meet
  // the surface beyond it with a consistent orientation.
  const double next = AngleIn(points[contour[(start + 1) % n]], center, x, y);
  const double previous = AngleIn(points[contour[(start + n - 1) % n]], center, x, y);
  if (next > previous)
  {
    error = "The two sides of the cut are oriented inconsistently (their triangles face opposite ways); "
            "orient the surface consistently first, for example with vtkPolyDataNormals.";
    return ring;
  }
  std::vector<double> angles;
  for (std::size_t k = 0; k < n; ++k)
  {
    const vtkIdType v = contour[(start + n - k) % n];
    ring.Ids.push_back(v);
    angles.push_back(AngleIn(points[v], center, x, y));
  }
  ring.Angles = Unwrapped(angles);
  while (ring.Angles.front() > Pi)
  {
    for (double& a : ring.Angles)
    {
      a -= 2.0 * Pi;
    }
  }
  return ring;
}

BridgeResult BuildBridgeTube(TriangleSurface& surface, const BridgeParameters& parameters)
{
  BridgeResult result;
  std::vector<Point3>& points = surface.Points;
  if (parameters.First.size() < 3 || parameters.Second.size() < 3)
  {
    result.Error = "A contour to bridge has fewer than three vertices; cut the vessel where it is open all round.";
    return result;
  }
  LoopCircle first = MeasureCircle(points, parameters.First);
  LoopCircle second = MeasureCircle(points, parameters.Second);
  auto adopt = [&](LoopCircle& circle, const Point3& center, const Point3& normal, double radius) {
    if (normal.norm() > 0.0 && radius > 0.0)
    {
      circle.Center = center;
      circle.Normal = circle.Normal.dot(normal) >= 0.0 ? Point3(normal.normalized()) : Point3(-normal.normalized());
      circle.Radius = radius;
      circle.IsCircle = true;
    }
  };
  adopt(first, parameters.FirstCenter, parameters.FirstNormal, parameters.FirstRadius);
  adopt(second, parameters.SecondCenter, parameters.SecondNormal, parameters.SecondRadius);
  const double r0 = parameters.FirstRadius > 0.0 ? parameters.FirstRadius : first.Radius;
  const double r1 = parameters.SecondRadius > 0.0 ? parameters.SecondRadius : second.Radius;
  Redistribute(points, surface.Triangles, parameters.First, first);
  Redistribute(points, surface.Triangles, parameters.Second, second);
  const double n0 = static_cast<double>(parameters.First.size()), n1 = static_cast<double>(parameters.Second.size());
  // Chord of the evenly spaced contours: the edge length the tube matches.
  const double edge = 0.5 * (2.0 * first.Radius * std::sin(Pi / n0) + 2.0 * second.Radius * std::sin(Pi / n1));

  // The axis, from centre to centre.
  if (!((second.Center - first.Center).norm() > 0.0))
  {
    result.Error = "The two contours have the same centroid; bridge two separate cuts.";
    return result;
  }
  std::vector<Point3> axis = parameters.Axis.size() >= 2 ? parameters.Axis
                                                          : std::vector<Point3>{ first.Center, second.Center };
  axis = AlignedEnds(SmoothedAxis(axis, edge, std::max(r0, r1)), first.Center, first.Normal, second.Center, second.Normal,
    std::max(first.Radius, second.Radius));
  const std::vector<double> arc = ArcLengths(axis);
  const double length = arc.back();
  const double reach = std::max(r0, r1);
  auto curvature = [&](double s) { return AxisCurvature(axis, arc, s, reach); };
  auto radiusAt = [&](double s) { return r0 + (r1 - r0) * s / length; };
  const std::vector<Point3> tangents = Tangents(axis);
  auto tangentAt = [&](double s) { return InterpolatedTangent(tangents, LocateAbscissa(axis, arc, s)); };
  // Vertices per ring, linear from one contour's count to the other's.
  auto countAt = [&](double s) {
    return std::max<std::size_t>(3, static_cast<std::size_t>(std::lround(n0 + (n1 - n0) * s / length)));
  };

  const std::vector<double> stations = RingStations(
    axis, arc, radiusAt, [&](double s) { return 2.0 * radiusAt(s) * std::sin(Pi / static_cast<double>(countAt(s))); },
    reach);
  const std::size_t segments = stations.size() - 1;
  std::vector<Point3> centers(segments + 1);
  for (std::size_t i = 0; i <= segments; ++i)
  {
    centers[i] = LocateAbscissa(axis, arc, stations[i]).Point;
  }
  centers.front() = first.Center;
  centers.back() = second.Center;
  // Each ring square to the axis where it is; the end rings are the
  // contours, in their own planes (the axis leaves and meets them square).
  std::vector<Point3> normals(segments + 1);
  for (std::size_t i = 0; i <= segments; ++i)
  {
    normals[i] = tangentAt(stations[i]);
  }
  normals.front() = first.Normal.dot(normals.front()) >= 0.0 ? first.Normal : Point3(-first.Normal);
  normals.back() = second.Normal.dot(normals.back()) >= 0.0 ? second.Normal : Point3(-second.Normal);
  result.Axis = centers;
  result.Radii.resize(segments + 1);
  for (std::size_t i = 0; i <= segments; ++i)
  {
    result.Radii[i] = radiusAt(stations[i]);
    const double bend = 1.0 / std::max(1e-300, curvature(stations[i]));
    if (result.Radii[i] >= bend)
    {
      std::ostringstream message;
      message << "The device radius " << result.Radii[i] << " is larger than the bend of its axis allows (radius of "
              << "curvature " << bend << "); the tube would cut into itself: use a smaller radius or straighten the "
              << "path.";
      result.Error = message.str();
      return result;
    }
  }

  // Frames: x carried from ring to ring by the paper's formula, y turning
  // the way the first contour runs.
  std::vector<Point3> xs(segments + 1), ys(segments + 1);
  const Point3 towards = points[parameters.First[0]] - centers[0];
  xs[0] = (towards - normals[0] * normals[0].dot(towards)).normalized();
  double sense = 1.0;
  if (AngleIn(points[parameters.First[1]], centers[0], xs[0], normals[0].cross(xs[0])) < 0.0)
  {
    sense = -1.0;
  }
  ys[0] = sense * normals[0].cross(xs[0]);
  for (std::size_t i = 1; i <= segments; ++i)
  {
    const Point3 carried = normals[i - 1].cross(xs[i - 1]).cross(normals[i]);
    xs[i] = (carried - normals[i] * normals[i].dot(carried)).normalized();
    ys[i] = sense * normals[i].cross(xs[i]);
  }

  // First and last rings are the contours.
  std::vector<Ring> rings(segments + 1);
  {
    std::vector<double> angles;
    for (vtkIdType v : parameters.First)
    {
      angles.push_back(AngleIn(points[v], centers[0], xs[0], ys[0]));
    }
    rings[0].Ids = parameters.First;
    rings[0].Angles = Unwrapped(angles);
  }
  rings[segments] = ClosingRing(points, parameters.Second, centers[segments], xs[segments], ys[segments], r1,
    result.Error);
  if (!result.Error.empty())
  {
    return result;
  }

  // Rings between, each vertex interpolating the contour vertices nearest
  // to its angle at both ends. The contours are evenly spaced by now, so the
  // nearest is found from the angle directly.
  auto nearestByAngle = [&](const Ring& ring, double angle) {
    const double n = static_cast<double>(ring.Ids.size());
    const long k = std::lround((angle - ring.Angles[0]) * n / (2.0 * Pi));
    const long count = static_cast<long>(ring.Ids.size());
    return ring.Ids[static_cast<std::size_t>(((k % count) + count) % count)];
  };
  for (std::size_t i = 1; i < segments; ++i)
  {
    const double t = stations[i] / length;
    const std::size_t count = countAt(stations[i]);
    for (std::size_t j = 0; j < count; ++j)
    {
      // Every other ring turned by half a step, so that stitched triangles
      // are isosceles (near equilateral) instead of right-angled.
      const double angle =
        2.0 * Pi * (static_cast<double>(j) + 0.5 * static_cast<double>(i % 2)) / static_cast<double>(count);
      const vtkIdType id = static_cast<vtkIdType>(points.size());
      points.push_back(centers[i] + result.Radii[i] * (std::cos(angle) * xs[i] + std::sin(angle) * ys[i]));
      InsertedPoint origin;
      origin.From = { nearestByAngle(rings[0], angle), nearestByAngle(rings[segments], angle) };
      origin.Weights = { 1.0 - t, t };
      surface.Inserted.push_back(origin);
      rings[i].Ids.push_back(id);
      rings[i].Angles.push_back(angle);
      result.NewPoints.push_back(id);
      result.NewPointRings.push_back(i);
    }
  }

  for (std::size_t i = 0; i < segments; ++i)
  {
    const std::vector<Triangle> band = StitchRings(rings[i], rings[i + 1]);
    result.Triangles.insert(result.Triangles.end(), band.begin(), band.end());
  }
  result.Rings = segments + 1;
  return result;
}

BridgedSurface BridgeCutContours(const TriangleSurface& surface, BridgeParameters parameters)
{
  BridgedSurface result;
  if (parameters.Axis.size() >= 2)
  {
    Point3 firstCenter = Point3::Zero();
    for (vtkIdType v : parameters.First)
    {
      firstCenter += surface.Points[v];
    }
    firstCenter /= static_cast<double>(parameters.First.size());
    if ((parameters.Axis.back() - firstCenter).norm() < (parameters.Axis.front() - firstCenter).norm())
    {
      std::reverse(parameters.Axis.begin(), parameters.Axis.end());
    }
  }
  static_cast<TriangleSurface&>(result) = surface;
  result.MakeSourcesExplicit();
  result.CellDataFrom = result.SourceTriangle;
  result.Tube = BuildBridgeTube(result, parameters);
  if (!result.Tube.Error.empty())
  {
    BridgedSurface failure;
    failure.Error = result.Tube.Error;
    return failure;
  }
  AppendDevice(result, result.Region, surface.Triangles.size(), result.Tube.Triangles, parameters.First);
  return result;
}

void AppendDevice(TriangleSurface& surface, std::vector<unsigned char>& region, std::size_t inputTriangles,
  const std::vector<Triangle>& device, const std::vector<vtkIdType>& contour)
{
  vtkIdType wall = 0;
  for (std::size_t t = 0; t < inputTriangles; ++t)
  {
    if (std::find(contour.begin(), contour.end(), surface.Triangles[t][0]) != contour.end())
    {
      wall = static_cast<vtkIdType>(t);
      break;
    }
  }
  region.assign(inputTriangles, RegionValue(Region::Untouched));
  for (const Triangle& tri : device)
  {
    surface.Triangles.push_back(tri);
    surface.SourceTriangle.push_back(-1);
    surface.CellDataFrom.push_back(wall);
    region.push_back(RegionValue(Region::Device));
  }
}

ClosedEnd AddClosedEnd(TriangleSurface& surface, const Point3& center, const Point3& normal, double radius,
  std::size_t count, bool clockwise, vtkIdType dataFrom)
{
  ClosedEnd end;
  const Point3 n = normal.normalized();
  const Point3 helper = std::abs(n.x()) < 0.9 ? Point3::UnitX() : Point3::UnitY();
  const Point3 x = (helper - n * n.dot(helper)).normalized();
  const Point3 y = (clockwise ? -1.0 : 1.0) * n.cross(x);
  auto add = [&](const Point3& p) {
    surface.Points.push_back(p);
    InsertedPoint origin;
    origin.From = { dataFrom };
    origin.Weights = { 1.0 };
    surface.Inserted.push_back(origin);
    return static_cast<vtkIdType>(surface.Points.size() - 1);
  };
  for (std::size_t k = 0; k < count; ++k)
  {
    const double angle = 2.0 * Pi * static_cast<double>(k) / static_cast<double>(count);
    end.Ring.push_back(add(center + radius * (std::cos(angle) * x + std::sin(angle) * y)));
  }
  const vtkIdType middle = add(center);
  for (std::size_t k = 0; k < count; ++k)
  {
    end.Disc.push_back({ end.Ring[k], end.Ring[(k + 1) % count], middle });
  }
  return end;
}

} // namespace vi
