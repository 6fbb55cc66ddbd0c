// The Nef union of vtkJoinBranch (not yet written: reports so).
#include "viLocalUnion.h"

namespace vi
{

LocalUnion NefUnion(const LocalMesh&, const LocalMesh&)
{
  LocalUnion result;
  result.Error = "BooleanMethod Nef is not available yet; use Corefinement.";
  return result;
}

} // namespace vi
