// First-order fast marching of the minimal-cost arrival time from the
// inlet through the lumen of the voxel model. The front moves at the
// squared wall distance (at least a quarter voxel squared), so it runs
// fastest along the middle of the lumen, and the minimal paths keep to it.
#ifndef viFastMarching_h
#define viFastMarching_h

#include "viVoxelModel.h"

#include <vector>

namespace vi
{

// Per stored voxel of `model` (with its Wall2 computed): the arrival time
// from the `seeds` (stored indices, time 0); infinity where the front does
// not reach (outside the lumen, or cut off from the seeds).
std::vector<float> MarchFrom(const std::vector<std::size_t>& seeds, const VoxelModel& model);

} // namespace vi

#endif
