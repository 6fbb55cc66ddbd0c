// A phantom's surface as SimVascular makes one: every branch lofted as its
// own closed tube (viBranchLoft), the tubes united by a boolean, the seams
// remeshed, the caps at the openings taken off. The suite's one translation
// unit that runs CGAL's corefinement (it is heavy to compile).
#ifndef viLoftedSurface_h
#define viLoftedSurface_h

#include "VirtualInterventionFiltersModule.h"
#include "viTriangleSurface.h"
#include "viVesselPhantom.h"

#include <string>

namespace vi
{

// The open, outward-facing lofted surface of `description`, `spacing` the
// vertex spacing around the rings and `aspect` times it their spacing
// along the axis. On failure, an empty surface and a sentence in `error`.
VIRTUALINTERVENTIONFILTERS_EXPORT TriangleSurface LoftPhantomSurface(const PhantomDescription& description,
  double spacing, double aspect, std::string& error, const ProgressCallback& progress = {});

} // namespace vi

#endif
