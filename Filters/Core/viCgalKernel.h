// The CGAL kernel of every exact predicate in the suite, and the conversion
// to its points. Only the translation units that run CGAL include this: its
// headers are heavy to compile.
#ifndef viCgalKernel_h
#define viCgalKernel_h

#include "viTypes.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace vi
{

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

inline Kernel::Point_3 ToCgal(const Point3& p)
{
  return Kernel::Point_3(p.x(), p.y(), p.z());
}

} // namespace vi

#endif
