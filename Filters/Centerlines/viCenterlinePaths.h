// The paths of the centerline on the voxel model, once the arrival time is
// known: from each outlet the steepest descent of the arrival time to the
// inlet (the minimal path, which keeps to the middle of the lumen), its
// control points centred in their cross-sections, smoothed with a cubic
// B-spline, resampled at one voxel, with the exact distance to the wall
// as the radius. In grid coordinates throughout.
#ifndef viCenterlinePaths_h
#define viCenterlinePaths_h

#include "viCenterlineGeometry.h"
#include "viClosestTriangleSearch.h"
#include "viVoxelModel.h"

#include <vector>

namespace vi
{

// The path from `inlet` to each of `outlets` (indices of `openings`), in
// grid coordinates, radii in voxels; `reached[k]` is false, and paths[k]
// empty, when the front never came near outlet k. `wall` holds the input
// surface in grid coordinates. The outlets are traced in parallel, each
// into its own path, so the result does not depend on the threads.
void TraceCenterlinePaths(const VoxelModel& model, const std::vector<GridOpening>& openings, std::size_t inlet,
  const std::vector<std::size_t>& outlets, const ClosestTriangleSearch& wall, std::vector<CenterlinePath>& paths,
  std::vector<char>& reached);

} // namespace vi

#endif
