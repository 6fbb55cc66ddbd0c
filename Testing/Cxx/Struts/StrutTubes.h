// Tubes whose cylindrical coordinates are known by formula, for the strut
// cores' tests: a straight tube (Cutting/SyntheticTube.h) and a tube bent
// along a quarter circle, each with its centerline and a stented stretch.
#ifndef StrutTubes_h
#define StrutTubes_h

#include "Cutting/SyntheticTube.h"
#include "viCenterlineGeometry.h"
#include "viTriangleSurface.h"

#include <cmath>
#include <vector>

namespace struttest
{

struct Tube
{
  vi::TriangleSurface Surface;
  std::vector<vi::CenterlinePath> Paths;
  std::vector<char> Stented;     // per triangle
  std::vector<double> Phi, Z;    // per vertex: the analytic azimuth and abscissa (from the path's start)
};

// Straight along z, radius `radius`, `columns` around; the centerline runs
// from z = -5 to the tube's end + 5; rings first..last (inclusive) are
// stented (their triangles between them). Phi 0 along +x.
inline Tube StraightTube(int columns, int rings, double radius, double spacing, int first, int last)
{
  Tube tube;
  const vitest::SyntheticTube synthetic = vitest::MakeSyntheticTube(columns, rings, radius, spacing);
  tube.Surface.Points = synthetic.Points;
  tube.Surface.Triangles = synthetic.Triangles;
  vi::CenterlinePath path;
  const double length = (rings - 1) * spacing;
  for (double z = -5.0; z <= length + 5.0 + 1e-9; z += 0.25)
  {
    path.Points.emplace_back(0.0, 0.0, z);
    path.Radii.push_back(radius);
  }
  tube.Paths.push_back(path);
  for (const vi::Triangle& tri : tube.Surface.Triangles)
  {
    bool inside = true;
    for (vtkIdType v : tri)
    {
      const int ring = synthetic.Ring(v);
      inside = inside && ring >= first && ring <= last;
    }
    tube.Stented.push_back(inside ? 1 : 0);
  }
  for (const vi::Point3& p : tube.Surface.Points)
  {
    double phi = std::atan2(p.y(), p.x());
    tube.Phi.push_back(phi < 0.0 ? phi + 2.0 * vi::Pi : phi);
    tube.Z.push_back(p.z() + 5.0);
  }
  return tube;
}

// A tube of radius `radius` around the quarter circle of radius `bend` in
// the xz plane (centre at the origin, from +x towards +z), `columns`
// around and `rings` along; the centerline overshoots both ends by 0.2
// rad. Phi 0 points away from the bend's centre, pi/2 along +y (the
// parallel-transported frame of a plane curve keeps its normal in the
// plane). Rings first..last stented.
inline Tube BentTube(int columns, int rings, double radius, double bend, int first, int last)
{
  Tube tube;
  const double start = -0.2;
  for (int j = 0; j < rings; ++j)
  {
    const double theta = 0.5 * vi::Pi * j / (rings - 1);
    const vi::Point3 centre(bend * std::cos(theta), 0.0, bend * std::sin(theta));
    const vi::Point3 normal(std::cos(theta), 0.0, std::sin(theta)), binormal(0.0, 1.0, 0.0);
    for (int i = 0; i < columns; ++i)
    {
      const double alpha = 2.0 * vi::Pi * i / columns;
      tube.Surface.Points.push_back(centre + radius * (std::cos(alpha) * normal + std::sin(alpha) * binormal));
      tube.Phi.push_back(alpha);
      tube.Z.push_back(bend * (theta - start));
    }
  }
  for (int j = 0; j + 1 < rings; ++j)
  {
    for (int i = 0; i < columns; ++i)
    {
      const vtkIdType a = j * columns + i, b = j * columns + (i + 1) % columns, c = (j + 1) * columns + (i + 1) % columns,
                      d = (j + 1) * columns + i;
      const bool inside = j >= first && j + 1 <= last;
      // Facing outwards: the tube runs along +theta, alpha turns from the
      // normal to +y.
      tube.Surface.Triangles.push_back({ a, c, b });
      tube.Surface.Triangles.push_back({ a, d, c });
      tube.Stented.push_back(inside ? 1 : 0);
      tube.Stented.push_back(inside ? 1 : 0);
    }
  }
  vi::CenterlinePath path;
  for (int k = 0; k <= 800; ++k)
  {
    const double theta = start + (0.5 * vi::Pi - 2.0 * start) * k / 800.0;
    path.Points.emplace_back(bend * std::cos(theta), 0.0, bend * std::sin(theta));
    path.Radii.push_back(radius);
  }
  tube.Paths.push_back(path);
  return tube;
}

// The points of the stented triangles, once each.
inline std::vector<vi::Point3> RegionPoints(const Tube& tube)
{
  std::vector<char> seen(tube.Surface.Points.size(), 0);
  std::vector<vi::Point3> points;
  for (std::size_t t = 0; t < tube.Surface.Triangles.size(); ++t)
  {
    for (vtkIdType v : tube.Surface.Triangles[t])
    {
      if (tube.Stented[t] && !seen[v])
      {
        seen[v] = 1;
        points.push_back(tube.Surface.Points[v]);
      }
    }
  }
  return points;
}

} // namespace struttest

#endif
