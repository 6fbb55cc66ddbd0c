// The surface of a phantom as a segmentation gives it: the union of spheres
// swept along the description's curves, voxelized, extracted with flying
// edges, lightly smoothed and cut open flat, perpendicular to the
// centerline, at its ends. Or, on request, the same vessel lofted
// (viLoftedSurface); either one optionally capped. The one core that runs VTK's own filters (its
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

enum class PhantomTriangulation
{
  Segmentation, // flying edges on the voxelized spheres, as above
  Lofted        // rings along each branch, united (viLoftedSurface)
};

struct PhantomOptions
{
  PhantomTriangulation Triangulation = PhantomTriangulation::Segmentation;
  // Lofted: the rings' spacing along the axis over their vertices' spacing
  // around it (about the voxel size).
  double LoftAspect = 3.0;
  // The openings closed by flat fans around their centroids.
  bool Capped = false;
};

struct PhantomGeometry
{
  TriangleSurface Surface; // outward-facing triangles
  // Capped only: per triangle 1 on the wall, 2 + k on the cap of opening k
  // (the description's order, the inlet first), as SimVascular labels faces.
  std::vector<int> ModelFaceIds;
  std::vector<CenterlinePath> Centerlines;
  std::string Error; // set, with empty outputs, when the surface is not as promised
};

// Builds the surface and its centerlines; the centerline endpoints are moved
// onto the centroids of the surface's openings. A capped surface is the open
// one, point for point, with the caps' triangles (and the centres of those
// that are fans) appended.
VIRTUALINTERVENTIONFILTERS_EXPORT PhantomGeometry BuildPhantom(const PhantomDescription& description,
  double voxelSize, const PhantomOptions& options = {}, const ProgressCallback& progress = {});

} // namespace vi

#endif
