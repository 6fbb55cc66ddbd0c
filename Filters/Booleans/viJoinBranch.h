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
// union faces as the main surface does (inward if it faces inward). Parts
// of the branch that meet the main surface apart from each other (a
// bypass's two ends) are united and cleaned each with its own patch, on
// VTK's SMP threads. Every
// main vertex outside the patch keeps its coordinates bit for bit, and so
// does every vertex of either input's openings.
VIRTUALINTERVENTIONFILTERS_EXPORT JoinedSurface JoinBranch(const TriangleSurface& main, const TriangleSurface& branch,
  const JoinParameters& parameters = {}, const ProgressCallback& progress = {});

// JoinBranch for an edit that keeps one index space (as the devices do):
// `surface` holds every point, and its triangles (with SourceTriangle and
// CellDataFrom set) are the main surface, `region` their
// InterventionRegion; `branch` is a list of triangles over the same points.
// On success the surface's triangles, their sources and `region` are the
// union's (the branch's triangles without a source, taking the cell data
// of `branchCellData`, in `branchRegion`; the junction's in Junction), the
// points the join moved are moved, and the points it inserted are appended
// with their provenance; the union faces as the main surface did, whichever
// way the branch faced. On failure `surface` is not to be used.
struct JoinedInPlace
{
  std::string Error;
  std::vector<vtkIdType> JunctionPoints; // every point the join moved or inserted
  vtkIdType JunctionTriangles = 0;
  int Perturbations = 0;
  // The branch's triangles in the union run the other way from how they
  // were given (the branch faced otherwise than the main surface): what
  // the caller adds to them later must be turned too.
  bool BranchTurned = false;
};
VIRTUALINTERVENTIONFILTERS_EXPORT JoinedInPlace JoinIntoSurface(TriangleSurface& surface,
  std::vector<unsigned char>& region, const std::vector<Triangle>& branch, unsigned char branchRegion,
  vtkIdType branchCellData, const JoinParameters& parameters = {}, const ProgressCallback& progress = {});

} // namespace vi

#endif
