// The side of the cut plane that every vertex near the cut is on decides
// the section, the moves and the two parts, and all of these must agree:
// the rounded dot product can put a vertex on one side for the trace and on
// the other for a check, or count a vertex an ulp behind the plane as on it.
// An exact predicate cannot. It is the only thing of the split that needs
// CGAL, kept in the .cxx, out of every file that includes this.
#ifndef viExactPlane_h
#define viExactPlane_h

#include "VirtualInterventionFiltersModule.h"
#include "viTypes.h"

namespace vi
{

// A plane whose side test is exact: CGAL's orientation predicate on three
// points that span it (the origin, and the origin plus two orthogonal
// offsets of length `size`, rounded). On the plane counts as in front, the
// symbolic perturbation TraceSection asks for.
class VIRTUALINTERVENTIONFILTERS_EXPORT ExactPlane
{
public:
  // `size` only scales the spanning points (about the section's extent).
  ExactPlane(const Point3& origin, const Point3& normal, double size);

  const Point3& Origin() const { return this->PlaneOrigin; }
  const Point3& Normal() const { return this->UnitNormal; } // normalized
  bool InFront(const Point3& p) const;

private:
  Point3 PlaneOrigin;
  Point3 UnitNormal;
  Point3 Span[3]; // three points of the plane, counter-clockwise seen from the front
};

} // namespace vi

#endif
