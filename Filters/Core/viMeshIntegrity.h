// Integrity measures of a triangle surface, computed on the triangles as a
// soup so that broken input (non-manifold, inconsistent, self-intersecting)
// can be measured rather than rejected. Exact predicates throughout.
#ifndef viMeshIntegrity_h
#define viMeshIntegrity_h

#include "VirtualInterventionFiltersModule.h"

#include "viTriangleSurface.h"

#include <functional>

namespace vi
{

struct IntegrityReport
{
  vtkIdType NumberOfTriangles = 0;
  vtkIdType NumberOfBoundaryLoops = 0;
  vtkIdType NumberOfNonManifoldEdges = 0; // edges of more than two triangles
  vtkIdType NumberOfSelfIntersections = 0; // intersecting triangle pairs
  vtkIdType NumberOfDegenerateTriangles = 0; // repeated or collinear vertices
  vtkIdType NumberOfConnectedComponents = 0; // of triangles joined by vertices
  vtkIdType NumberOfInconsistentEdges = 0; // two triangles, same direction
  double MinimumAngle = 0.0; // degrees, over non-degenerate triangles
  bool IsConsistentlyOriented() const { return NumberOfInconsistentEdges == 0; }
};

// Measures the triangles of `surface`. `progress`
// (optional) is called with a fraction in [0, 1].
VIRTUALINTERVENTIONFILTERS_EXPORT IntegrityReport CheckSurfaceIntegrity(
  const TriangleSurface& surface, const ProgressCallback& progress = {});

// Number of intersecting pairs among the triangles of `surface`; pairs that
// share vertices count only when they meet beyond what they share.
VIRTUALINTERVENTIONFILTERS_EXPORT vtkIdType CountSelfIntersections(const TriangleSurface& surface);

// Number of pieces of triangles joined by shared vertices.
VIRTUALINTERVENTIONFILTERS_EXPORT vtkIdType CountConnectedComponents(const TriangleSurface& surface);

} // namespace vi

#endif
