// Multi-branch centerline extraction (after paper section 3): on a voxel
// grid of the model, the distance to the wall (Euclidean distance transform)
// and the minimal-cost arrival time from the inlet (fast marching at that
// distance squared); from each outlet the steepest descent to the inlet,
// centred in its cross-sections, smoothed with a cubic B-spline and
// resampled. All grid work is in voxels, so results scale with the input's
// units.
#ifndef viCenterlineExtraction_h
#define viCenterlineExtraction_h

#include "VirtualInterventionFiltersModule.h"

#include "viCenterlineGeometry.h"
#include "viOpenings.h"

#include <functional>
#include <string>
#include <vector>

class vtkPolyData;

namespace vi
{

struct CenterlineExtraction
{
  std::vector<CenterlinePath> Paths; // inlet first; radius = distance to the wall
  std::string Error;
};

// The mean edge length of the triangles.
VIRTUALINTERVENTIONFILTERS_EXPORT double MeanEdgeLength(vtkPolyData* surface);

// The default voxel size: the mean edge length, so that a vessel meshed
// with ten edges across its radius has ten voxels across it too.
VIRTUALINTERVENTIONFILTERS_EXPORT double DefaultCenterlineVoxelSize(vtkPolyData* surface);

// `surface`: triangles, one connected component; `openings`: from
// FindOpenings; `inlet`: index of the inlet opening; `voxelSize` > 0.
VIRTUALINTERVENTIONFILTERS_EXPORT CenterlineExtraction ExtractCenterlines(vtkPolyData* surface,
  const OpeningsResult& openings, std::size_t inlet, double voxelSize,
  const std::function<void(double)>& progress = {});

// A clamped uniform cubic B-spline with `controlPoints` as its control
// polygon, sampled at `samples` parameter steps; it starts and ends exactly
// at the first and last control points.
VIRTUALINTERVENTIONFILTERS_EXPORT std::vector<Point3> SampleCubicBSpline(
  const std::vector<Point3>& controlPoints, std::size_t samples);

} // namespace vi

#endif
