// vtkJoinBranch's two inputs as one vtkPolyData, in the index space of the
// join's core (viJoinBranch): the main surface's points and triangles,
// then the branch's. Point and cell arrays pass through from both: an
// array only one input has gets zeros on the other's elements, except
// ModelFaceID, which gives the branch's cells the main surface's wall
// label (its most frequent), so that a capped model stays labelled.
#ifndef viJoinInputs_h
#define viJoinInputs_h

#include "VirtualInterventionFiltersModule.h"

#include <vtkSmartPointer.h>

class vtkPolyData;

namespace vi
{

// Both inputs must be triangles only (as the input check leaves them).
VIRTUALINTERVENTIONFILTERS_EXPORT vtkSmartPointer<vtkPolyData> StackJoinInputs(vtkPolyData* main, vtkPolyData* branch);

} // namespace vi

#endif
