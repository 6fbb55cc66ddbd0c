// The union of a main vessel surface and a branch that overlaps it (paper
// section 7.1), computed on a local patch: the main surface's triangles near
// the branch are cut out, united with the branch by an exact boolean
// (CGAL corefinement or Nef polyhedra), and stitched back, so that nothing
// outside the patch moves and the cost does not grow with the main
// surface. The junction's new triangles are then improved by edge collapse
// (Garland-Heckbert quadrics) and remeshing, and optionally smoothed.
#ifndef viJoinBranch_h
#define viJoinBranch_h

#include "VirtualInterventionFiltersModule.h"
#include "viTriangleSurface.h"

#include <string>
#include <vector>

namespace vi
{

enum class BooleanMethod
{
  Nef,         // CGAL Nef_polyhedron_3, exact kernel, on closed local solids
  Corefinement // CGAL Polygon Mesh Processing corefinement, exact kernel
};

struct JoinParameters
{
  BooleanMethod Method = BooleanMethod::Corefinement;
  // Rings of main-surface triangles added around those whose bounding
  // boxes meet the branch's: room for the junction cleanup.
  int PatchRings = 2;
  // Edge collapse on the junction's triangles (Garland-Heckbert), then
  // isotropic remeshing of each side with the crease held.
  bool CleanJunction = true;
  // Area- and angle-based smoothing of the junction after the collapse.
  bool SmoothJunction = false;
};

// The union in one index space: the main surface's points, then the
// branch's (id - MainPointCount is the branch point), then inserted
// points; triangles likewise (SourceTriangle below MainTriangleCount: a
// main triangle, above it: a branch triangle, -1: none).
struct JoinedSurface : TriangleSurface
{
  std::string Error; // one sentence; the rest is empty when set
  vtkIdType MainPointCount = 0;
  vtkIdType MainTriangleCount = 0;
  std::vector<unsigned char> Region; // Junction on the junction's triangles, Untouched elsewhere
  // Measures of the run, for the filter's getters and the tests.
  vtkIdType PatchTriangles = 0;    // main triangles cut out and united
  vtkIdType JunctionTriangles = 0; // triangles marked Junction
  int Perturbations = 0;           // retries after a degenerate contact
  double PerturbationSize = 0.0;   // largest displacement of a branch vertex
  bool MainWasFlipped = false;     // the main surface faced inwards
  bool BranchWasFlipped = false;
};

// Unites `branch` with `main` (each a consistently oriented 2-manifold,
// open or closed; each turned outward first if it faces inward). The
// branch must cross the main surface: typically a tube whose end inside
// the main vessel is closed, its other end open outside it. Where the two
// meet only degenerately (a vertex on the other surface, coplanar
// triangles, tangent contact) the branch's vertices near the main surface
// (not those of its openings) are moved by a pseudo-random thousandth of
// its edge, more at each of three tries, and the union tried again. The
// union faces as the main surface does (inward if it faces inward). Every
// main vertex outside the patch keeps its coordinates bit for bit, and so
// does every vertex of either input's openings.
VIRTUALINTERVENTIONFILTERS_EXPORT JoinedSurface JoinBranch(const TriangleSurface& main, const TriangleSurface& branch,
  const JoinParameters& parameters = {}, const ProgressCallback& progress = {});

} // namespace vi

#endif
