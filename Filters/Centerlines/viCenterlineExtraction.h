// Multi-branch centerline extraction (after paper section 3): on a voxel
// grid of the model (viVoxelModel), the distance to the wall (Euclidean
// distance transform, viDistanceTransform) and the minimal-cost arrival
// time from the inlet (fast marching at that distance squared,
// viFastMarching); from each outlet the steepest descent to the inlet,
// centred in its cross-sections, smoothed with a cubic B-spline and
// resampled (viCenterlinePaths). All grid work is in voxels, so results
// scale with the input's units.
#ifndef viCenterlineExtraction_h
#define viCenterlineExtraction_h

#include "VirtualInterventionFiltersModule.h"

#include "viCenterlineGeometry.h"
#include "viOpenings.h"
#include "viTriangleSurface.h"

#include <functional>
#include <string>
#include <vector>

namespace vi
{

struct CenterlineExtraction
{
  std::vector<CenterlinePath> Paths; // inlet first; radius = distance to the wall
  // The outlets (indices of the openings) that the front from the inlet
  // never reached at this voxel size, where the lumen on their way is
  // narrower than the voxels resolve; then Paths is empty and Error too,
  // the caller deciding whether to refine.
  std::vector<std::size_t> Unreached;
  std::string Error;
};

// `surface`: triangles, one connected component; `openings`: from
// FindOpenings; `inlet`: index of the inlet opening; `voxelSize` > 0.
// `progress` (optional) is called with a fraction in [0, 1].
VIRTUALINTERVENTIONFILTERS_EXPORT CenterlineExtraction ExtractCenterlines(const TriangleSurface& surface,
  const OpeningsResult& openings, std::size_t inlet, double voxelSize,
  const ProgressCallback& progress = {});

} // namespace vi

#endif
