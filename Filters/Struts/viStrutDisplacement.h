// Section 9.3: struts pressed into the lumen. Each vertex of the stented
// region moves towards its closest point on the axis by the pattern's
// interpolated intensity times the strut depth; then, optionally, implicit
// fairing (Desbrun, Meyer, Schroeder and Barr, SIGGRAPH 1999) of the moved
// vertices takes the toothing of the pixels off the strut edges.
#ifndef viStrutDisplacement_h
#define viStrutDisplacement_h

#include "VirtualInterventionFiltersModule.h"

#include "viStrutMapping.h"
#include "viStrutPattern.h"
#include "viTriangleSurface.h"

#include <vector>

namespace vi
{

// Moves the vertices of stented triangles that no other triangle uses (the
// region's rim stays, so that the wall beside it is untouched), by at most
// half their distance to the axis, and returns
// every point's depth (0 off the struts, on the rim and outside).
// `coordinates` as RefineAlongStruts leaves them.
VIRTUALINTERVENTIONFILTERS_EXPORT std::vector<double> DisplaceStruts(TriangleSurface& surface,
  const std::vector<char>& stented, const std::vector<WallCoordinates>& coordinates, const StrutMapping& mapping,
  const StrutPattern& pattern, double strutDepth);

// `iterations` backward-Euler steps of (I - dt L) x' = x with dt = 1, over
// the points with movable[v] (the others hold them in place), L the
// normalized Laplacian: cotangent weights (mean-curvature flow, negative
// weights clamped at 0), or uniform ones (the umbrella operator, which also
// evens the triangles out along the wall).
VIRTUALINTERVENTIONFILTERS_EXPORT void FairPoints(TriangleSurface& surface, const std::vector<char>& movable,
  int iterations, bool uniformWeights = false);

} // namespace vi

#endif
