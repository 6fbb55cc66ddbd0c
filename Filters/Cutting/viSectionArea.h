// The area of the section through p_Pi as a function of the plane's normal:
// the paper (section 5.1) cuts where the vessel is cut square, and the
// least-area plane through a point is that cut. Also the false minimum this
// has (a plane turning tangent to the wall), and the search that avoids it.
// Used by the split, the morph's second plane and the tests, each with a
// patch of its own.
#ifndef viSectionArea_h
#define viSectionArea_h

#include "VirtualInterventionFiltersModule.h"
#include "viSectionTrace.h"
#include "viSurfacePatch.h"
#include "viTriangleSurface.h"
#include "viTypes.h"

#include <Eigen/Core>

#include <vtkType.h>

#include <vector>

namespace vi
{

// The area of the plane section through the vertex `planePoint` with the
// given normal, traced from that vertex; +infinity when the section is not a
// closed loop around the vessel. Exposed for the tests and for the morph's
// second plane (section 5.2).
VIRTUALINTERVENTIONFILTERS_EXPORT double SectionArea(
  const TriangleSurface& surface, vtkIdType planePoint, const Point3& normal);

// The normal of least section area through the vertex `planePoint`, by the
// Hager-Zhang conjugate gradient method started at `normal` and tilted from
// it by at most `maximumTilt` radians.
struct SectionNormal
{
  Point3 Normal = Point3::UnitZ();
  double InitialArea = 0.0;
  double Area = 0.0;
  int Iterations = 0;
};
VIRTUALINTERVENTIONFILTERS_EXPORT SectionNormal MinimizeSectionArea(const std::vector<Point3>& points,
  const std::vector<Triangle>& triangles, vtkIdType planePoint, const Point3& normal,
  double maximumTilt = 1.5707963267948966);

// The section's area as a function of two tilts u of the normal, with its
// gradient, for the conjugate gradient method: the plane through p_Pi with
// normal n(u) = normalize(n0 + u0 e0 + u1 e1). +infinity where the section
// is not closed in the patch, is tilted beyond the limit, or is not one
// across the vessel (a sliver along the wall).
class VIRTUALINTERVENTIONFILTERS_EXPORT SectionAreaFunction
{
public:
  SectionAreaFunction(
    const SurfacePatch& patch, vtkIdType planePoint, const Point3& n0, double maximumTilt = 1.5707963267948966);

  Point3 NormalAt(const Eigen::VectorXd& u) const;

  double operator()(const Eigen::VectorXd& u, Eigen::VectorXd& gradient) const;

  // The area |A . n| of the section polygon, and (if dAreaDn is given) its
  // derivative in n with the cut edges held fixed (the area is smooth
  // between changes of them).
  double Evaluate(const Point3& n, Point3* dAreaDn) const;

private:
  bool CrossesVessel(const Point3& n, double area, double perimeter) const;

  const SurfacePatch& Patch;
  vtkIdType PlanePoint;
  Point3 N0, E0, E1;
  double MaximumTiltTangent;
  // Scratch reused across evaluations: the optimizer makes thousands.
  mutable Section Cut;
  mutable std::vector<Point3> Offsets;
};

// MinimizeSectionArea on a patch the caller already has (the split's), which
// must hold the starting section with room to tilt: trial sections that
// leave it count as infinitely large.
VIRTUALINTERVENTIONFILTERS_EXPORT SectionNormal OptimizeSectionNormal(
  const SurfacePatch& patch, vtkIdType planePoint, const Point3& start, double maximumTilt = 1.5707963267948966);

} // namespace vi

#endif
