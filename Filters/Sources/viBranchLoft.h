// One branch of a phantom lofted as SimVascular, CRIMSON and NURBS tools
// loft a vessel: rings of vertices square to the centerline, following its
// parallel-transport frame so that they do not twist, each ring sampling
// the branch's wall (the union of its swept spheres, so that the loft is the
// same vessel as the segmentation), rings farther apart along the axis than
// their vertices are around it. Pure geometry; the union of the branches is
// viLoftedSurface's.
#ifndef viBranchLoft_h
#define viBranchLoft_h

#include "VirtualInterventionFiltersModule.h"
#include "viTriangleSurface.h"
#include "viVesselPhantom.h"

namespace vi
{

// The number of vertices around each ring of `branch`: its median radius's
// circumference in steps of `spacing`, and at least 12.
VIRTUALINTERVENTIONFILTERS_EXPORT int LoftColumns(const PhantomBranch& branch, double spacing);

// The spacing of those vertices around the ring of the median radius:
// `spacing`, or less on a branch too thin for 12 steps of it.
VIRTUALINTERVENTIONFILTERS_EXPORT double LoftCircumferentialSpacing(const PhantomBranch& branch, double spacing);

// The branch as a closed tube with outward-facing triangles, its rings
// `aspect` times their own vertex spacing apart. Ends at openings are flat
// fans around the opening's centre, in its plane; a child's start is a flat
// fan at its parent's point (inside the parent); a trunk that ends at a
// bifurcation ends in a dome on its last sphere, as the swept spheres do.
VIRTUALINTERVENTIONFILTERS_EXPORT TriangleSurface LoftBranch(
  const PhantomBranch& branch, double spacing, double aspect);

} // namespace vi

#endif
