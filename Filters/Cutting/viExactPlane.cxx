#include "viExactPlane.h"

#include "viCgalKernel.h"

namespace vi
{

ExactPlane::ExactPlane(const Point3& origin, const Point3& normal, double size)
  : PlaneOrigin(origin)
  , UnitNormal(normal.normalized())
{
  const Point3 e0 = this->UnitNormal.unitOrthogonal() * size;
  const Point3 e1 = this->UnitNormal.cross(e0);
  this->Span[0] = origin;
  this->Span[1] = origin + e0;
  this->Span[2] = origin + e1;
}

bool ExactPlane::InFront(const Point3& p) const
{
  return CGAL::orientation(ToCgal(this->Span[0]), ToCgal(this->Span[1]), ToCgal(this->Span[2]), ToCgal(p)) !=
    CGAL::NEGATIVE;
}

} // namespace vi
