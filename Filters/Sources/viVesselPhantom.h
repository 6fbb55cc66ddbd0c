// Synthetic vessels as a segmentation gives them: the description (curves,
// radii, openings, landmarks) of each model, pure geometry. The surface is
// built from it in viPhantomSurface, so that each can be tested on its own.
#ifndef viVesselPhantom_h
#define viVesselPhantom_h

#include "VirtualInterventionFiltersModule.h"

#include "viCenterlineGeometry.h"

#include <functional>
#include <string>
#include <vector>

namespace vi
{

enum class PhantomModel
{
  Tube,
  ThoracicAneurysm,
  Coarctation,
  AbdominalAneurysm,
  CoronaryStenosis,
  CoronaryTree
};

// One branch of the vessel tree, sampled densely. Its points run from where
// it starts (an opening, or a point of its parent) to where it ends (an
// opening, or a bifurcation); points beyond an opening extend the tube past
// it so that the cut there is clean.
struct PhantomBranch
{
  CenterlinePath Curve;
  int Parent = -1;               // index of the parent branch, -1 for the root
  std::size_t ParentPoint = 0;   // index into the parent's points where it starts
  std::size_t FirstInside = 0;   // first point inside the model (after the extension)
  std::size_t LastInside = 0;    // last point inside the model
  bool EndsAtOpening = true;     // false where the branch ends at a bifurcation
};

struct PhantomOpening
{
  Point3 Center;
  Point3 InwardNormal; // unit, pointing into the vessel
  double Radius = 0.0;
};

struct PhantomLandmark
{
  std::string Name;
  Point3 Position;
};

struct PhantomDescription
{
  std::vector<PhantomBranch> Branches;
  std::vector<PhantomOpening> Openings; // the first is the inlet
  std::vector<PhantomLandmark> Landmarks;
  double ReferenceRadius = 1.0; // the healthy radius of the main vessel
};

// The model in millimetres, scaled by `unitScale` (0.1 for cm, 0.001 for m).
// `seed` 0 gives the nominal shape; any other value a reproducible
// perturbation of the curves and radii.
VIRTUALINTERVENTIONFILTERS_EXPORT PhantomDescription DescribePhantom(
  PhantomModel model, unsigned int seed = 0, double unitScale = 1.0);

// The voxel size that gives a few tens of thousands of triangles and
// resolves the smallest opening with at least two voxels across it.
VIRTUALINTERVENTIONFILTERS_EXPORT double DefaultPhantomVoxelSize(const PhantomDescription& description);

// How far rays from `origin` (inside the branch) along the unit
// `directions` run inside the union of the branch's own spheres before they
// first leave it: the branch's wall, as a loft samples it.
VIRTUALINTERVENTIONFILTERS_EXPORT std::vector<double> BranchWallDistances(
  const PhantomBranch& branch, const Point3& origin, const std::vector<Point3>& directions);

// Inlet-to-outlet centerline paths (without the extensions), with the radius
// of the largest sphere of the swept union centred at each point.
VIRTUALINTERVENTIONFILTERS_EXPORT std::vector<CenterlinePath> PhantomCenterlinePaths(
  const PhantomDescription& description);

} // namespace vi

#endif
