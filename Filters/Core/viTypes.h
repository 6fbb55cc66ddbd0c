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
#include <functional>

namespace vi
{

using Point3 = Eigen::Vector3d;
using Triangle = std::array<vtkIdType, 3>;

// M_PI is not standard C++ (MSVC hides it), and C++17 has no std::numbers.
constexpr double Pi = 3.14159265358979323846;

// Reports the fraction (0..1) of a core's work done. Every core entry point
// that can run long takes one as its last argument; an empty one is ignored.
using ProgressCallback = std::function<void(double)>;

inline void ReportProgress(const ProgressCallback& progress, double fraction)
{
  if (progress)
  {
    progress(fraction);
  }
}

// Twice the area, along the normal of a triangle oriented a -> b -> c.
inline Point3 TriangleNormal(const Point3& a, const Point3& b, const Point3& c)
{
  return (b - a).cross(c - a);
}

} // namespace vi

#endif
