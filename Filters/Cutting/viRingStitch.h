// Stitching two rings of vertices around a tube into a band of triangles by
// the angular-distance rule of section 5.3: walking both rings in the same
// rotational sense, the next triangle advances on the ring whose next
// vertex has the smaller angle. Shared by every tube the interventions build
// (the bridge, the bisected device, branch extensions, grafts).
#ifndef viRingStitch_h
#define viRingStitch_h

#include "VirtualInterventionFiltersModule.h"
#include "viTriangleSurface.h"

#include <vector>

namespace vi
{

// A closed ring: vertex ids and their angles about the tube's axis, in
// radians, increasing (the first may be negative; the span is 2 pi).
struct Ring
{
  std::vector<vtkIdType> Ids;
  std::vector<double> Angles;
};

// Triangles joining `from` to `to`, oriented so that the band's edges along
// `from` run against the ring's order (from[k+1] -> from[k]) and along `to`
// with it: a band that continues a surface whose triangles use the
// directed edges from[k] -> from[k+1].
VIRTUALINTERVENTIONFILTERS_EXPORT std::vector<Triangle> StitchRings(const Ring& from, const Ring& to);

// The same rule between two open arcs that start together and end together
// (Ids[0] of both are joined, and so are their last ids; Angles increase
// from start to end, in any common measure such as the fraction of the
// way): a strip whose first triangle has the edge from.Ids[0] - to.Ids[0]
// and whose last has the two last ids. Two strips stitched on either side
// of a seam (the halves of the bisected device) meet along it.
VIRTUALINTERVENTIONFILTERS_EXPORT std::vector<Triangle> StitchArcs(const Ring& from, const Ring& to);

} // namespace vi

#endif
