#include "viSectionTrace.h"

namespace vi
{

TraceStatus TracePlaneSection(const SurfacePatch& patch, vtkIdType planePoint, const Point3& normal, Section& section)
{
  const std::vector<Point3>& points = patch.Points();
  const Point3& origin = points[planePoint];
  return TraceSection(
    patch, planePoint, [&](vtkIdType v) { return normal.dot(points[v] - origin) >= 0.0; }, section);
}

} // namespace vi
