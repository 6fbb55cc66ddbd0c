#include "viCenterlineGeometry.h"
#include "viConventions.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace vi
{

std::vector<double> ArcLengths(const std::vector<Point3>& points)
{
  std::vector<double> s(points.size(), 0.0);
  for (std::size_t i = 1; i < points.size(); ++i)
  {
    s[i] = s[i - 1] + (points[i] - points[i - 1]).norm();
  }
  return s;
}

PolylineLocation ClosestPointOnSegment(const std::vector<Point3>& points, std::size_t segment, const Point3& query)
{
  const Point3 d = points[segment + 1] - points[segment];
  const double length2 = d.squaredNorm();
  PolylineLocation at;
  at.Segment = segment;
  at.T = length2 > 0.0 ? std::clamp((query - points[segment]).dot(d) / length2, 0.0, 1.0) : 0.0;
  at.Point = points[segment] + at.T * d;
  at.Distance = (query - at.Point).norm();
  return at;
}

PolylineLocation ClosestPointOnPolyline(const std::vector<Point3>& points, const Point3& query, double tie)
{
  PolylineLocation best;
  best.Point = points.front();
  best.Distance = (query - points.front()).norm();
  double abscissa = 0.0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i)
  {
    const PolylineLocation at = ClosestPointOnSegment(points, i, query);
    const double length = (points[i + 1] - points[i]).norm();
    if (i == 0 ? at.Distance < best.Distance : at.Distance < best.Distance - tie)
    {
      best = at;
      best.Abscissa = abscissa + at.T * length;
    }
    abscissa += length;
  }
  return best;
}

PolylineLocation LocateAbscissa(
  const std::vector<Point3>& points, const std::vector<double>& arcLengths, double abscissa)
{
  PolylineLocation location;
  if (points.size() < 2)
  {
    location.Point = points.front();
    return location;
  }
  abscissa = std::clamp(abscissa, 0.0, arcLengths.back());
  auto it = std::upper_bound(arcLengths.begin(), arcLengths.end(), abscissa);
  std::size_t i = it == arcLengths.begin() ? 0 : static_cast<std::size_t>(it - arcLengths.begin()) - 1;
  i = std::min(i, points.size() - 2);
  const double length = arcLengths[i + 1] - arcLengths[i];
  location.Segment = i;
  location.T = length > 0.0 ? std::clamp((abscissa - arcLengths[i]) / length, 0.0, 1.0) : 0.0;
  location.Point = points[i] + location.T * (points[i + 1] - points[i]);
  location.Abscissa = abscissa;
  return location;
}

double InterpolateAt(const std::vector<double>& values, const PolylineLocation& location)
{
  if (values.empty())
  {
    return 0.0;
  }
  const std::size_t i = std::min(location.Segment, values.size() - 1);
  const std::size_t j = std::min(location.Segment + 1, values.size() - 1);
  return (1.0 - location.T) * values[i] + location.T * values[j];
}

std::vector<Point3> Tangents(const std::vector<Point3>& points)
{
  const std::size_t n = points.size();
  std::vector<Point3> tangents(n, Point3::UnitZ());
  for (std::size_t i = 0; i < n; ++i)
  {
    // Widen the stencil until it spans a non-zero chord.
    for (std::size_t w = 1; w < n; ++w)
    {
      const std::size_t a = i >= w ? i - w : 0;
      const std::size_t b = std::min(i + w, n - 1);
      const Point3 chord = points[b] - points[a];
      if (chord.norm() > 0.0)
      {
        tangents[i] = chord.normalized();
        break;
      }
    }
  }
  return tangents;
}

std::vector<Frame> ParallelTransportFrames(const std::vector<Point3>& points, const Point3& initialNormal)
{
  const std::vector<Point3> tangents = Tangents(points);
  std::vector<Frame> frames(points.size());
  if (points.empty())
  {
    return frames;
  }
  Point3 normal = initialNormal - initialNormal.dot(tangents[0]) * tangents[0];
  if (normal.norm() < 1e-12)
  {
    // Any direction perpendicular to the tangent: cross with the axis that
    // is least aligned with it.
    Eigen::Index axis = 0;
    tangents[0].cwiseAbs().minCoeff(&axis);
    normal = tangents[0].cross(Point3::Unit(axis));
  }
  normal.normalize();
  frames[0] = { tangents[0], normal, tangents[0].cross(normal) };
  for (std::size_t i = 0; i + 1 < points.size(); ++i)
  {
    // Wang, Juettler, Zheng, Liu (2008): reflect across the bisector plane
    // of the chord, then across that of the tangents.
    Point3 r = frames[i].Normal;
    Point3 t = frames[i].Tangent;
    const Point3 v1 = points[i + 1] - points[i];
    const double c1 = v1.squaredNorm();
    if (c1 > 0.0)
    {
      r -= (2.0 / c1) * v1.dot(r) * v1;
      t -= (2.0 / c1) * v1.dot(t) * v1;
    }
    const Point3 v2 = tangents[i + 1] - t;
    const double c2 = v2.squaredNorm();
    if (c2 > 0.0)
    {
      r -= (2.0 / c2) * v2.dot(r) * v2;
    }
    // Remove round-off drift from orthogonality.
    r -= r.dot(tangents[i + 1]) * tangents[i + 1];
    r.normalize();
    frames[i + 1] = { tangents[i + 1], r, tangents[i + 1].cross(r) };
  }
  return frames;
}

CenterlinePath ResamplePath(const CenterlinePath& path, double spacing)
{
  CenterlinePath result;
  if (path.Points.size() < 2 || !(spacing > 0.0))
  {
    return path;
  }
  const std::vector<double> s = ArcLengths(path.Points);
  const double total = s.back();
  const std::size_t segments = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(total / spacing - 1e-9)));
  const bool hasRadii = path.Radii.size() == path.Points.size();
  for (std::size_t k = 0; k <= segments; ++k)
  {
    if (k == segments)
    {
      result.Points.push_back(path.Points.back());
      result.Radii.push_back(hasRadii ? path.Radii.back() : 0.0);
      break;
    }
    const PolylineLocation at = LocateAbscissa(path.Points, s, total * k / segments);
    result.Points.push_back(k == 0 ? path.Points.front() : at.Point);
    result.Radii.push_back(hasRadii ? InterpolateAt(path.Radii, at) : 0.0);
  }
  return result;
}

std::vector<CenterlinePath> ReadCenterlinePaths(vtkPolyData* centerlines)
{
  std::vector<CenterlinePath> paths;
  if (!centerlines || !centerlines->GetLines())
  {
    return paths;
  }
  vtkDataArray* radius = centerlines->GetPointData()->GetArray(MaximumInscribedSphereRadiusArray);
  vtkCellArray* lines = centerlines->GetLines();
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  for (lines->InitTraversal(); lines->GetNextCell(npts, pts);)
  {
    CenterlinePath path;
    for (vtkIdType i = 0; i < npts; ++i)
    {
      Point3 p;
      centerlines->GetPoint(pts[i], p.data());
      path.Points.push_back(p);
      path.Radii.push_back(radius ? radius->GetComponent(pts[i], 0) : 0.0);
    }
    if (!path.Points.empty())
    {
      paths.push_back(std::move(path));
    }
  }
  return paths;
}

vtkSmartPointer<vtkPolyData> MakeCenterlinePolyData(const std::vector<CenterlinePath>& paths)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  auto radius = vtkSmartPointer<vtkDoubleArray>::New();
  radius->SetName(MaximumInscribedSphereRadiusArray);
  auto abscissa = vtkSmartPointer<vtkDoubleArray>::New();
  abscissa->SetName(AbscissaArray);
  auto ids = vtkSmartPointer<vtkIntArray>::New();
  ids->SetName(CenterlineIdsArray);
  for (std::size_t p = 0; p < paths.size(); ++p)
  {
    const CenterlinePath& path = paths[p];
    const std::vector<double> s = ArcLengths(path.Points);
    lines->InsertNextCell(static_cast<vtkIdType>(path.Points.size()));
    for (std::size_t i = 0; i < path.Points.size(); ++i)
    {
      lines->InsertCellPoint(points->InsertNextPoint(path.Points[i].data()));
      radius->InsertNextValue(i < path.Radii.size() ? path.Radii[i] : 0.0);
      abscissa->InsertNextValue(s[i]);
    }
    ids->InsertNextValue(static_cast<int>(p));
  }
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->SetPoints(points);
  output->SetLines(lines);
  output->GetPointData()->AddArray(radius);
  output->GetPointData()->AddArray(abscissa);
  output->GetCellData()->AddArray(ids);
  return output;
}

CenterlineLocation ProjectOntoCenterlines(const std::vector<CenterlinePath>& paths, const Point3& query)
{
  CenterlineLocation best;
  best.Location.Distance = std::numeric_limits<double>::infinity();
  for (std::size_t p = 0; p < paths.size(); ++p)
  {
    if (paths[p].Points.empty())
    {
      continue;
    }
    const PolylineLocation at = ClosestPointOnPolyline(paths[p].Points, query);
    if (at.Distance < best.Location.Distance)
    {
      best.Path = p;
      best.Location = at;
    }
  }
  return best;
}

Point3 TangentAt(const std::vector<Point3>& points, const PolylineLocation& location)
{
  return InterpolatedTangent(Tangents(points), location);
}

Point3 InterpolatedTangent(const std::vector<Point3>& tangents, const PolylineLocation& location)
{
  const std::size_t next = std::min(location.Segment + 1, tangents.size() - 1);
  return ((1.0 - location.T) * tangents[location.Segment] + location.T * tangents[next]).normalized();
}

bool HasDirectedPath(const std::vector<CenterlinePath>& paths)
{
  return std::any_of(
    paths.begin(), paths.end(), [](const CenterlinePath& path) { return path.Points.size() >= 2; });
}

std::vector<Point3> PathBetween(const std::vector<Point3>& points, double from, double to)
{
  const std::vector<double> arc = ArcLengths(points);
  std::vector<Point3> line{ LocateAbscissa(points, arc, from).Point };
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    if (arc[k] > from && arc[k] < to)
    {
      line.push_back(points[k]);
    }
  }
  // At the path's end, its own last point (interpolation could round it).
  line.push_back(to >= arc.back() ? points.back() : LocateAbscissa(points, arc, to).Point);
  return line;
}

std::vector<Point3> PathFrom(const std::vector<Point3>& points, double abscissa, bool forward)
{
  const double length = ArcLengths(points).back();
  if (forward)
  {
    return PathBetween(points, abscissa, length);
  }
  std::vector<Point3> line = PathBetween(points, 0.0, abscissa);
  std::reverse(line.begin(), line.end());
  return line;
}

} // namespace vi
