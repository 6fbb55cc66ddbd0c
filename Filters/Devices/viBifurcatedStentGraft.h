// Case 2 of the paper end to end (section 6.2): split the vessel square to
// the centerline at a point of the parent and one of each child, remove the
// diseased part between the three cuts (the aneurysm sac and the
// bifurcation), morph the three remaining parts into circles over a
// transition each (the tubular stent's ends, viTubularStent), and close the
// gap with the bisected device (viBisectBifurcation) along the centerline
// between the cuts.
#ifndef viBifurcatedStentGraft_h
#define viBifurcatedStentGraft_h

#include "VirtualInterventionFiltersModule.h"
#include "viBisectBifurcation.h"
#include "viCenterlineGeometry.h"
#include "viTriangleSurface.h"

#include <array>
#include <string>
#include <vector>

namespace vi
{

struct BifurcatedStentGraftParameters
{
  Point3 ProximalPoint = Point3::Zero(); // on the parent, above the bifurcation
  // On the two children, either child first.
  Point3 DistalPoint1 = Point3::Zero(), DistalPoint2 = Point3::Zero();
  double MainRadius = 0.0; // <= 0: the parent's cut contour's
  double LimbRadius1 = 0.0, LimbRadius2 = 0.0; // <= 0: each child's cut contour's
  // <= 0: at each end one vessel diameter, or where that does not fit
  // before the next opening or branch, the room there less a radius.
  double TransitionLength = 0.0;
  // Where the septum lies: a fraction of the way from the parent's cut to
  // the children's (0, 1 exclusive), where the device's limbs part.
  double BisectionPosition = 0.5;
};

// The post-operative surface in the input's index space (see
// TriangleSurface), each triangle's InterventionRegion (0 untouched, 1
// transition, 2 device) and what was built.
struct BifurcatedStentGraftResult : TriangleSurface
{
  std::string Error;
  std::vector<unsigned char> Region;
  double MainRadius = 0.0;
  std::array<double, 2> LimbRadii{ 0.0, 0.0 };
  // The three cuts (parent, child of DistalPoint1, of DistalPoint2): a point
  // of each plane and its normal, pointing into the removed part.
  std::array<Point3, 3> CutPoints, CutNormals;
  std::array<double, 3> TransitionLengths{ 0.0, 0.0, 0.0 }; // as used
  std::vector<vtkIdType> TransitionPoints; // every vertex the morphs moved
  // The circles on the cut planes (parent, child of DistalPoint1, of
  // DistalPoint2), as the wall beside each runs along it.
  std::array<std::vector<vtkIdType>, 3> Contours;
  // The bisected device; its Paths are the device centerline, from the
  // parent's circle's centre to each child's (Paths[i] ends at
  // DistalPoint<i+1>'s cut).
  BisectionResult Device;
};

// Requires a triangle surface and its centerline paths (inlet to outlets).
VIRTUALINTERVENTIONFILTERS_EXPORT BifurcatedStentGraftResult PlaceBifurcatedStentGraft(const TriangleSurface& surface,
  const std::vector<CenterlinePath>& centerlines, const BifurcatedStentGraftParameters& parameters,
  const ProgressCallback& progress = {});

} // namespace vi

#endif
