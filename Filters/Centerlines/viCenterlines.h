// The centerline core behind vtkVesselCenterline and every filter that
// computes a centerline it was not given: from a triangle surface to its
// inlet-to-outlet paths, or one sentence saying what to change.
#ifndef viCenterlines_h
#define viCenterlines_h

#include "VirtualInterventionFiltersModule.h"

#include "viCenterlineGeometry.h"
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
  // Edge length of the voxels, in the surface's units; 0: the mean edge
  // length, so that a vessel meshed with ten edges across its radius has
  // ten voxels across it too.
  double VoxelSize = 0.0;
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

// `surface`: triangles (as PrepareSurface gives them). Fails with one
// sentence on a bad VoxelSize, several connected parts, no openings (see
// FindOpenings), a single one, an InletPoint far from every opening, or a
// voxel size the grid cannot take.
VIRTUALINTERVENTIONFILTERS_EXPORT Centerlines ComputeCenterlines(
  const TriangleSurface& surface, const CenterlineOptions& options, const ProgressCallback& progress = {});

} // namespace vi

#endif
