// The fluid domain a solver meshes: the vessel closed at every opening by
// a cap (kept where it came capped), optionally lengthened by straight
// flow extensions, its faces labelled the way solvers read them
// (SimVascular's ModelFaceID: wall 1, caps from 2, the inlet first).
#ifndef viFlowDomain_h
#define viFlowDomain_h

#include "VirtualInterventionFiltersModule.h"

#include "viTriangleSurface.h"
#include "viTypes.h"

#include <optional>
#include <string>
#include <vector>

namespace vi
{

struct FlowDomainParameters
{
  // The inlet: the opening nearest this point; unset, the largest.
  std::optional<Point3> InletPoint;
  // Length of the straight extension at each opening, in that opening's
  // (mean) radii; 0: none.
  double FlowExtensionLength = 0.0;
};

struct FlowCap
{
  int FaceId = 0; // its ModelFaceID
  Point3 Center = Point3::Zero();
  Point3 OutwardNormal = Point3::UnitZ();
  double Area = 0.0;
  double EquivalentRadius = 0.0; // sqrt(Area / pi)
  bool Kept = false;              // the input's own cap
};

// Labels of the wall and of the extensions: the wall is 1, the caps 2 ..
// N + 1 (inlet first, then the outlets largest first), and the extension
// at the cap labelled c is c + N.
constexpr int WallFaceId = 1;
constexpr int InletFaceId = 2;

struct FlowDomain
{
  // Closed and outward: the input's points, then its triangles in their
  // order (but caps an extension moves to its far end), then the
  // extensions and the new caps (inserted points interpolate the rims they
  // grew from).
  TriangleSurface Surface;
  std::vector<int> FaceIds; // ModelFaceID of each triangle
  std::vector<FlowCap> Caps; // by label: Caps[k].FaceId == k + 2
  std::string Error;
};

// `modelFaceIds`: the input's ModelFaceID labels, or null (caps are then
// recognized as flat creased ends; see FindOpenings).
VIRTUALINTERVENTIONFILTERS_EXPORT FlowDomain MakeFlowDomain(
  const TriangleSurface& surface, const std::vector<int>* modelFaceIds, const FlowDomainParameters& parameters);

// VMTK's CellEntityIds of the same faces: the extensions count as wall.
VIRTUALINTERVENTIONFILTERS_EXPORT int EntityId(int faceId, std::size_t capCount);

} // namespace vi

#endif
