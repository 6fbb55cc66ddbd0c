#include "viStrutMapping.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace vi
{

StentAxis MakeStentAxis(const std::vector<CenterlinePath>& paths, const std::vector<Point3>& regionPoints,
  const Point3& referenceNormal, int pathId)
{
  StentAxis axis;
  if (!HasDirectedPath(paths) || regionPoints.empty())
  {
    return axis;
  }
  // A few hundred vertices decide the path and the stretch: projecting
  // every vertex onto whole paths would cost more than the refinement.
  const std::size_t stride = std::max<std::size_t>(1, regionPoints.size() / 512);
  std::vector<Point3> samples;
  for (std::size_t k = 0; k < regionPoints.size(); k += stride)
  {
    samples.push_back(regionPoints[k]);
  }
  samples.push_back(regionPoints.back());
  if (pathId >= 0 && static_cast<std::size_t>(pathId) < paths.size() && paths[pathId].Points.size() >= 2)
  {
    axis.Path = static_cast<std::size_t>(pathId);
  }
  else
  {
    std::map<std::size_t, std::size_t> votes;
    for (const Point3& p : samples)
    {
      const CenterlineLocation at = ProjectOntoCenterlines(paths, p);
      if (paths[at.Path].Points.size() >= 2)
      {
        ++votes[at.Path];
      }
    }
    std::size_t best = 0;
    for (const auto& [path, count] : votes)
    {
      if (count > best)
      {
        best = count;
        axis.Path = path;
      }
    }
  }
  const std::vector<Point3>& points = paths[axis.Path].Points;
  double from = 1e300, to = -1e300, radius = 0.0;
  for (const Point3& p : samples)
  {
    const PolylineLocation at = ClosestPointOnPolyline(points, p);
    from = std::min(from, at.Abscissa);
    to = std::max(to, at.Abscissa);
    radius += at.Distance;
  }
  radius /= static_cast<double>(samples.size());
  const std::vector<double> arc = ArcLengths(points);
  const double margin = 2.0 * radius + 0.1 * (to - from);
  from = std::max(0.0, from - margin);
  to = std::min(arc.back(), to + margin);
  CenterlinePath stretch;
  stretch.Points = PathBetween(points, from, to);
  stretch.Radii.assign(stretch.Points.size(), 0.0);
  // An eighth of a radius between points: a chord's sagitta stays far
  // below a pixel on any vessel whose bends are wider than it is.
  const double spacing = radius > 0.0 ? radius / 8.0 : (to - from) / 64.0;
  axis.Points = spacing > 0.0 ? ResamplePath(stretch, spacing).Points : stretch.Points;
  axis.Frames = ParallelTransportFrames(axis.Points, referenceNormal);
  axis.Arc = ArcLengths(axis.Points);
  axis.AbscissaOffset = from;
  axis.MeanRadius = radius;
  return axis;
}

namespace
{

// Where on segment s of the axis the plane through `p` square to the
// (linearly interpolated) tangent crosses it: the root in [0, 1] of
// (p - a - t d) . ((1 - t) Ta + t Tb) = 0. Unlike the foot of the
// perpendicular on the chord, it does not slide along a bend's outer wall
// by r / R of the chord (a sawtooth in z of up to half a chord).
double NormalPlaneParameter(const StentAxis& axis, std::size_t s, const Point3& p)
{
  const Point3 q = p - axis.Points[s];
  const Point3 d = axis.Points[s + 1] - axis.Points[s];
  const Point3& ta = axis.Frames[s].Tangent;
  const Point3 dt = axis.Frames[s + 1].Tangent - ta;
  const double c0 = q.dot(ta), c1 = q.dot(dt) - d.dot(ta), c2 = -d.dot(dt);
  if (std::abs(c2) < 1e-12 * std::abs(c1))
  {
    return c1 != 0.0 ? -c0 / c1 : 0.0;
  }
  const double discriminant = c1 * c1 - 4.0 * c2 * c0;
  if (discriminant < 0.0)
  {
    return c1 != 0.0 ? -c0 / c1 : 0.0;
  }
  const double root = std::sqrt(discriminant);
  // The root nearer the linear one (the other lies beyond the bend's centre).
  const double t1 = (-c1 + root) / (2.0 * c2), t2 = (-c1 - root) / (2.0 * c2);
  const double linear = c1 != 0.0 ? -c0 / c1 : 0.5;
  return std::abs(t1 - linear) < std::abs(t2 - linear) ? t1 : t2;
}

double SquaredDistanceToSegment(const StentAxis& axis, std::size_t s, const Point3& p)
{
  const Point3 d = axis.Points[s + 1] - axis.Points[s];
  const double length2 = d.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - axis.Points[s]).dot(d) / length2, 0.0, 1.0) : 0.0;
  return (p - axis.Points[s] - t * d).squaredNorm();
}

} // namespace

WallCoordinates LocateOnAxis(const StentAxis& axis, const Point3& p, long long near)
{
  WallCoordinates result;
  const std::size_t last = axis.Points.size() - 2;
  std::size_t s = 0;
  if (near < 0)
  {
    s = std::min(ClosestPointOnPolyline(axis.Points, p).Segment, last);
  }
  else
  {
    s = std::min(static_cast<std::size_t>(near), last);
    double best = SquaredDistanceToSegment(axis, s, p);
    for (bool moved = true; moved;)
    {
      moved = false;
      for (const std::size_t next : { s - 1, s + 1 })
      {
        if (next <= last && (next != s - 1 || s > 0))
        {
          const double distance = SquaredDistanceToSegment(axis, next, p);
          if (distance < best)
          {
            best = distance;
            s = next;
            moved = true;
            break;
          }
        }
      }
    }
  }
  double t = NormalPlaneParameter(axis, s, p);
  for (int move = 0; move < 4 && (t < 0.0 || t > 1.0); ++move)
  {
    if (t < 0.0 && s > 0)
    {
      --s;
    }
    else if (t > 1.0 && s + 2 < axis.Points.size())
    {
      ++s;
    }
    else
    {
      break;
    }
    t = NormalPlaneParameter(axis, s, p);
  }
  t = std::clamp(t, 0.0, 1.0);
  result.Segment = s;
  const Point3 d = axis.Points[s + 1] - axis.Points[s];
  result.AxisPoint = axis.Points[s] + t * d;
  result.Radius = (p - result.AxisPoint).norm();
  result.Abscissa = axis.AbscissaOffset + axis.Arc[s] + t * d.norm();
  const std::size_t e = s + 1;
  const Point3 tangent = ((1.0 - t) * axis.Frames[s].Tangent + t * axis.Frames[e].Tangent).normalized();
  Point3 normal = (1.0 - t) * axis.Frames[s].Normal + t * axis.Frames[e].Normal;
  normal = (normal - normal.dot(tangent) * tangent).normalized();
  const Point3 binormal = tangent.cross(normal);
  const Point3 offset = p - result.AxisPoint;
  double phi = std::atan2(offset.dot(binormal), offset.dot(normal));
  if (phi < 0.0)
  {
    phi += 2.0 * Pi;
  }
  result.Phi = phi >= 2.0 * Pi ? 0.0 : phi;
  return result;
}

Eigen::Vector2d StrutMapping::PatternPoint(const WallCoordinates& at) const
{
  double turn = (at.Phi + this->Phase) / (2.0 * Pi);
  turn -= std::floor(turn);
  const double along = this->Length > 0.0 ? (at.Abscissa - this->Start) / this->Length : 0.0;
  return { turn * this->RepeatsAround * this->Width, along * this->RepeatsAlong * this->Height };
}

double StrutMapping::PixelSize() const
{
  const double around = 2.0 * Pi * this->Axis.MeanRadius / (this->RepeatsAround * this->Width);
  const double along = this->Length / (this->RepeatsAlong * this->Height);
  return std::min(around, along);
}

} // namespace vi
