// The centerline core behind vtkVesselCenterline and every filter that
// computes a centerline it was not given: from a triangle surface to its
// inlet-to-outlet paths, or one sentence saying what to change.
#ifndef viCenterlines_h
#define viCenterlines_h

#include "VirtualInterventionFiltersModule.h"

#include "viCenterlineGeometry.h"
#include "viOpenings.h"
#include "viTriangleSurface.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace vi
{

struct CenterlineOptions
{
  // A point at the inlet: the opening nearest to it (which must lie within
  // two of its radii); unset: the opening of largest area.
  std::optional<Point3> InletPoint;
  // Edge length of the voxels, in the surface's units, used as given; 0:
  // chosen (AutomaticVoxelSize), and halved until the front from the inlet
  // reaches every outlet, down to the size at which the lumen would take
  // MaximumVoxels voxels.
  double VoxelSize = 0.0;
  // The bound of that refinement, in voxels of lumen (the volume inside the
  // surface over the voxel volume), chosen for time more than memory:
  // measured on the AbdominalAneurysm phantom at 3e7 lumen voxels (voxel
  // 0.16 mm), 0.75 GB at most (the stored bricks hold flags, wall distance,
  // arrival time and fast-marching state) but a minute of one core, which
  // is as long as a centerline computed on the side of another filter
  // should take unasked. Ordinary meshes stay far below it (the
  // AbdominalAneurysm phantom at its default: 8e4).
  double MaximumVoxels = 3.0e7;
  // Per triangle, SimVascular's face labels of a capped surface (see
  // FindOpenings); null when the surface has none.
  const std::vector<int>* ModelFaceIds = nullptr;
  // Called with a fraction in [0, 1] while the extraction runs; optional.
};

struct Centerlines
{
  std::vector<CenterlinePath> Paths; // one per outlet, from the inlet; radius = distance to the wall
  std::optional<double> VoxelSizeUsed; // set once the input passed its checks
  std::string Error;                   // empty on success
};

// The first voxel size tried when VoxelSize is 0: the mean edge length (a
// vessel meshed with ten edges across its radius has ten voxels across it
// too), or less where the smallest opening would have fewer than
// VoxelsAcrossSmallestOpening voxels across it. `meanEdgeLength` is the
// surface's (MeanEdgeLength), which the caller needs as well.
constexpr double VoxelsAcrossSmallestOpening = 2.5;
VIRTUALINTERVENTIONFILTERS_EXPORT double AutomaticVoxelSize(double meanEdgeLength, const OpeningsResult& openings);

// `surface`: triangles (as PrepareSurface gives them). Fails with one
// sentence on a bad VoxelSize, several connected parts, no openings (see
// FindOpenings), a single one, an InletPoint far from every opening, an
// outlet that the front does not reach (at the given VoxelSize, or with
// VoxelSize 0 at the finest that MaximumVoxels allow), or a voxel size the
// grid cannot take.
VIRTUALINTERVENTIONFILTERS_EXPORT Centerlines ComputeCenterlines(
  const TriangleSurface& surface, const CenterlineOptions& options, const ProgressCallback& progress = {});

} // namespace vi

#endif
