// The smoothing of the centerline paths: a clamped uniform cubic B-spline
// through a control polygon, evaluated by de Boor's recursion.
#ifndef viCubicBSpline_h
#define viCubicBSpline_h

#include "VirtualInterventionFiltersModule.h"

#include "viTypes.h"

#include <vector>

namespace vi
{

// A clamped uniform cubic B-spline with `controlPoints` as its control
// polygon, sampled at `samples` parameter steps; it starts and ends exactly
// at the first and last control points. Fewer than four control points
// come back as they are.
VIRTUALINTERVENTIONFILTERS_EXPORT std::vector<Point3> SampleCubicBSpline(
  const std::vector<Point3>& controlPoints, std::size_t samples);

} // namespace vi

#endif
