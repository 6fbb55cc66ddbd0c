#include "viBranchLoft.h"

#include <algorithm>
#include <cmath>

namespace vi
{
namespace
{

// Where along the curve a ring sits: between Points[Segment] and
// Points[Segment + 1], at fraction T.
struct RingPlace
{
  std::size_t Segment;
  double T;
};

// Ring places from `first` to `last` (both exactly on their points), each
// step `aspect` times the local circumferential spacing 2 pi r / columns.
std::vector<RingPlace> PlaceRings(
  const CenterlinePath& curve, std::size_t first, std::size_t last, int columns, double aspect)
{
  // w counts steps: dw/ds = 1 / step(s), integrated by the trapezoid rule.
  std::vector<double> w(last - first + 1, 0.0);
  auto inverseStep = [&](std::size_t i) { return columns / (aspect * 2.0 * Pi * curve.Radii[i]); };
  for (std::size_t i = first; i < last; ++i)
  {
    const double ds = (curve.Points[i + 1] - curve.Points[i]).norm();
    w[i + 1 - first] = w[i - first] + 0.5 * ds * (inverseStep(i) + inverseStep(i + 1));
  }
  const int rings = std::max(1, static_cast<int>(std::lround(w.back())));
  std::vector<RingPlace> places{ { first, 0.0 } };
  std::size_t segment = 0;
  for (int k = 1; k < rings; ++k)
  {
    const double target = w.back() * k / rings;
    while (w[segment + 1] < target)
    {
      ++segment;
    }
    places.push_back({ first + segment, (target - w[segment]) / (w[segment + 1] - w[segment]) });
  }
  places.push_back({ last, 0.0 });
  return places;
}

} // namespace

namespace
{
double MedianRadius(const PhantomBranch& branch)
{
  std::vector<double> radii(branch.Curve.Radii.begin() + branch.FirstInside,
    branch.Curve.Radii.begin() + branch.LastInside + 1);
  std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
  return radii[radii.size() / 2];
}
} // namespace

int LoftColumns(const PhantomBranch& branch, double spacing)
{
  return std::max(12, static_cast<int>(std::lround(2.0 * Pi * MedianRadius(branch) / spacing)));
}

double LoftCircumferentialSpacing(const PhantomBranch& branch, double spacing)
{
  return 2.0 * Pi * MedianRadius(branch) / LoftColumns(branch, spacing);
}

TriangleSurface LoftBranch(const PhantomBranch& branch, double spacing, double aspect)
{
  const CenterlinePath& curve = branch.Curve;
  const int columns = LoftColumns(branch, spacing);
  // A child starts at its parent's point (index 0), the root at its inlet.
  const std::size_t first = branch.Parent < 0 ? branch.FirstInside : 0;
  const std::size_t last = branch.LastInside;
  // Tangents of the whole curve, as the openings' normals were taken.
  const std::vector<Point3> tangents = Tangents(curve.Points);
  const std::vector<Frame> frames = ParallelTransportFrames(curve.Points);

  TriangleSurface tube;
  auto addRing = [&](const Point3& center, const Point3& axis, const Point3& across, double tilt) {
    // tilt: the angle from the axis (pi / 2 for a ring square to it).
    const Point3 normal = (across - across.dot(axis) * axis).normalized();
    const Point3 binormal = axis.cross(normal);
    // Square rings exactly in their plane (cos(pi / 2) is not 0 in doubles).
    const bool square = tilt == 0.5 * Pi;
    std::vector<Point3> directions;
    for (int j = 0; j < columns; ++j)
    {
      const double phi = 2.0 * Pi * j / columns;
      const Point3 around = std::cos(phi) * normal + std::sin(phi) * binormal;
      directions.push_back(square ? around : Point3(std::cos(tilt) * axis + std::sin(tilt) * around));
    }
    const std::vector<double> distances = BranchWallDistances(branch, center, directions);
    for (int j = 0; j < columns; ++j)
    {
      tube.Points.push_back(center + distances[j] * directions[j]);
    }
  };

  const std::vector<RingPlace> places = PlaceRings(curve, first, last, columns, aspect);
  for (const RingPlace& place : places)
  {
    const std::size_t i = place.Segment;
    if (place.T == 0.0)
    {
      addRing(curve.Points[i], tangents[i], frames[i].Normal, 0.5 * Pi);
      continue;
    }
    const double t = place.T;
    const Point3 center = (1.0 - t) * curve.Points[i] + t * curve.Points[i + 1];
    const Point3 axis = ((1.0 - t) * tangents[i] + t * tangents[i + 1]).normalized();
    addRing(center, axis, (1.0 - t) * frames[i].Normal + t * frames[i + 1].Normal, 0.5 * Pi);
  }
  int rows = static_cast<int>(places.size());
  const Point3& endCenter = curve.Points[last];
  if (!branch.EndsAtOpening)
  {
    // The dome over the last sphere, in steps about as long as the rings'
    // circumferential ones.
    const int steps = std::max(2, columns / 4);
    for (int k = 1; k < steps; ++k)
    {
      addRing(endCenter, tangents[last], frames[last].Normal, 0.5 * Pi * (1.0 - static_cast<double>(k) / steps));
    }
    rows += steps - 1;
  }

  auto id = [columns](int row, int j) { return static_cast<vtkIdType>(row * columns + (j % columns)); };
  for (int row = 0; row + 1 < rows; ++row)
  {
    for (int j = 0; j < columns; ++j)
    {
      tube.Triangles.push_back({ id(row, j), id(row, j + 1), id(row + 1, j + 1) });
      tube.Triangles.push_back({ id(row, j), id(row + 1, j + 1), id(row + 1, j) });
    }
  }
  // The start: a flat fan around the ring's centre, facing backwards.
  const vtkIdType startCenter = static_cast<vtkIdType>(tube.Points.size());
  tube.Points.push_back(curve.Points[first]);
  for (int j = 0; j < columns; ++j)
  {
    tube.Triangles.push_back({ startCenter, id(0, j + 1), id(0, j) });
  }
  // The end: a flat fan at an opening, the dome's apex otherwise.
  const vtkIdType endPoint = static_cast<vtkIdType>(tube.Points.size());
  if (branch.EndsAtOpening)
  {
    tube.Points.push_back(endCenter);
  }
  else
  {
    const double apex = BranchWallDistances(branch, endCenter, { tangents[last] }).front();
    tube.Points.push_back(endCenter + apex * tangents[last]);
  }
  for (int j = 0; j < columns; ++j)
  {
    tube.Triangles.push_back({ endPoint, id(rows - 1, j), id(rows - 1, j + 1) });
  }
  return tube;
}

} // namespace vi
