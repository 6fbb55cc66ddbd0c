// The basic types every geometry core speaks: a point, a triangle of vertex
// ids, and the few one-line formulas on them that would otherwise be
// written again in each core. Light on purpose (Eigen's core only): it is
// included everywhere.
#ifndef viTypes_h
#define viTypes_h

#include <vtkType.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>

namespace vi
{

using Point3 = Eigen::Vector3d;
using Triangle = std::array<vtkIdType, 3>;

// Twice the area, along the normal of a triangle oriented a -> b -> c.
inline Point3 TriangleNormal(const Point3& a, const Point3& b, const Point3& c)
{
  return (b - a).cross(c - a);
}

} // namespace vi

#endif
