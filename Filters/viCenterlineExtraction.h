// Multi-branch centerline extraction (paper section 3): on a voxel grid of
// the model, the distance to the wall (Euclidean distance transform) and
// the distance to the inlet (fast marching); the lumen is cut into slabs of
// equal inlet distance, each connected piece of a slab is a region, and the
// regions, linked by adjacency, form a tree whose branching is the model's.
// Each region gives a node; the node paths from the inlet to each outlet are
// smoothed with cubic B-splines and resampled.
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
