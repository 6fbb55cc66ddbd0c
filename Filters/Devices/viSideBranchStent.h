// Case 3 of the paper end to end (section 7.2): a stent in the main vessel
// and a second one into a side branch that leaves it at any angle. The
// vessel is split square to the centerline at two points of the main path
// and one of the side branch's, the diseased part between the three cuts
// (the ostium included) is removed, and the three remaining parts are
// morphed into circles (viTubularStent's device ends). The main gap is
// bridged as by the tubular stent; the side branch's circle is carried back
// along its centerline into the main device, closed there by a planar
// disc, and united with the main surface by the local boolean of
// viJoinBranch.
#ifndef viSideBranchStent_h
#define viSideBranchStent_h

#include "VirtualInterventionFiltersModule.h"
#include "viCenterlineGeometry.h"
#include "viJoinBranch.h"
#include "viTriangleSurface.h"

#include <array>
#include <string>
#include <vector>

namespace vi
{

struct SideBranchStentParameters
{
  // On the main vessel, either order (the centerline decides which is
  // upstream); the side branch must leave between them.
  Point3 ProximalPoint = Point3::Zero(), DistalPoint = Point3::Zero();
  Point3 SideBranchPoint = Point3::Zero(); // on the side branch, clear of the main vessel
  double StentRadius = 0.0;      // <= 0: each main cut contour's, linear in between
  double SideBranchRadius = 0.0; // <= 0: the side branch's cut contour's
  // <= 0: at each end one vessel diameter, or where that does not fit
  // before the next opening or branch, the room there less a radius.
  double TransitionLength = 0.0;
  JoinParameters Join; // how the side branch's stent is united with the main one
};

// The post-operative surface in the input's index space (see
// TriangleSurface), each triangle's InterventionRegion (0 untouched, 1
// transition, 2 device, 4 junction) and what was built.
struct SideBranchStentResult : TriangleSurface
{
  std::string Error;
  std::vector<unsigned char> Region;
  std::vector<Point3> MainAxis;   // the main device's axis, proximal to distal
  std::vector<Point3> BranchAxis; // the side device's, from its closed end to its cut
  double ProximalRadius = 0.0, DistalRadius = 0.0, SideBranchRadius = 0.0;
  // Π4: where the side device ends inside the main one, and its direction
  // there (into the main device, away from the side branch).
  Point3 BranchEnd = Point3::Zero(), BranchEndNormal = Point3::UnitZ();
  // The three cuts (proximal, distal, side branch): a point of each plane
  // and its normal, pointing into the removed part.
  std::array<Point3, 3> CutPoints, CutNormals;
  std::array<double, 3> TransitionLengths{ 0.0, 0.0, 0.0 }; // as used
  std::vector<vtkIdType> TransitionPoints; // every vertex the morphs moved
  // Every vertex the join moved or inserted: the junction.
  std::vector<vtkIdType> JunctionPoints;
  vtkIdType JunctionTriangles = 0;
  int Perturbations = 0; // the join's retries after a degenerate contact
};

// Requires a triangle surface and its centerline paths (inlet to outlets).
VIRTUALINTERVENTIONFILTERS_EXPORT SideBranchStentResult PlaceSideBranchStent(const TriangleSurface& surface,
  const std::vector<CenterlinePath>& centerlines, const SideBranchStentParameters& parameters,
  const ProgressCallback& progress = {});

// The stent at the first of `placements` (each ProximalPoint, DistalPoint,
// SideBranchPoint, as DefaultSideBranchPlacements gives them, in the order
// to try; the points of `parameters` are not read) that gives one, trying
// at most `tries`; `used` receives its index. When none does, the first
// one's error, in a sentence that says so.
VIRTUALINTERVENTIONFILTERS_EXPORT SideBranchStentResult PlaceSideBranchStentAtFirstOf(const TriangleSurface& surface,
  const std::vector<CenterlinePath>& centerlines, const std::vector<std::array<Point3, 3>>& placements,
  SideBranchStentParameters parameters, std::size_t tries = 6, std::size_t* used = nullptr,
  const ProgressCallback& progress = {});

} // namespace vi

#endif
