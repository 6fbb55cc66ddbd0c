// The exact Euclidean distance transform of the voxel model: the squared
// distance from every stored voxel to the nearest wall voxel centre, by
// Felzenszwalb and Huttenlocher's separable transform, one pass per axis.
#ifndef viDistanceTransform_h
#define viDistanceTransform_h

#include "viVoxelModel.h"

#include <vector>

namespace vi
{

// Per stored voxel of `model`, in voxels squared (0 on the wall). The
// values are integers (or "far", 1e10, where no wall is in reach) and exact
// in float. The rows of bricks along each axis run in parallel; each
// writes only its own voxels, so the result does not depend on the threads.
std::vector<float> SquaredWallDistance(const VoxelModel& model);

} // namespace vi

#endif
