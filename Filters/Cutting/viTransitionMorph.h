// The transition of section 5.2: a cut contour made circular, and the wall
// beyond it blended from that circle back to the patient's shape over a
// transition length, ending at a second plane of least section area.
#ifndef viTransitionMorph_h
#define viTransitionMorph_h

#include "VirtualInterventionFiltersModule.h"
#include "viCenterlineGeometry.h"
#include "viTriangleSurface.h"

#include <string>
#include <vector>

namespace vi
{

struct TransitionParameters
{
  std::vector<vtkIdType> Contour; // the cut contour, a closed loop of vertex ids on one plane
  // The centerline from the cut into the part being morphed (its first
  // point near the contour's centroid).
  std::vector<Point3> Centerline;
  double Radius = 0.0;           // <= 0: the contour's mean distance from its centroid
  double TransitionLength = 0.0; // along the centerline; <= 0: one vessel diameter (twice that distance)
  // Where the vertices were before the cut moved some of them onto plane 1
  // (the points of the surface that was split; lower ids are the same
  // vertices), or null. The cut moves a contour vertex by up to half an
  // edge, which on a lofted mesh (long edges along the vessel) can be more
  // than a short TransitionLength: plane 2 is then moved on, along its
  // normal, just beyond every such vertex, so that nothing that was on or
  // beyond plane 2 moves.
  const std::vector<Point3>* PointsBeforeCut = nullptr;
};

struct TransitionResult
{
  std::string Error;
  Point3 FirstCenter = Point3::Zero(); // c1, the circle's centre on plane 1
  Point3 FirstNormal = Point3::UnitZ(); // into the part
  double Radius = 0.0;
  double TransitionLength = 0.0; // as used
  // A point on plane 2: a wall vertex, or c2 where no vertex lies within a
  // contour edge of the section there (a lofted mesh).
  Point3 SecondPoint = Point3::Zero();
  Point3 SecondNormal = Point3::UnitZ(); // into the part
  std::vector<vtkIdType> Moved;        // the contour's vertices and every vertex blended
};

// Moves the vertices of `points` that `triangles` (the part) reaches from
// the contour before plane 2; no other vertex changes.
VIRTUALINTERVENTIONFILTERS_EXPORT TransitionResult MorphTransition(
  std::vector<Point3>& points, const std::vector<Triangle>& triangles, const TransitionParameters& parameters);

// The contour of `contours` that has the vertex nearest to `point`.
VIRTUALINTERVENTIONFILTERS_EXPORT std::size_t NearestContour(const std::vector<Point3>& points,
  const std::vector<std::vector<vtkIdType>>& contours, const Point3& point);

// The centerline from the contour into the part: the path nearest to the
// contour's centre, run in the direction in which the part lies.
VIRTUALINTERVENTIONFILTERS_EXPORT std::vector<Point3> CenterlineIntoPart(
  const std::vector<CenterlinePath>& paths, const TriangleSurface& part, const std::vector<vtkIdType>& contour);

// A part of a split with its cut contour morphed (MorphTransition along
// CenterlineIntoPart): every triangle with a moved vertex is in the
// Transition region, the others Untouched.
struct MorphedPart : TriangleSurface
{
  std::string Error;
  std::vector<unsigned char> Region;
  TransitionResult Transition;
};
VIRTUALINTERVENTIONFILTERS_EXPORT MorphedPart MorphCutContour(const TriangleSurface& part,
  const std::vector<CenterlinePath>& paths, const std::vector<vtkIdType>& contour, double radius,
  double transitionLength);

} // namespace vi

#endif
