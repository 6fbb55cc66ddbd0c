// The surface of a phantom as a segmentation gives it: the union of spheres
// swept along the description's curves, voxelized, extracted with flying
// edges, lightly smoothed and cut open flat, perpendicular to the
// centerline, at its ends. The one core that runs VTK's own filters (its
// imaging ones are what make the triangulation look segmented); it hands
// back the suite's mesh model, and VTK's errors as its own sentence.
#ifndef viPhantomSurface_h
#define viPhantomSurface_h

#include "VirtualInterventionFiltersModule.h"
#include "viTriangleSurface.h"
#include "viVesselPhantom.h"

#include <functional>
#include <string>
#include <vector>

namespace vi
{

struct PhantomGeometry
{
  TriangleSurface Surface; // outward-facing triangles
  std::vector<CenterlinePath> Centerlines;
  std::string Error; // set, with empty outputs, when the surface is not as promised
};

// Builds the surface and its centerlines; the centerline endpoints are moved
// onto the centroids of the surface's openings.
VIRTUALINTERVENTIONFILTERS_EXPORT PhantomGeometry BuildPhantom(const PhantomDescription& description,
  double voxelSize, const ProgressCallback& progress = {});

} // namespace vi

#endif
