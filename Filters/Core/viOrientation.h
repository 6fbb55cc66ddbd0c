// Consistent orientation of a triangle surface: every edge shared by two
// triangles used once in each direction. Hole fillers (vtkFillHolesFilter
// as ParaView's "Fill Holes" applies it) orient their caps against the
// wall, and then no cap, opening or side of a cut is where the cores look
// for it.
#ifndef viOrientation_h
#define viOrientation_h

#include "VirtualInterventionFiltersModule.h"
#include "viTypes.h"

#include <vector>

namespace vi
{

// Flips the triangles that disagree with their neighbours across manifold
// edges (edges of exactly two triangles), in each connected piece keeping
// the orientation that covers the larger area (the wall's, against a cap's
// few triangles). Returns how many were flipped: 0, and `triangles`
// untouched, when the surface is consistent already. A non-orientable piece
// keeps its conflicts.
VIRTUALINTERVENTIONFILTERS_EXPORT std::size_t OrientConsistently(
  const std::vector<Point3>& points, std::vector<Triangle>& triangles);

} // namespace vi

#endif
