// Case 1 of the paper end to end (section 5.4): split the vessel at two
// points of one centerline path, remove the diseased segment between them,
// morph both remaining sides into circles over a transition, and bridge the
// gap with the device tube along the centerline of the removed segment.
#ifndef viTubularStent_h
#define viTubularStent_h

#include "VirtualInterventionFiltersModule.h"
#include "viCenterlineGeometry.h"
#include "viTriangleSurface.h"

#include <functional>
#include <string>
#include <vector>

namespace vi
{

struct TubularStentParameters
{
  Point3 ProximalPoint = Point3::Zero();
  Point3 DistalPoint = Point3::Zero(); // either order: the centerline decides which is upstream
  double StentRadius = 0.0;      // <= 0: each end keeps its contour's radius, linear in between
  // <= 0: at each end one vessel diameter, or where that does not fit
  // before the next opening or branch, the room there less a radius
  double TransitionLength = 0.0;
};

// The post-operative surface in the input's index space (see
// TriangleSurface), with each triangle's InterventionRegion (0 untouched, 1
// transition, 2 device) and what was built, for checks and pictures.
struct TubularStentResult : TriangleSurface
{
  std::string Error;
  std::vector<unsigned char> Region;
  std::vector<Point3> DeviceAxis;  // from the proximal circle's centre to the distal one's
  std::vector<double> DeviceRadii; // per axis point
  std::vector<vtkIdType> DevicePoints; // the tube's own vertices (not the contours')
  std::vector<vtkIdType> ProximalContour, DistalContour; // the circles on the cut planes
  double ProximalRadius = 0.0, DistalRadius = 0.0;
  // Along the centerline, as used (TransitionLength, or its default).
  double ProximalTransitionLength = 0.0, DistalTransitionLength = 0.0;
  // Every vertex each morph moved, its contour included.
  std::vector<vtkIdType> ProximalTransitionPoints, DistalTransitionPoints;
  // Where each transition ends (plane 2): a point on it and its normal,
  // pointing away from the device. Nothing beyond it moved.
  Point3 ProximalEndPoint = Point3::Zero(), ProximalEndNormal = Point3::UnitZ();
  Point3 DistalEndPoint = Point3::Zero(), DistalEndNormal = Point3::UnitZ();
};

// Requires a triangle surface and its centerline paths (inlet to outlets).
VIRTUALINTERVENTIONFILTERS_EXPORT TubularStentResult PlaceTubularStent(const TriangleSurface& surface,
  const std::vector<CenterlinePath>& centerlines, const TubularStentParameters& parameters,
  const ProgressCallback& progress = {});

} // namespace vi

#endif
