// Splitting a vessel surface along one plane section (paper section 5.1):
// the section through a surface point p_Pi, traced locally with exact
// side-of-plane predicates, turned into a path of mesh edges by moving the
// nearer vertex of every cut edge onto the plane (splitting the edge instead
// only where a move would fold a triangle over), and the surface cut along
// that path into the part behind and the part in front of the plane. The
// plane's normal can first be tilted to minimize the section's area.
//
// Pure geometry on flat arrays; vtkSplitByPlane is the pipeline side. The
// pieces live in their own files: the patch and its undo log
// (viSurfacePatch), the section walk (viSectionTrace) and the exact side
// test (viExactPlane), the area and its optimizer (viSectionArea), the cut
// along a section (viSectionCutter).
#ifndef viPlaneSplit_h
#define viPlaneSplit_h

#include "VirtualInterventionFiltersModule.h"
#include "viSectionArea.h" // SectionArea and MinimizeSectionArea, which the split's users also call
#include "viTriangleSurface.h"

#include <vtkType.h>

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace vi
{

struct PlaneSplitParameters
{
  Point3 Origin = Point3::Zero();
  Point3 Normal = Point3::UnitZ();
  bool OptimizeNormal = true;
  // The optimizer tilts the normal at most this far from Normal (radians;
  // the default leaves it free).
  double MaximumTilt = 1.5707963267948966;
  // The vessel radius near Origin when a centerline tells it (0: unknown);
  // only sizes the region searched first.
  double RadiusHint = 0.0;
};

struct PlaneSplitResult : TriangleSurface
{
  std::string Error; // one sentence that says what to change; empty on success

  Point3 PlanePoint = Point3::Zero(); // p_Pi, a vertex of the result
  Point3 Normal = Point3::UnitZ();    // unit; "behind" is the side it points away from
  double InitialArea = 0.0;           // the section's area with the starting normal
  double Area = 0.0;                  // with the normal used

  // The edited surface (TriangleSurface: contour vertices moved onto the
  // plane, split points inserted) and each triangle's side: 0 behind, 1 in
  // front.
  std::vector<unsigned char> Side;
  std::vector<vtkIdType> Contour; // the cut, in traversal order; closed (last joins first)

  // How the cut was made, for benchmarks and the curious.
  std::size_t MovedVertices = 0;
  std::size_t SplitEdges = 0;         // cut edges split instead of moving a vertex
  std::size_t SplitEdgesForFolds = 0; // of those, where a move would fold or flatten a triangle
  std::size_t FlippedEdges = 0; // the edge flips of the paper's Fig. 3(b) and 3(c)
  int OptimizerIterations = 0;
};

// Requires a triangle surface; every failure is reported in Error with an
// empty result, never a partial one.
VIRTUALINTERVENTIONFILTERS_EXPORT PlaneSplitResult SplitByPlane(
  const TriangleSurface& surface, const PlaneSplitParameters& parameters, const ProgressCallback& progress = {});

} // namespace vi

#endif
