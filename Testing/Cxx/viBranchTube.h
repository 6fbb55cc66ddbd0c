// The synthetic side branch of the join's tests, of the corrupted-input
// sweep and of the benchmark: a straight tube whose inner end is closed by a flat fan (the planar triangulation a
// side-branch stent ends in), its outer end open; and where to put it on a
// vessel: on the centerline, leaving at a given angle to it.
#ifndef viBranchTube_h
#define viBranchTube_h

#include "viCenterlineGeometry.h"
#include "viTriangleSurface.h"

#include <cmath>
#include <vector>

namespace vitest
{

// `columns` vertices around each ring, rings about one edge apart from
// `start` (the closed end, a fan around it) to `start + length * axis`
// (open). Outward facing.
inline vi::TriangleSurface MakeBranchTube(
  const vi::Point3& start, vi::Point3 axis, double radius, double length, int columns = 24)
{
  axis.normalize();
  const vi::Point3 helper = std::abs(axis.x()) < 0.9 ? vi::Point3::UnitX() : vi::Point3::UnitY();
  const vi::Point3 u = axis.cross(helper).normalized();
  const vi::Point3 v = axis.cross(u);
  const double edge = 2.0 * vi::Pi * radius / columns;
  const int rings = std::max(2, static_cast<int>(std::ceil(length / edge)) + 1);
  vi::TriangleSurface tube;
  for (int j = 0; j < rings; ++j)
  {
    const vi::Point3 centre = start + axis * (length * j / (rings - 1));
    for (int i = 0; i < columns; ++i)
    {
      // Alternate rings turned by half a column: near-equilateral triangles.
      const double a = 2.0 * vi::Pi * (i + 0.5 * (j % 2)) / columns;
      tube.Points.push_back(centre + radius * (std::cos(a) * u + std::sin(a) * v));
    }
  }
  auto id = [columns](int i, int j) { return static_cast<vtkIdType>(j * columns + (i % columns)); };
  for (int j = 0; j + 1 < rings; ++j)
  {
    for (int i = 0; i < columns; ++i)
    {
      // (u, v, axis) is right-handed: counter-clockwise about the axis,
      // then along it, faces outwards.
      if (j % 2 == 0)
      {
        tube.Triangles.push_back({ id(i, j), id(i + 1, j), id(i, j + 1) });
        tube.Triangles.push_back({ id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) });
      }
      else
      {
        tube.Triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
        tube.Triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      }
    }
  }
  const vtkIdType centre = static_cast<vtkIdType>(tube.Points.size());
  tube.Points.push_back(start);
  for (int i = 0; i < columns; ++i)
  {
    tube.Triangles.push_back({ id(i + 1, 0), id(i, 0), centre });
  }
  return tube;
}

// Where a branch leaves a vessel: the point at `abscissa` on `path`, the
// vessel's radius there, and the direction `degrees` from the centerline's
// tangent towards `side` (made square to the tangent).
struct BranchPlace
{
  vi::Point3 Start = vi::Point3::Zero();
  vi::Point3 Axis = vi::Point3::UnitZ();
  double VesselRadius = 0.0;
};

inline BranchPlace PlaceBranch(const vi::CenterlinePath& path, double abscissa, double degrees, vi::Point3 side)
{
  const vi::PolylineLocation at = vi::LocateAbscissa(path.Points, vi::ArcLengths(path.Points), abscissa);
  const vi::Point3 tangent = vi::TangentAt(path.Points, at).normalized();
  side = (side - side.dot(tangent) * tangent).normalized();
  const double a = degrees * vi::Pi / 180.0;
  BranchPlace place;
  place.Start = at.Point;
  place.Axis = std::cos(a) * tangent + std::sin(a) * side;
  place.VesselRadius = vi::InterpolateAt(path.Radii, at);
  return place;
}

} // namespace vitest

#endif
